import { describe, expect, it } from 'vitest';
import { AvoidIn, avoidObstacles, avoidObstaclesAll, pushOutFrom, pushOutOfObstacles } from '../../../src/sim/crowd/obstacle-avoidance';
import { StaticObstacles } from '../../../src/sim/crowd/static-obstacles';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { getScene } from '../../../src/sim/scene/scene-registry';
import type { SceneDefinition } from '../../../src/sim/scene/scene-schema';
import { WalkableArea } from '../../../src/sim/crowd/walkable-area';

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

describe('obstacle avoidance: the near-list fast paths equal the plain loops to the bit', () => {
  for (const name of ['street', 'busstop']) {
    it(`${name}: avoidObstacles = avoidObstaclesAll and pushOutOfObstacles = pushOutFrom, at random points, speeds and radii`, () => {
      const scene = getScene(name);
      const p = { marginM: 0.3, gainMps: 1.5, lookAheadS: 0.7 };
      const body = 0.2, vmax = 2.1;
      const obs = new StaticObstacles(scene, p.marginM + body + vmax * p.lookAheadS + 0.05, p.marginM + body + 0.05);
      const rng = new RngStreams(4).stream('test:obstacle-fast-path');
      const g = scene.layout.ground;
      const io = new Float64Array(AvoidIn.size), q = new Float64Array(StaticObstacles.SCRATCH);
      const a = new Float64Array(2), b = new Float64Array(2), pa = new Float64Array(3), pb = new Float64Array(3);
      let pushed = 0, nonzero = 0, farDrift = 0;
      for (let k = 0; k < 20000; k++) {
        // Half the points near an obstacle (down to deep inside it), half anywhere on the ground (and a little beyond).
        let x: number, y: number;
        if (k % 2 === 0) {
          const o = Math.floor(rng.next() * obs.count);
          x = obs.cx[o]! + (rng.next() - 0.5) * 2 * (obs.bound[o]! + 0.6);
          y = obs.cy[o]! + (rng.next() - 0.5) * 2 * (obs.bound[o]! + 0.6);
        } else {
          x = g.xMin - 3 + rng.next() * (g.xMax - g.xMin + 6);
          y = g.yMin - 3 + rng.next() * (g.yMax - g.yMin + 6);
        }
        const sp = rng.next() * (k % 10 === 0 ? 3 : vmax), dir = rng.next() * 2 * Math.PI;
        const r = k % 7 === 0 ? 0.5 : body;
        io[0] = x; io[1] = y; io[2] = sp * Math.cos(dir); io[3] = sp * Math.sin(dir);
        io[4] = rng.next() - 0.5; io[5] = rng.next() - 0.5; io[6] = r;
        a[0] = 0.25; a[1] = -0.5; b[0] = 0.25; b[1] = -0.5;
        avoidObstacles(obs, io, p, a, q);
        avoidObstaclesAll(obs, io, p, b, q);
        expect([a[0], a[1]]).toEqual([b[0], b[1]]);
        if (a[0] !== 0.25 || a[1] !== -0.5) nonzero++;
        pa[0] = x; pa[1] = y; pa[2] = r; pb[0] = x; pb[1] = y; pb[2] = r;
        pushOutOfObstacles(obs, pa, q);
        q[0] = x; q[1] = y;
        pushOutFrom(obs, pb, q, -1);
        expect([pa[0], pa[1]]).toEqual([pb[0], pb[1]]);
        if (pa[0] !== x || pa[1] !== y) pushed++;
        if (Math.hypot(pa[0]! - x, pa[1]! - y) > obs.nearReachM - r) farDrift++;
      }
      // The cases the fast paths must get right all occur: avoidance terms, pushes, and pushes
      // deep enough to leave the near lists' guarantee (the fallback).
      expect(nonzero).toBeGreaterThan(1000);
      expect(pushed).toBeGreaterThan(500);
      expect(farDrift).toBeGreaterThan(10);
    });
  }

  it('a push deep out of a large box into a post beyond the near reach falls back to the plain loop', () => {
    // A 4 x 4 m box at the origin and a post 0.3 m beyond its east face: someone inside the box
    // near its centre is pushed 1.9 m east, into the post, which is not in the near list of the start cell.
    const scene = {
      layout: {
        ground: { xMin: -10, xMax: 10, yMin: -10, yMax: 10 },
        objects: [
          { solid: true, x: 0, y: 0, yawDeg: 0, lengthM: 4, widthM: 4, round: false },
          { solid: true, x: 2.3, y: 0.1, yawDeg: 0, lengthM: 0.2, widthM: 0.2, round: true },
        ],
        obstacles: [],
      },
    } as unknown as SceneDefinition;
    const obs = new StaticObstacles(scene, 1.9, 0.55);
    const q = new Float64Array(StaticObstacles.SCRATCH);
    const pa = Float64Array.of(0.3, 0, 0.2), pb = Float64Array.of(0.3, 0, 0.2);
    pushOutOfObstacles(obs, pa, q);
    q[0] = 0.3; q[1] = 0;
    pushOutFrom(obs, pb, q, -1);
    expect([pa[0], pa[1]]).toEqual([pb[0], pb[1]]);
    // The post's push happened (one pass, in obstacle order: out of the box, then out of the post).
    expect(Math.hypot(pa[0]! - 2.3, pa[1]! - 0.1)).toBeGreaterThanOrEqual(0.3 - 1e-9);
  });

  it('the near list of a cell is a subset of its long-reach list and holds every obstacle within the near reach', () => {
    const scene = getScene('street');
    const obs = new StaticObstacles(scene, 1.9, 0.55);
    const rng = new RngStreams(5).stream('test:near-lists');
    const g = scene.layout.ground;
    const q = new Float64Array(StaticObstacles.SCRATCH);
    for (let k = 0; k < 3000; k++) {
      const x = g.xMin + rng.next() * (g.xMax - g.xMin), y = g.yMin + rng.next() * (g.yMax - g.yMin);
      q[0] = x; q[1] = y;
      const c = obs.cellInside(q);
      expect(c).toBe(obs.cellAt(q));
      const near = Array.from(obs.nearItems.subarray(obs.nearStart[c]!, obs.nearStart[c + 1]!));
      const all = new Set(Array.from(obs.cellItems.subarray(obs.cellStart[c]!, obs.cellStart[c + 1]!)));
      expect(near.every((o) => all.has(o))).toBe(true);
      for (let o = 0; o < obs.count; o++) {
        q[0] = x; q[1] = y;
        obs.nearest(o, q);
        if (q[4]! < 0.55) expect(near).toContain(o);
      }
    }
    q[0] = g.xMin - 10; q[1] = 0;
    expect(obs.cellInside(q)).toBe(-1);
  });
});

