import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { World } from '../../../src/sim/world/world';

/**
 * The slot-reuse rule as a plain model: `add` takes the lowest free slot below `count`, else
 * slot `count`; `remove` frees a slot and trims `count` past every free slot at its end.
 */
class SlotModel {
  readonly active: boolean[] = [];
  count = 0;
  add(): number {
    for (let s = 0; s < this.count; s++) if (!this.active[s]) { this.active[s] = true; return s; }
    this.active[this.count] = true;
    return this.count++;
  }
  remove(slot: number): void {
    this.active[slot] = false;
    while (this.count > 0 && !this.active[this.count - 1]) this.count--;
  }
}

describe('World', () => {
  it('reuses the lowest free slot and trims its count, as the plain model does, over any sequence of adds and removes', () => {
    fc.assert(fc.property(fc.array(fc.tuple(fc.boolean(), fc.nat(63)), { minLength: 1, maxLength: 300 }), (ops) => {
      const w = new World(4);
      const m = new SlotModel();
      for (const [add, pick] of ops) {
        if (add || m.count === 0) {
          expect(w.add({ kind: 0, x: 0, y: 0 }, 0)).toBe(m.add());
        } else {
          const live = m.active.map((a, s) => (a ? s : -1)).filter((s) => s >= 0 && s < m.count);
          const slot = live[pick % live.length]!;
          w.remove(slot);
          m.remove(slot);
        }
        expect(w.count).toBe(m.count);
      }
    }), { seed: 7, numRuns: 300 });
  });

  it('a shared world keeps its arrays in SharedArrayBuffers through growth, keeps their contents and counts each replacement', () => {
    const w = new World(2, { shared: true });
    const g0 = w.generation;
    const a = w.add({ kind: 0, x: 1.5, y: -2 }, 0);
    for (let i = 0; i < 40; i++) w.add({ kind: 1, x: i, y: i }, 0);
    expect(w.generation).toBeGreaterThan(g0);
    expect(w.posX.buffer).toBeInstanceOf(SharedArrayBuffer);
    expect(w.gazeTarget.buffer).toBeInstanceOf(SharedArrayBuffer);
    expect([w.posX[a], w.posY[a], w.posX[40]]).toEqual([1.5, -2, 39]);
    expect(new World(2).posX.buffer).toBeInstanceOf(ArrayBuffer);
  });
});
