import { describe, expect, it } from 'vitest';
import { classifyPair, DROPPED, PairThresholds, PAIR_CLASSES, VIEW_CLASSES } from '../../src/bench/pair-classification';
import { PerceptionWorkload, standardPerceptionParams } from '../../src/bench/perception-workload';
import { datan2, wrapAngle } from '../../src/sim/math/det-math';
import { RngStreams } from '../../src/sim/random/rng-streams';

const P = standardPerceptionParams();
const T = new PairThresholds(P);

/**
 * The straightforward reading of the workload, with distances and angles: zone by distance,
 * blind cones behind (angle from the facing above 180 - cone/2), view by the half-angles.
 */
function plainClassify(dx: number, dy: number, yaw: number): number {
  const d = Math.sqrt(dx * dx + dy * dy);
  if (d > P.publicM) return DROPPED;
  const zone = d < P.intimateM ? 0 : d < P.personalM ? 1 : d < P.socialM ? 2 : 3;
  const angleDeg = d === 0 ? 0 : Math.abs(wrapAngle(datan2(dy, dx) - yaw)) * (180 / Math.PI);
  if (zone === 2 && angleDeg > 180 - P.socialBlindDeg / 2) return DROPPED;
  if (zone === 3 && angleDeg > 180 - P.publicBlindDeg / 2) return DROPPED;
  const view = angleDeg <= P.centralDeg / 2 ? 0 : angleDeg <= P.peripheralDeg / 2 ? 1 : 2;
  return zone * VIEW_CLASSES + view;
}

function expectSameCounts(a: Int32Array, b: Int32Array): void {
  expect(a.length).toBe(b.length);
  let firstDiff = -1;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) { firstDiff = i; break; }
  expect(firstDiff).toBe(-1);
}

describe('classifyPair (squared distances, signed squared cosines, no atan2)', () => {
  it('agrees with the plain distance-and-angle classification on random pairs away from the edges', () => {
    const rng = new RngStreams(99).stream('pairs');
    const edgesDeg = [P.centralDeg / 2, P.peripheralDeg / 2, 180 - P.socialBlindDeg / 2, 180 - P.publicBlindDeg / 2];
    const edgesM = [P.intimateM, P.personalM, P.socialM, P.publicM];
    let compared = 0;
    let skipped = 0;
    const seen = new Set<number>();
    for (let k = 0; k < 200000; k++) {
      const dx = (rng.next() * 2 - 1) * 9;
      const dy = (rng.next() * 2 - 1) * 9;
      const yaw = (rng.next() * 2 - 1) * Math.PI;
      const d = Math.sqrt(dx * dx + dy * dy);
      const ang = Math.abs(wrapAngle(datan2(dy, dx) - yaw)) * (180 / Math.PI);
      // Within 1e-6 of a boundary the two formulations may round differently: not compared.
      if (edgesM.some((e) => Math.abs(d - e) < 1e-6) || edgesDeg.some((e) => Math.abs(ang - e) < 1e-6)) { skipped++; continue; }
      const fx = Math.cos(yaw);
      const fy = Math.sin(yaw);
      const got = classifyPair(T, dx, dy, dx * dx + dy * dy, fx, fy);
      const want = plainClassify(dx, dy, datan2(fy, fx));
      if (got !== want) expect({ dx, dy, yaw, got }).toEqual({ dx, dy, yaw, got: want });
      seen.add(got);
      compared++;
    }
    expect(skipped).toBeLessThan(20);
    expect(compared).toBeGreaterThan(199000);
    // Every zone x view class and the dropped case occur.
    expect(seen.size).toBe(PAIR_CLASSES + 1);
  });

  it('classifies the edges as specified: inclusive public radius, cone edges inside the view', () => {
    const c = (dx: number, dy: number) => classifyPair(T, dx, dy, dx * dx + dy * dy, 1, 0);
    expect(c(7.6, 0)).toBe(3 * VIEW_CLASSES + 0); // public, central, on the radius
    expect(c(7.61, 0)).toBe(DROPPED);
    expect(c(0, 0)).toBe(0); // coincident: intimate, central
    expect(c(-0.3, 0)).toBe(0 * VIEW_CLASSES + 2); // intimate, behind: sensed, outside the view
    expect(c(-1, 0)).toBe(1 * VIEW_CLASSES + 2); // personal behind: kept
    expect(c(-2, 0)).toBe(DROPPED); // social, straight behind: blind
    expect(c(-5, 0)).toBe(DROPPED); // public, straight behind: blind
    // Social at 120 deg: outside the 90 deg blind cone (which starts at 135), outside the view (> 100).
    expect(c(2 * Math.cos((120 * Math.PI) / 180), 2 * Math.sin((120 * Math.PI) / 180))).toBe(2 * VIEW_CLASSES + 2);
    // Public at 120 deg: inside the 150 deg blind cone (which starts at 105).
    expect(c(5 * Math.cos((120 * Math.PI) / 180), 5 * Math.sin((120 * Math.PI) / 180))).toBe(DROPPED);
    // Public at 102 deg: seen (< 105) but outside the peripheral view (> 100).
    expect(c(5 * Math.cos((102 * Math.PI) / 180), 5 * Math.sin((102 * Math.PI) / 180))).toBe(3 * VIEW_CLASSES + 2);
  });
});

