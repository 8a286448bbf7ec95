import type { SimEvent } from '../sim/events/gaze-event';
import type { World } from '../sim/world/world';

/**
 * uid -> slot lookups for the browser (the inspector and overlays name entities by uid; the
 * world stores slots). Built by one scan at restart and kept current from spawn and despawn
 * events, so a lookup is a map read instead of World.slotOf's linear scan.
 */
export class UidIndex {
  private readonly slots = new Map<number, number>();

  rebuild(world: World): void {
    this.slots.clear();
    for (let i = 0; i < world.count; i++) if (world.isActive(i)) this.slots.set(world.uid[i]!, i);
  }

  onEvent(e: SimEvent): void {
    if (e.type === 'spawn') this.slots.set(e.uid, e.slot);
    else if (e.type === 'despawn') this.slots.delete(e.uid);
  }

  /** Slot of a live uid in `world`, or -1 (checked against the world, so a stale entry never lies). */
  slotOf(world: World, uid: number): number {
    const s = this.slots.get(uid);
    if (s !== undefined && s < world.count && world.uid[s] === uid && world.isActive(s)) return s;
    // Entities created without a spawn event (for example at init): fall back to a scan once, then remember.
    const found = world.slotOf(uid);
    if (found >= 0) this.slots.set(uid, found);
    return found;
  }
}
