import { describe, expect, it } from 'vitest';
import { PeopleGrid } from '../../../src/sim/crowd/people-grid';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { Kind } from '../../../src/sim/world/entity-kind';
import { Flag, World } from '../../../src/sim/world/world';

/** The people among the reference's answer, in its (ascending) order. */
function referencePeople(w: World, x: number, y: number, r: number, self: number): number[] {
  const out = new NeighbourBuffer(8);
  new BruteForceIndex().query(w, x, y, r, self, out);
  return Array.from(out.ids.subarray(0, out.count)).filter((s) => w.has(s, Flag.person));
}

function answer(g: PeopleGrid, w: World, x: number, y: number, r: number, self: number): number[] {
  const out = new NeighbourBuffer(2);
  g.query(w, x, y, r, self, out);
  return Array.from(out.ids.subarray(0, out.count));
}

describe('PeopleGrid', () => {
  it('returns exactly the people the brute-force reference returns, ascending, whatever the cell size', () => {
    const rng = new RngStreams(7).stream('test:people-grid');
    const w = new World(16);
    // Static objects first (never indexed by the grid), then people and carried objects mixed,
    // some outside the bounds, one unperceivable person, one with a non-finite position.
    for (let k = 0; k < 60; k++) w.add({ kind: Kind.picket, x: rng.next() * 40, y: rng.next() * 20 }, 0);
    const from = w.count;
    for (let k = 0; k < 400; k++) {
      const person = rng.next() < 0.8;
      const x = -5 + rng.next() * 50, y = -5 + rng.next() * 30;
      w.add({ kind: person ? Kind.person : Kind.phone, x, y, flags: Flag.moving }, 0);
    }
    w.add({ kind: Kind.person, x: 10, y: 10, flags: Flag.unperceivable }, 0);
    const odd = w.add({ kind: Kind.person, x: Number.NaN, y: 3 }, 0);
    // Holes: removed people are skipped.
    for (let s = from; s < from + 40; s += 7) w.remove(s);
    for (const cell of [0.7, 2, 3, 9]) {
      const g = new PeopleGrid(0, 0, 40, 20, cell, 3);
      g.rebuild(w, from);
      for (let q = 0; q < 300; q++) {
        const self = from + Math.floor(rng.next() * (w.count - from));
        const x = -8 + rng.next() * 56, y = -8 + rng.next() * 36, r = rng.next() * 6;
        expect(answer(g, w, x, y, r, self)).toEqual(referencePeople(w, x, y, r, self));
      }
      // queryAround: the point of the person itself, the radius given at construction.
      const out = new NeighbourBuffer(2);
      const p = from + 3;
      g.queryAround(w, p, out);
      expect(Array.from(out.ids.subarray(0, out.count))).toEqual(referencePeople(w, w.posX[p]!, w.posY[p]!, 3, p));
      expect(answer(g, w, 0, 3, 1e9, -1)).not.toContain(odd);
    }
  });

  it('re-reads flags at query time (a person removed after the rebuild is gone) and keeps rebuild positions', () => {
    const w = new World(8);
    const a = w.add({ kind: Kind.person, x: 0, y: 0 }, 0);
    const b = w.add({ kind: Kind.person, x: 1, y: 0 }, 0);
    const c = w.add({ kind: Kind.person, x: 2, y: 0 }, 0);
    const g = new PeopleGrid(-10, -10, 10, 10, 3, 3);
    g.rebuild(w, 0);
    w.remove(b);
    w.posX[c] = 50;
    expect(answer(g, w, 0, 0, 2.5, a)).toEqual([c]);
  });

  it('rejects a bad cell size naming it', () => {
    expect(() => new PeopleGrid(0, 0, 1, 1, 0, 3)).toThrow(/cellM = 0/);
  });
});
