import { describe, expect, it } from 'vitest';
import { PerceivedBatch } from '../../../src/sim/attention/perceived-batch';
import type { PerceivedSet } from '../../../src/sim/attention/potential-targets';

describe('PerceivedBatch', () => {
  it('hands back what was put, job after job, and marks a job that does not fit', () => {
    const b = PerceivedBatch.create(4, 5, false);
    const mk = (n: number, base: number) => {
      const set = { count: n, slot: new Int32Array(8), uid: new Int32Array(8), kind: new Uint8Array(8), zone: new Int8Array(8), area: new Uint8Array(8), view: new Uint8Array(8), distM: new Float64Array(8), dx: new Float64Array(8), dy: new Float64Array(8), closingMps: new Float64Array(8) };
      for (let i = 0; i < n; i++) {
        set.slot[i] = base + i; set.uid[i] = 100 + base + i; set.kind[i] = i; set.zone[i] = -1 + i; set.area[i] = 1 + i; set.view[i] = i % 3;
        set.distM[i] = base + i + 0.5; set.dx[i] = -i; set.dy[i] = i / 3; set.closingMps[i] = i - 0.25;
      }
      return set as unknown as PerceivedSet;
    };
    expect(b.put(0, mk(2, 10))).toBe(0);
    expect(b.put(1, mk(4, 20))).toBe(1); // 2 + 4 > 5: one entry short
    expect(b.put(2, mk(3, 30))).toBe(0);
    expect(b.a.count[1]).toBe(-1);
    // A PerceivedSet-shaped receiver (the real one is exercised by the trace test above).
    const out = { count: 0, capacity: 8, slot: new Int32Array(8), uid: new Int32Array(8), kind: new Uint8Array(8), zone: new Int8Array(8), area: new Uint8Array(8), view: new Uint8Array(8), distM: new Float64Array(8), dx: new Float64Array(8), dy: new Float64Array(8), closingMps: new Float64Array(8), geometry: null as unknown, geometryBase: 0,
      clear() { this.count = 0; }, ensureCapacity() {}, resetDecision() {},
      fetchGeometry(i: number) { const g = this.geometry as { distM: Float64Array; dx: Float64Array }; this.distM[i] = g.distM[this.geometryBase + i]!; this.dx[i] = g.dx[this.geometryBase + i]!; } };
    expect(b.take(1, out as unknown as PerceivedSet)).toBe(false);
    expect(b.take(2, out as unknown as PerceivedSet)).toBe(true);
    expect(out.count).toBe(3);
    expect(Array.from(out.slot.subarray(0, 3))).toEqual([30, 31, 32]);
    expect(Array.from(out.uid.subarray(0, 3))).toEqual([130, 131, 132]);
    expect(Array.from(out.zone.subarray(0, 3))).toEqual([-1, 0, 1]);
    expect(Array.from(out.closingMps.subarray(0, 3))).toEqual([-0.25, 0.75, 1.75]);
    // Geometry comes on demand, entry by entry.
    expect(out.distM[1]).toBe(0);
    out.fetchGeometry(1);
    expect(out.distM[1]).toBe(31.5);
    expect(out.dx[1]).toBe(-1);
  });
});