describe('PerceptionWorkload: the grid kernel equals the O(n^2) reference per agent and class', () => {
  it('over several steps of motion, sizes and seeds, and through the generic query path', () => {
    for (const [n, seed] of [[1, 1], [2, 2], [50, 3], [700, 4], [3000, 5]] as const) {
      const w = new PerceptionWorkload(n, seed);
      for (let step = 0; step < 4; step++) {
        for (let k = 0; k < 15; k++) w.move();
        const fast = w.perceiveGrid();
        const fastCounts = w.counts.slice();
        const ref = w.perceiveReference();
        expect(fast).toBe(ref);
        expectSameCounts(fastCounts, w.counts);
        const viaQuery = w.perceiveIndex();
        expect(viaQuery).toBe(ref);
        expectSameCounts(fastCounts, w.counts);
      }
    }
  });

  it('for any cell size (blocks of 3x3 to 17x17 cells, and a radius of exactly 2 cells)', () => {
    for (const cellSizeM of [20, 7.6, 3.8, 2.53, 1, 0.5]) {
      const w = new PerceptionWorkload(1500, 11, { cellSizeM });
      w.move();
      const fast = w.perceiveGrid();
      const fastCounts = w.counts.slice();
      expect(w.perceiveReference()).toBe(fast);
      expectSameCounts(fastCounts, w.counts);
    }
  });

  it('on clustered and coincident agents (many per cell, zero distances)', () => {
    const rng = new RngStreams(5).stream('cluster');
    const w = new PerceptionWorkload(1200, 6);
    for (let i = 0; i < w.n; i++) {
      const c = i % 4;
      w.world.posX[i] = 40 + c * 9 + (i % 3 === 0 ? 0 : (rng.next() - 0.5) * 6);
      w.world.posY[i] = 40 + (i % 3 === 0 ? 0 : (rng.next() - 0.5) * 6);
    }
    const fast = w.perceiveGrid();
    const fastCounts = w.counts.slice();
    expect(w.perceiveReference()).toBe(fast);
    expectSameCounts(fastCounts, w.counts);
    expect(fast / w.n).toBeGreaterThan(100);
  });

  it('is deterministic: the same seed gives the same positions and counts', () => {
    const a = new PerceptionWorkload(2000, 42);
    const b = new PerceptionWorkload(2000, 42);
    for (let k = 0; k < 130; k++) { a.move(); b.move(); }
    expect(a.perceiveGrid()).toBe(b.perceiveGrid());
    expectSameCounts(a.counts, b.counts);
    expect(Array.from(a.world.posX.subarray(0, 2000))).toEqual(Array.from(b.world.posX.subarray(0, 2000)));
  });

  it('gives the expected pairs per zone and view class (about 11 surviving pairs per agent)', () => {
    // Expected neighbours of a uniform point in an L x L square within r (no wrap):
    // density * (pi r^2 - 8 r^3 / (3 L) + r^4 / (2 L^2)); headings are uniform and independent,
    // so each class gets its annulus times its share of the circle.
    const n = 20000;
    const w = new PerceptionWorkload(n, 7);
    w.move();
    const total = w.perceiveGrid();
    const L = w.sideM;
    const A = (r: number) => Math.PI * r * r - (8 * r ** 3) / (3 * L) + r ** 4 / (2 * L * L);
    const density = (n - 1) / (L * L);
    const radii = [0, P.intimateM, P.personalM, P.socialM, P.publicM];
    const seenHalf = [180, 180, 180 - P.socialBlindDeg / 2, 180 - P.publicBlindDeg / 2];
    let expectedTotal = 0;
    for (let zone = 0; zone < 4; zone++) {
      const neighbours = n * density * (A(radii[zone + 1]!) - A(radii[zone]!));
      const half = seenHalf[zone]!;
      const spans = [P.centralDeg / 2, Math.min(P.peripheralDeg / 2, half) - P.centralDeg / 2, Math.max(0, half - P.peripheralDeg / 2)];
      for (let view = 0; view < 3; view++) {
        const expected = (neighbours * spans[view]!) / 180;
        let got = 0;
        for (let i = 0; i < n; i++) got += w.counts[i * PAIR_CLASSES + zone * VIEW_CLASSES + view]!;
        // Each in-range pair is counted once per direction (independent headings), so the variance
        // is at most E (1 + 3p) <= 4 E: sd <= 2 sqrt(E). Bound: 5 sd.
        expect(Math.abs(got - expected)).toBeLessThanOrEqual(5 * 2 * Math.sqrt(expected) + 1);
        expectedTotal += expected;
      }
    }
    expect(Math.abs(total - expectedTotal)).toBeLessThanOrEqual(5 * 2 * Math.sqrt(expectedTotal));
    // The "about 11": 11.38 per agent far from the edges, a little less with edges.
    expect(total / n).toBeGreaterThan(10.8);
    expect(total / n).toBeLessThan(11.5);
  });

  it('rejects a bad agent count', () => {
    expect(() => new PerceptionWorkload(0, 1)).toThrow(/agents = 0; expected a whole number >= 1/);
    expect(() => new PerceptionWorkload(2.5, 1)).toThrow(/agents = 2.5/);
  });
});
