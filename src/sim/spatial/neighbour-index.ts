import type { World } from '../world/world';

/** A growable list of entity slots returned by a neighbour query. */
export class NeighbourBuffer {
  ids: Int32Array;
  count = 0;
  constructor(initial = 256) {
    this.ids = new Int32Array(initial);
  }
  push(slot: number): void {
    if (this.count === this.ids.length) {
      const b = new Int32Array(this.ids.length * 2);
      b.set(this.ids);
      this.ids = b;
    }
    this.ids[this.count++] = slot;
  }
  clear(): void {
    this.count = 0;
  }
}

/**
 * Finds the live, perceivable entities within a radius of a point. Every implementation returns
 * the same slots in ascending slot order, so results never depend on the index used.
 */
export interface NeighbourIndex {
  /** Rebuilds the index from the world's current positions (once per step). */
  rebuild(world: World): void;
  /** Clears `out`, then fills it with slots within `radiusM` of (x, y), excluding `self`, ascending. */
  query(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void;
}
