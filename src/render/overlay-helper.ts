import type { Object3D } from 'three';
import type { SimConfig } from '../sim/config/config-schema';
import type { World } from '../sim/world/world';
import { Flag } from '../sim/world/world';

/** Who an overlay is drawn for: nobody, the selected person, or every subject. */
export type OverlayMode = 'off' | 'selected' | 'all';

/** What every overlay helper reads once per frame. */
export interface OverlayFrame {
  world: World;
  config: SimConfig;
  /** Slot of the selected person, or -1. */
  selectedSlot: number;
  /** The selected person (0 or 1 slots) and every live subject, refreshed each frame. */
  selected: SlotList;
  subjects: SlotList;
  /** Potential targets of a subject (from the gaze model's inspector), or null if not available. */
  potentialTargets(slot: number): readonly PotentialTargetMark[] | null;
}

/** One potential target of a subject: the target's slot and its attention area (1, 2 or 3). */
export interface PotentialTargetMark {
  slot: number;
  area: number;
}

/**
 * A debug overlay in the shape of a three.js helper: an object added to the scene once, built
 * from shared unit geometry, refreshed by `update(frame)` (which only rescales and re-instances)
 * and released by `dispose()`.
 */
export interface OverlayHelper {
  readonly name: string;
  readonly object: Object3D;
  mode: OverlayMode;
  update(frame: OverlayFrame): void;
  dispose(): void;
}

/** A reusable list of slots (the first `count` entries of `slots` are valid). */
export class SlotList {
  slots = new Int32Array(64);
  count = 0;

  clear(): void {
    this.count = 0;
  }

  push(slot: number): void {
    if (this.count >= this.slots.length) {
      const next = new Int32Array(this.slots.length * 2);
      next.set(this.slots);
      this.slots = next;
    }
    this.slots[this.count++] = slot;
  }
}

/**
 * The slots an overlay mode draws for: the frame's selected-person list (0 or 1 entries) or
 * its list of every live subject in ascending slot order (both refreshed once per frame by the
 * scene view, so helpers allocate nothing).
 */
export function overlaySlots(mode: OverlayMode, frame: OverlayFrame): SlotList {
  if (mode === 'selected') return frame.selected;
  if (mode === 'all') return frame.subjects;
  return EMPTY;
}

const EMPTY = new SlotList();

/** Refreshes the frame's slot lists from the world and the selected slot. */
export function fillOverlaySlots(world: World, selectedSlot: number, subjects: SlotList, selected: SlotList): void {
  subjects.clear();
  selected.clear();
  const need = Flag.active | Flag.subject;
  for (let i = 0; i < world.count; i++) if ((world.flags[i]! & need) === need) subjects.push(i);
  if (selectedSlot >= 0 && selectedSlot < world.count && world.has(selectedSlot, Flag.active) && world.has(selectedSlot, Flag.person)) {
    selected.push(selectedSlot);
  }
}