describe('StaticObstacles pass sides and seat approaches', () => {
  const scene = getScene('street');
  const obs = new StaticObstacles(scene, 1.9);
  const walk = new WalkableArea(scene, scene.pedestrians.body.radiusM);
  obs.setPassSides(scene.pedestrians.body.radiusM, (x, y) => walk.contains(x, y));
  /** Index of the obstacle of `o` centred at (x, y). */
  const at = (o: StaticObstacles, x: number, y: number) => [...Array(o.count).keys()].find((i) => Math.hypot(o.cx[i]! - x, o.cy[i]! - y) < 1e-9)!;
  const near = (x: number, y: number) => at(obs, x, y);

  it('a bollard by the kerb is passed on the sidewalk side (its gap to the road is narrower than a body); a free one on either', () => {
    // Near-side bollards stand 0.3 m from the kerb (sidewalk y >= 0), far-side ones 0.3 m from theirs (y <= -4).
    expect([obs.passX[near(4.5, 0.3)], obs.passY[near(4.5, 0.3)]]).toEqual([0, 1]);
    expect([obs.passX[near(6, -4.3)], obs.passY[near(6, -4.3)]]).toEqual([0, -1]);
    const busstop = getScene('busstop');
    const o2 = new StaticObstacles(busstop, 1.9);
    const w2 = new WalkableArea(busstop, busstop.pedestrians.body.radiusM);
    o2.setPassSides(busstop.pedestrians.body.radiusM, (x, y) => w2.contains(x, y));
    // The bin at (4.3, 5.6) beside the shelter stands in the open sidewalk.
    const bin = at(o2, 4.3, 5.6);
    expect([o2.passX[bin], o2.passY[bin]]).toEqual([0, 0]);
  });

  it('the slide around a bollard never heads for the kerb side, even when the goal lies that way', () => {
    // A walker pressed against the kerb (y = 0.2) just before the bollard at (4.5, 0.3), heading on along +x.
    const io = new Float64Array(AvoidIn.size), acc = new Float64Array(2), q = new Float64Array(StaticObstacles.SCRATCH);
    io[AvoidIn.x] = 4.25; io[AvoidIn.y] = 0.2; io[AvoidIn.vx] = 0; io[AvoidIn.vy] = 0; io[AvoidIn.gx] = 1.3; io[AvoidIn.gy] = 0.02; io[AvoidIn.r] = 0.2;
    avoidObstacles(obs, io, { marginM: 0.3, gainMps: 1.5, lookAheadS: 0.7 }, acc, q);
    expect(acc[1]!).toBeGreaterThan(0.5);
  });

  it('a seat inside its bench is approached from the clear point in front of it', () => {
    const busstop = getScene('busstop');
    const o2 = new StaticObstacles(busstop, 1.9);
    const out = new Float64Array(2);
    // Seat (-2.4, 5.75), facing -y, on the bench (-1.8, 5.95) of depth 0.5: its front edge is at y = 5.7.
    o2.approachOf(-2.4, 5.75, 0, -1, 0.5, out);
    expect(out[0]).toBe(-2.4);
    expect(out[1]!).toBeLessThanOrEqual(5.2 + 1e-9);
    expect(out[1]!).toBeGreaterThan(5.1);
    expect(o2.clearanceAt(out[0]!, out[1]!)).toBeGreaterThanOrEqual(0.5);
  });
});
