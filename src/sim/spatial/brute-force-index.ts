import { Flag, type World } from '../world/world';
import type { NeighbourBuffer, NeighbourIndex } from './neighbour-index';

/**
 * The plain O(n^2) reference: scans every slot. Kept beside the grid so that a test can hold the
 * fast path equal to it; also the fallback for tiny worlds.
 */
export class BruteForceIndex implements NeighbourIndex {
  rebuild(_world: World): void {}

  query(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    out.clear();
    const r2 = radiusM * radiusM;
    const { flags, posX, posY } = world;
    // Local copies: an imported binding read in the loop is slow under node's module loaders.
    const active = Flag.active;
    const unperceivable = Flag.unperceivable;
    for (let i = 0; i < world.count; i++) {
      if (i === self) continue;
      const f = flags[i]!;
      // Cheapest test first: live and perceivable, then the distance.
      if ((f & active) === 0 || (f & unperceivable) !== 0) continue;
      const dx = posX[i]! - x;
      const dy = posY[i]! - y;
      if (dx * dx + dy * dy <= r2) out.push(i);
    }
  }
}
