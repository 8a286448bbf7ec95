import { describe, expect, it } from 'vitest';
import { RngStreams, type Rng } from '../../../src/sim/random/rng-streams';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { UniformGrid } from '../../../src/sim/spatial/uniform-grid';
import { Flag, World } from '../../../src/sim/world/world';

/** A world of `n` people placed by `place` (returns x, y), with `removeShare` of them removed again. */
function makeWorld(rng: Rng, n: number, place: (rng: Rng) => [number, number], removeShare = 0, unperceivableShare = 0): World {
  const w = new World(16);
  for (let i = 0; i < n; i++) {
    const [x, y] = place(rng);
    const flags = rng.next() < unperceivableShare ? Flag.unperceivable : 0;
    w.add({ kind: 0, x, y, flags }, 0);
  }
  for (let i = 0; i < w.count; i++) if (rng.next() < removeShare) w.remove(i);
  return w;
}

/** Queries both indexes around every slot (and a few arbitrary points) and expects identical lists. */
function expectSameAsReference(world: World, grid: UniformGrid, radii: number[], rng: Rng, extraPoints = 50): number {
  const ref = new BruteForceIndex();
  grid.rebuild(world);
  ref.rebuild(world);
  const a = new NeighbourBuffer(4);
  const b = new NeighbourBuffer(4);
  let compared = 0;
  let found = 0;
  const check = (x: number, y: number, r: number, self: number) => {
    grid.query(world, x, y, r, self, a);
    ref.query(world, x, y, r, self, b);
    const ga = Array.from(a.ids.subarray(0, a.count));
    const gb = Array.from(b.ids.subarray(0, b.count));
    if (ga.length !== gb.length || ga.some((v, i) => v !== gb[i])) {
      expect({ x, y, r, self, grid: ga }).toEqual({ x, y, r, self, grid: gb });
    }
    compared++;
    found += gb.length;
  };
  for (const r of radii) {
    for (let i = 0; i < world.count; i++) check(world.posX[i]!, world.posY[i]!, r, i);
    for (let k = 0; k < extraPoints; k++) {
      // Points inside and well outside the entities' box, with no self.
      const x = (rng.next() - 0.5) * 3 * (grid.cols * grid.cellM) + grid.minX + (grid.cols * grid.cellM) / 2;
      const y = (rng.next() - 0.5) * 3 * (grid.rows * grid.cellM) + grid.minY + (grid.rows * grid.cellM) / 2;
      check(x, y, r, -1);
    }
  }
  expect(compared).toBeGreaterThan(0);
  return found;
}

