import { describe, expect, it } from 'vitest';
import { scanNonFinite } from '../../src/sim/reliability/scan-non-finite';
import { assertFiniteState, NonFiniteStateError } from '../../src/sim/reliability/assert-finite-state';
import { World } from '../../src/sim/world/world';

describe('scanNonFinite: the state scanner the reliability tests rely on', () => {
  it('finds nothing in a fresh world', () => {
    const w = new World(8);
    w.add({ kind: 0, x: 1, y: 2 }, 0);
    expect(scanNonFinite(w, 'world')).toEqual([]);
    expect(() => assertFiniteState(w)).not.toThrow();
  });

  it('names the typed array and slot holding NaN or Infinity, also in unused slots', () => {
    const w = new World(8);
    w.add({ kind: 0, x: 1, y: 2 }, 0);
    w.headYaw[0] = Number.NaN;
    w.gazePointX[7] = Number.POSITIVE_INFINITY;
    const hits = scanNonFinite(w, 'world');
    expect(hits.map((h) => h.path)).toEqual(['world.headYaw[0]', 'world.gazePointX[7]']);
    expect(() => assertFiniteState(w, {}, 'at t=1 s')).toThrow(NonFiniteStateError);
    expect(() => assertFiniteState(w)).toThrow(/world\.headYaw\[0\] = NaN/);
  });

  it('descends into nested objects, arrays, Maps and Sets, and survives cycles', () => {
    const a: Record<string, unknown> = { n: 1, list: [1, 2, -Infinity], buf: new Float32Array([0, NaN]) };
    a.self = a;
    a.map = new Map([[3, { v: NaN }]]);
    a.set = new Set([Infinity]);
    const paths = scanNonFinite(a, 'sys').map((h) => h.path);
    expect(paths).toEqual(['sys.list[2]', 'sys.buf[1]', 'sys.map.get(3).v', 'sys.set.values[0]']);
  });

  it('reports extra state under its name', () => {
    const w = new World(2);
    expect(() => assertFiniteState(w, { gaze: { timers: new Float64Array([1, NaN]) } })).toThrow(/gaze\.timers\[1\]/);
  });
});
