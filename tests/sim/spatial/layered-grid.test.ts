import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { RngStreams, type Rng } from '../../../src/sim/random/rng-streams';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { LayeredGrid } from '../../../src/sim/spatial/layered-grid';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { Flag, World } from '../../../src/sim/world/world';

/**
 * A world like the crowd's: `statics` non-moving objects first (some unperceivable), then
 * `movers` moving people, some removed again.
 */
function streetLike(rng: Rng, statics: number, movers: number, side: number, opts: { unperceivable?: number; removeMovers?: number } = {}): World {
  const w = new World(16);
  for (let i = 0; i < statics; i++) {
    const flags = rng.next() < (opts.unperceivable ?? 0.05) ? Flag.unperceivable : 0;
    w.add({ kind: 2, x: rng.next() * side, y: rng.next() * side * 0.4, flags }, 0);
  }
  for (let i = 0; i < movers; i++) w.add({ kind: 0, x: rng.next() * side, y: rng.next() * side * 0.4, vx: 1, flags: Flag.moving }, 0);
  for (let i = statics; i < w.count; i++) if (rng.next() < (opts.removeMovers ?? 0.1)) w.remove(i);
  return w;
}

const ids = (b: NeighbourBuffer): number[] => Array.from(b.ids.subarray(0, b.count));

/** Queries both around every `stride`-th slot and at random points (inside and far outside); expects identical lists. */
function expectSame(world: World, grid: LayeredGrid, radii: number[], rng: Rng, stride = 1, extra = 40): number {
  const ref = new BruteForceIndex();
  const a = new NeighbourBuffer(4);
  const b = new NeighbourBuffer(4);
  let found = 0;
  const check = (x: number, y: number, r: number, self: number): void => {
    grid.query(world, x, y, r, self, a);
    ref.query(world, x, y, r, self, b);
    if (a.count !== b.count || ids(a).some((v, i) => v !== b.ids[i])) expect({ x, y, r, self, got: ids(a) }).toEqual({ x, y, r, self, got: ids(b) });
    found += b.count;
  };
  for (const r of radii) {
    for (let i = 0; i < world.count; i += stride) check(world.posX[i]!, world.posY[i]!, r, i);
    for (let k = 0; k < extra; k++) check((rng.next() - 0.25) * 400, (rng.next() - 0.25) * 200, r, -1);
  }
  return found;
}