describe('UniformGrid equals the brute-force reference exactly (same slots, same ascending order)', () => {
  const streams = new RngStreams(20240508);

  it('on uniform random worlds of various sizes, densities, radii and cell sizes', () => {
    const rng = streams.stream('uniform');
    let found = 0;
    for (const n of [0, 1, 2, 17, 200, 1500]) {
      for (const density of [0.01, 0.1, 2]) {
        const side = Math.sqrt(Math.max(n, 1) / density);
        for (const cellSizeM of [0.5, 4, 7.6, 30]) {
          const world = makeWorld(rng, n, (g) => [(g.next() - 0.5) * side, g.next() * side]);
          found += expectSameAsReference(world, new UniformGrid({ cellSizeM }), [0, 0.45, 3.6, 7.6, 25], rng, 10);
        }
      }
    }
    // The worlds are not trivially empty: many neighbours were compared.
    expect(found).toBeGreaterThan(100000);
  });

  it('with removed (inactive) and unperceivable entities, which neither returns', () => {
    const rng = streams.stream('removed');
    for (let rep = 0; rep < 6; rep++) {
      const world = makeWorld(rng, 800, (g) => [g.next() * 80, g.next() * 80], 0.3, 0.1);
      const grid = new UniformGrid({ cellSizeM: 5 });
      expectSameAsReference(world, grid, [2, 7.6, 25], rng);
      // Removed after the rebuild: the grid re-reads flags at query time, so still equal.
      grid.rebuild(world);
      for (let i = 0; i < world.count; i += 7) world.remove(i);
      const a = new NeighbourBuffer();
      const b = new NeighbourBuffer();
      const ref = new BruteForceIndex();
      for (let i = 0; i < world.count; i++) {
        grid.query(world, world.posX[i]!, world.posY[i]!, 7.6, i, a);
        ref.query(world, world.posX[i]!, world.posY[i]!, 7.6, i, b);
        expect(Array.from(a.ids.subarray(0, a.count))).toEqual(Array.from(b.ids.subarray(0, b.count)));
      }
    }
  });

  it('on clustered worlds and with many entities in one cell (large results are merge-sorted)', () => {
    const rng = streams.stream('clustered');
    for (let rep = 0; rep < 4; rep++) {
      const centres = Array.from({ length: 5 }, () => [rng.next() * 200, rng.next() * 200] as const);
      const world = makeWorld(rng, 1200, (g) => {
        const c = centres[Math.floor(g.next() * centres.length)]!;
        return [c[0] + (g.next() - 0.5) * 3, c[1] + (g.next() - 0.5) * 3];
      });
      expectSameAsReference(world, new UniformGrid({ cellSizeM: 4 }), [1, 7.6, 60], rng);
    }
    // Everyone on one point and in one cell: results of ~n entries, exact ties at distance 0.
    const pile = makeWorld(rng, 600, () => [3.25, -1.5], 0.2);
    expect(expectSameAsReference(pile, new UniformGrid({ cellSizeM: 2 }), [0, 1], rng)).toBeGreaterThan(400 * 400);
  });

  it('sorts results through its bit set (dense slot ranges) and falls back for sparse ones, leaving the set clear', () => {
    const rng = streams.stream('bitset');
    // 20,000 slots on a 100 m line: each 4 m cell holds slots from all over the range, so a
    // result of 15 to 30 spans ~620 words of the set (over the limit: merge sort). Then a
    // block of 200 consecutive slots on a small square, queried from within: a dense range
    // (bit set). Queries alternate, so a bit left set by one would show in the next.
    const world = new World(16);
    for (let i = 0; i < 20000; i++) {
      if (i >= 8000 && i < 8200) world.add({ kind: 0, x: 500 + rng.next() * 20, y: 500 + rng.next() * 20 }, 0);
      else world.add({ kind: 0, x: rng.next() * 100, y: rng.next() * 3 }, 0);
    }
    const grid = new UniformGrid({ cellSizeM: 4 });
    const ref = new BruteForceIndex();
    grid.rebuild(world);
    ref.rebuild(world);
    const a = new NeighbourBuffer(4);
    const b = new NeighbourBuffer(4);
    let sparse = 0;
    let dense = 0;
    for (let k = 0; k < 200; k++) {
      const onLine = k % 2 === 0;
      const x = onLine ? rng.next() * 100 : 500 + rng.next() * 20;
      const y = onLine ? rng.next() * 3 : 500 + rng.next() * 20;
      const r = onLine ? 0.28 + rng.next() * 0.08 : 3 + rng.next() * 8;
      grid.query(world, x, y, r, -1, a);
      ref.query(world, x, y, r, -1, b);
      expect(Array.from(a.ids.subarray(0, a.count))).toEqual(Array.from(b.ids.subarray(0, b.count)));
      if (b.count > 12) {
        const words = (b.ids[b.count - 1]! >>> 5) - (b.ids[0]! >>> 5);
        if (words > 16 * b.count + 16) sparse++;
        else dense++;
      }
    }
    expect(sparse).toBeGreaterThan(10);
    expect(dense).toBeGreaterThan(10);
  });

  it('at huge, tiny and mixed-scale coordinates (cells grow instead of memory) and at the exact radius', () => {
    const rng = streams.stream('huge');
    const far = makeWorld(rng, 500, (g) => [1e12 + g.next() * 100, -3e11 + g.next() * 100]);
    expectSameAsReference(far, new UniformGrid({ cellSizeM: 4 }), [7.6, 25], rng);
    // Outliers a trillion metres apart: the grid must stay small (budget) and exact.
    const spread = makeWorld(rng, 500, (g) => (g.next() < 0.02 ? [(g.next() - 0.5) * 1e13, (g.next() - 0.5) * 1e13] : [g.next() * 50, g.next() * 50]));
    const grid = new UniformGrid({ cellSizeM: 1 });
    expectSameAsReference(spread, grid, [3, 7.6, 1e12], rng);
    expect(grid.cellTotal).toBeLessThanOrEqual(Math.max(1024, 4 * 500));
    // Beyond the float range: the extent overflows to Infinity.
    const extreme = makeWorld(rng, 50, (g) => [(g.next() - 0.5) * 1.5e308 * 2, (g.next() - 0.5) * 1.5e308 * 2]);
    expectSameAsReference(extreme, new UniformGrid(), [1e300, Infinity], rng);
    // Neighbours exactly on the radius are included by both (<=), in both axes and diagonals.
    const ring = new World(16);
    ring.add({ kind: 0, x: 0, y: 0 }, 0);
    for (const [x, y] of [[7.6, 0], [-7.6, 0], [0, 7.6], [0, -7.6], [3, 4], [-3, -4], [7.600000000000001, 0]]) ring.add({ kind: 0, x: x!, y: y! }, 0);
    expectSameAsReference(ring, new UniformGrid({ cellSizeM: 7.6 }), [7.6, 5, 3.8], rng);
    const g = new UniformGrid({ cellSizeM: 7.6 });
    g.rebuild(ring);
    const out = new NeighbourBuffer();
    g.query(ring, 0, 0, 7.6, 0, out);
    expect(Array.from(out.ids.subarray(0, out.count))).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('with non-finite positions, query points and radii, and negative radii, like the reference', () => {
    const rng = streams.stream('odd');
    const world = makeWorld(rng, 300, (g) => [g.next() * 30, g.next() * 30]);
    world.posX[5] = NaN;
    world.posY[9] = Infinity;
    world.posX[11] = -Infinity;
    expectSameAsReference(world, new UniformGrid({ cellSizeM: 3 }), [4, -4, NaN, Infinity], rng);
    const grid = new UniformGrid({ cellSizeM: 3 });
    grid.rebuild(world);
    const ref = new BruteForceIndex();
    const a = new NeighbourBuffer();
    const b = new NeighbourBuffer();
    for (const [x, y, r] of [[NaN, 0, 5], [Infinity, 3, 5], [Infinity, 3, Infinity], [-Infinity, Infinity, Infinity], [4, 4, Infinity]]) {
      grid.query(world, x!, y!, r!, -1, a);
      ref.query(world, x!, y!, r!, -1, b);
      expect(Array.from(a.ids.subarray(0, a.count))).toEqual(Array.from(b.ids.subarray(0, b.count)));
    }
  });

  it('over many steps of moving, spawning and leaving entities, reusing its buffers', () => {
    const rng = streams.stream('moving');
    const world = makeWorld(rng, 400, (g) => [g.next() * 60, g.next() * 60]);
    const grid = new UniformGrid({ cellSizeM: 4 });
    for (let step = 0; step < 30; step++) {
      for (let i = 0; i < world.count; i++) {
        world.posX[i] = world.posX[i]! + (rng.next() - 0.5) * 4;
        world.posY[i] = world.posY[i]! + (rng.next() - 0.3) * 4;
      }
      for (let k = 0; k < 10; k++) world.remove(Math.floor(rng.next() * world.count));
      for (let k = 0; k < 10; k++) world.add({ kind: 0, x: rng.next() * 60, y: rng.next() * 60 }, step);
      expectSameAsReference(world, grid, [7.6], rng, 5);
    }
    // Steady state: rebuilding again allocates no new buffers.
    const items = grid.cellItems;
    const starts = grid.cellStart;
    grid.rebuild(world);
    expect(grid.cellItems).toBe(items);
    expect(grid.cellStart).toBe(starts);
  });

  it('rejects a bad cell size naming the option, value and expectation', () => {
    expect(() => new UniformGrid({ cellSizeM: 0 })).toThrow(/cellSizeM = 0; expected a finite number of metres above 0/);
    expect(() => new UniformGrid({ cellSizeM: NaN })).toThrow(/cellSizeM = NaN/);
    expect(() => new UniformGrid({ maxCellsPerEntity: 0.5 })).toThrow(/maxCellsPerEntity = 0.5; expected a finite number >= 1/);
  });
});
