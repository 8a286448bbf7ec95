import { describe, expect, it } from 'vitest';
import { StaticObstacles } from '../../../src/sim/crowd/static-obstacles';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { getScene } from '../../../src/sim/scene/scene-registry';

describe('StaticObstacles', () => {
  for (const name of ['street', 'busstop']) {
    it(`${name}: the bucket of a point holds every obstacle within the reach, and farFrom never skips a near one`, () => {
      const scene = getScene(name);
      const reach = 1.9;
      const obs = new StaticObstacles(scene, reach);
      const rng = new RngStreams(3).stream('test:static-obstacles');
      const g = scene.layout.ground;
      const q = new Float64Array(StaticObstacles.SCRATCH);
      let near = 0;
      for (let k = 0; k < 4000; k++) {
        const x = g.xMin + rng.next() * (g.xMax - g.xMin), y = g.yMin + rng.next() * (g.yMax - g.yMin);
        q[0] = x; q[1] = y;
        const c = obs.cellAt(q);
        expect(c).toBe(obs.cellOf(x, y));
        const inCell = new Set(Array.from(obs.cellItems.subarray(obs.cellStart[c]!, obs.cellStart[c + 1]!)));
        for (let o = 0; o < obs.count; o++) {
          q[0] = x; q[1] = y;
          obs.nearest(o, q);
          const d = q[4]!;
          // Within the reach of the surface: in the point's bucket.
          if (d < reach) { expect(inCell.has(o)).toBe(true); near++; }
          // The bounding-disc test never calls a point far that lies within the clearance.
          q[0] = x; q[1] = y; q[5] = 0.55;
          if (d <= 0.55) expect(obs.farFrom(o, q)).toBe(false);
        }
      }
      expect(near).toBeGreaterThan(100);
    });
  }
});