describe('LayeredGrid equals the brute-force reference exactly (same slots, same ascending order)', () => {
  const streams = new RngStreams(20261216);

  it('freezes the non-moving prefix and answers from its candidate lists, then the moving grid', () => {
    const rng = streams.stream('street');
    const world = streetLike(rng, 900, 700, 200);
    const grid = new LayeredGrid();
    grid.rebuild(world);
    expect(grid.staticEnd).toBe(900);
    // The first radius queried gets the candidate lists; the other radii use the static grid.
    const found = expectSame(world, grid, [25, 7.6, 3.6, 0, 60], rng);
    expect(grid.listEntries).toBeGreaterThan(0);
    expect(found).toBeGreaterThan(50000);
    // The lists stay within their budget (entries per static, default 160, plus a constant).
    expect(grid.listEntries).toBeLessThanOrEqual(900 * 160 + 4096);
  });

  it('stays equal over many steps of moving, spawning and leaving movers, with statics removed or hidden after a rebuild', () => {
    const rng = streams.stream('steps');
    const world = streetLike(rng, 400, 500, 120);
    const grid = new LayeredGrid({ staticCellM: 3 });
    for (let step = 0; step < 12; step++) {
      for (let i = 400; i < world.count; i++) {
        if (!world.isActive(i)) continue;
        world.posX[i] = world.posX[i]! + (rng.next() - 0.5) * 6;
        world.posY[i] = world.posY[i]! + (rng.next() - 0.5) * 6;
      }
      for (let k = 0; k < 8; k++) world.remove(400 + Math.floor(rng.next() * (world.count - 400)));
      for (let k = 0; k < 8; k++) world.add({ kind: 0, x: rng.next() * 120, y: rng.next() * 48, flags: Flag.moving }, step);
      grid.rebuild(world);
      expect(grid.staticEnd).toBe(400);
      expectSame(world, grid, [25, 7.6], rng, 3, 10);
    }
    expect(grid.invalidations).toBe(0);
    // Flags are re-read at query time: a static made unperceivable after the rebuild is not returned.
    world.flags[7] = world.flags[7]! | Flag.unperceivable;
    expectSame(world, grid, [25], rng, 5, 5);
  });

  it('notices frozen statics that moved, left or were replaced, and stays exact (then stops freezing)', () => {
    const rng = streams.stream('changed');
    const world = streetLike(rng, 300, 200, 100);
    const grid = new LayeredGrid();
    grid.rebuild(world);
    expectSame(world, grid, [25], rng, 4, 5);
    // A static moved: seen at the next rebuild, the layer is frozen again from the new positions.
    world.posX[10] = world.posX[10]! + 30;
    grid.rebuild(world);
    expect(grid.invalidations).toBe(1);
    expect(grid.staticEnd).toBe(300);
    expectSame(world, grid, [25, 5], rng, 4, 5);
    // A static removed and its slot taken by a mover: the prefix now ends there.
    world.remove(120);
    world.add({ kind: 0, x: 50, y: 20, flags: Flag.moving }, 1);
    grid.rebuild(world);
    expect(grid.invalidations).toBe(2);
    expect(grid.staticEnd).toBe(120);
    expectSame(world, grid, [25, 5], rng, 4, 5);
    // One more change: the grid gives up freezing and indexes everything as moving.
    world.posY[3] = world.posY[3]! - 10;
    grid.rebuild(world);
    expect(grid.invalidations).toBe(3);
    expect(grid.staticEnd).toBe(0);
    expectSame(world, grid, [25, 5], rng, 4, 5);
  });

  it('switches its candidate lists to another radius queried many times in a row', () => {
    const rng = streams.stream('switch');
    const world = streetLike(rng, 500, 100, 150);
    const grid = new LayeredGrid();
    grid.rebuild(world);
    expectSame(world, grid, [25], rng, 50, 0);
    const before = grid.listEntries;
    // 600 queries at 10 m: after 256 in a row the lists are rebuilt for 10 m (fewer entries).
    expectSame(world, grid, [10], rng, 1, 0);
    expect(grid.listEntries).toBeLessThan(before);
    expectSame(world, grid, [10, 25], rng, 7, 10);
  });

  it('with non-finite positions (they end the frozen prefix), points and radii, like the reference', () => {
    const rng = streams.stream('odd');
    const world = streetLike(rng, 300, 100, 60);
    world.posX[200] = NaN;
    world.posY[350] = Infinity;
    const grid = new LayeredGrid();
    grid.rebuild(world);
    expect(grid.staticEnd).toBe(200);
    expectSame(world, grid, [4, -4, NaN, Infinity], rng, 5, 10);
    const ref = new BruteForceIndex();
    const a = new NeighbourBuffer();
    const b = new NeighbourBuffer();
    for (const [x, y, r] of [[NaN, 0, 5], [Infinity, 3, 5], [Infinity, 3, Infinity], [-Infinity, Infinity, Infinity], [4, 4, Infinity], [1e9, 1e9, 25]]) {
      grid.query(world, x!, y!, r!, -1, a);
      ref.query(world, x!, y!, r!, -1, b);
      expect(ids(a)).toEqual(ids(b));
    }
  });

  it('a world with too few non-moving slots is indexed as all moving (same answers)', () => {
    const rng = streams.stream('few');
    const world = streetLike(rng, 10, 300, 60);
    const grid = new LayeredGrid();
    grid.rebuild(world);
    expect(grid.staticEnd).toBe(0);
    expectSame(world, grid, [7.6, 25], rng, 2, 10);
  });

  it('property: any street-like world, any query point and radius, equals the reference', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 64, max: 400 }),
        fc.integer({ min: 0, max: 300 }),
        fc.double({ min: 5, max: 300, noNaN: true }),
        fc.double({ min: 0.5, max: 12, noNaN: true }),
        fc.double({ min: 0, max: 60, noNaN: true }),
        fc.array(fc.tuple(fc.double({ min: -100, max: 400, noNaN: true }), fc.double({ min: -100, max: 200, noNaN: true })), { minLength: 1, maxLength: 40 }),
        fc.integer({ min: 1, max: 1 << 30 }),
        (statics, movers, side, cellM, radius, points, seed) => {
          const rng = new RngStreams(seed).stream('world');
          const world = streetLike(rng, statics, movers, side);
          const grid = new LayeredGrid({ staticCellM: cellM });
          grid.rebuild(world);
          const ref = new BruteForceIndex();
          const a = new NeighbourBuffer(4);
          const b = new NeighbourBuffer(4);
          // Points near entities too (within a radius of one), where the lists' edges matter.
          const near = points.map(([x, y], k): [number, number] => {
            const e = (k * 7919) % world.count;
            return [world.posX[e]! + (x / 500) * radius, world.posY[e]! + (y / 300) * radius];
          });
          // The first radius gets the candidate lists; half of it goes to the static grid.
          for (const r of [radius, radius / 2]) {
            for (const [x, y] of [...points, ...near]) {
              grid.query(world, x, y, r, -1, a);
              ref.query(world, x, y, r, -1, b);
              expect(ids(a)).toEqual(ids(b));
            }
          }
        },
      ),
      { numRuns: 60, seed: 8 },
    );
  });

  it('rejects bad options naming the option, value and expectation', () => {
    expect(() => new LayeredGrid({ staticCellM: 0 })).toThrow(/staticCellM = 0; expected a finite number of metres above 0/);
    expect(() => new LayeredGrid({ maxListEntriesPerStatic: 0.5 })).toThrow(/maxListEntriesPerStatic = 0.5; expected a finite number >= 1/);
    expect(() => new LayeredGrid({ minStatics: 0 })).toThrow(/minStatics = 0; expected a whole number >= 1/);
  });
});
