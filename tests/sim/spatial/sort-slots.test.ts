import { describe, expect, it } from 'vitest';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { sortSlotRange, sortSlotsAscending } from '../../../src/sim/spatial/sort-slots';

describe('sortSlotsAscending', () => {
  it('sorts any prefix ascending in place, for short and long lists, runs and duplicates', () => {
    const rng = new RngStreams(7).stream('sort');
    for (const n of [0, 1, 2, 5, 24, 25, 47, 48, 49, 100, 1000, 4097]) {
      for (const kind of ['random', 'runs', 'dups', 'sorted', 'reversed']) {
        const ids = new Int32Array(n + 3).fill(-99);
        for (let i = 0; i < n; i++) {
          ids[i] = kind === 'random' ? Math.floor(rng.next() * 1e6)
            : kind === 'runs' ? (i % 37) * 1000 + Math.floor(i / 37)
            : kind === 'dups' ? Math.floor(rng.next() * 5)
            : kind === 'sorted' ? i : n - i;
        }
        const expected = Array.from(ids.subarray(0, n)).sort((a, b) => a - b);
        sortSlotsAscending(ids, n, new Int32Array(n));
        expect(Array.from(ids.subarray(0, n))).toEqual(expected);
        // Entries beyond the count are untouched.
        expect(Array.from(ids.subarray(n))).toEqual([-99, -99, -99]);
      }
    }
  });
  it('sortSlotRange sorts only ids[from, to), leaving the rest untouched', () => {
    const rng = new RngStreams(8).stream('range');
    for (const [from, to] of [[0, 0], [3, 3], [5, 6], [7, 30], [10, 110], [1, 1500]] as const) {
      const ids = Int32Array.from({ length: to + 4 }, () => Math.floor(rng.next() * 1e5));
      const before = Array.from(ids);
      sortSlotRange(ids, from, to, new Int32Array(to));
      expect(Array.from(ids.subarray(0, from))).toEqual(before.slice(0, from));
      expect(Array.from(ids.subarray(from, to))).toEqual(before.slice(from, to).sort((a, b) => a - b));
      expect(Array.from(ids.subarray(to))).toEqual(before.slice(to));
    }
  });
});
