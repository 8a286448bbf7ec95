import { describe, expect, it } from 'vitest';
import { GazeMemory } from '../../../src/sim/decision/memory';
import { GazeMode } from '../../../src/sim/world/world';
import { addObject, addPerson, gazeEvents, harness } from '../behaviour/gaze-test-world';

describe('memory of recent targets', () => {
  it('remembers a uid until its time, per subject slot', () => {
    const m = new GazeMemory(4);
    m.ensure(2);
    m.remember(0, 42, 10);
    expect(m.has(0, 42, 9.99)).toBe(true);
    expect(m.has(0, 42, 10)).toBe(false);
    expect(m.has(1, 42, 5)).toBe(false);
  });
  it('keeps the last `capacity` targets, overwriting the oldest; re-remembering refreshes', () => {
    const m = new GazeMemory(2);
    m.remember(0, 1, 100);
    m.remember(0, 2, 100);
    m.remember(0, 1, 200); // refresh, no new entry
    expect(m.entries(0, 0).map((e) => e.uid)).toEqual([1, 2]);
    m.remember(0, 3, 100);
    expect(m.has(0, 1, 0)).toBe(false);
    expect(m.has(0, 2, 0)).toBe(true);
    expect(m.has(0, 3, 0)).toBe(true);
    m.clear(0);
    expect(m.entries(0, 0)).toEqual([]);
  });
  it('liveUids lists exactly the uids `has` accepts at that time', () => {
    const m = new GazeMemory(4);
    m.ensure(3);
    m.remember(1, 5, 10);
    m.remember(1, 6, 20);
    m.remember(1, 7, 5);
    m.remember(2, 9, 100);
    const out = new Int32Array(4);
    for (const now of [0, 4.99, 5, 9.99, 10, 19.99, 20, 50]) {
      const n = m.liveUids(1, now, out);
      const live = Array.from(out.subarray(0, n)).sort((a, b) => a - b);
      expect(live).toEqual([5, 6, 7, 9].filter((u) => m.has(1, u, now)));
    }
    expect(m.liveUids(7, 0, out)).toBe(0);
  });
  it('capacity 0 remembers nothing', () => {
    const m = new GazeMemory(0);
    m.remember(0, 1, 100);
    expect(m.has(0, 1, 0)).toBe(false);
  });

  /** A waiting subject with two lamps ahead that it always looks at (look 1, no fallback possible while eligible). */
  function twoLamps(patch: unknown) {
    const base = { seed: 3, watchfulness: { enabled: false }, waiting: { table: { social: { object: { look: 1, minS: 0.5, maxS: 0.5, avgS: 0.5 } } } } };
    const h = harness('waiting', [base, patch].reduce((a, b) => mergeDeep(a, b)));
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    addObject(w, 'lamp', 2, 0.3);
    addObject(w, 'lamp', 2, -0.3);
    h.run(30);
    return { h, s };
  }

  it('in the behaviour, a target looked at is not picked again while remembered (10 s by default)', () => {
    const { h } = twoLamps({ profiles: { glanceStyle: { short: { memoryScale: 1 }, long: { memoryScale: 1 } } } });
    // With both lamps remembered the subject falls back; a lamp never comes back within 10 s of its gaze's end.
    const entityStarts = gazeEvents(h.events).filter((e) => e.type === 'gaze-start' && e.gaze.direction === 'entity');
    expect(entityStarts.length).toBeGreaterThanOrEqual(4);
    for (let i = 1; i < entityStarts.length; i++) {
      const prev = entityStarts.slice(0, i).filter((e) => e.gaze.targetId === entityStarts[i]!.gaze.targetId).pop();
      if (prev) expect(entityStarts[i]!.gaze.start - (prev.gaze.start + prev.gaze.plannedS)).toBeGreaterThanOrEqual(10);
    }
  });

  it('without memory the subject keeps returning to the same few targets back to back', () => {
    const { h } = twoLamps({ memory: { capacity: 0 } });
    const entityStarts = gazeEvents(h.events).filter((e) => e.type === 'gaze-start' && e.gaze.direction === 'entity');
    let quickRepeat = false;
    for (let i = 1; i < entityStarts.length; i++) {
      const prev = entityStarts.slice(0, i).filter((e) => e.gaze.targetId === entityStarts[i]!.gaze.targetId).pop();
      if (prev && entityStarts[i]!.gaze.start - prev.gaze.end < 10) quickRepeat = true;
    }
    expect(quickRepeat).toBe(true);
  });

  it('own objects are exempt (ownObjectsExempt): a subject may look at its phone again at once', () => {
    const h = harness('waiting', { seed: 4, watchfulness: { enabled: false } });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    const phone = addObject(w, 'phone', 0.3, 0, { owner: s });
    h.run(60);
    const starts = gazeEvents(h.events).filter((e) => e.type === 'gaze-start' && e.gaze.direction === 'entity');
    expect(starts.length).toBeGreaterThan(3);
    for (const e of starts) expect(e.gaze.targetId).toBe(w.uid[phone]);
    expect(w.gazeMode[s]).toBe(GazeMode.entity);
  });
});

function mergeDeep(a: unknown, b: unknown): unknown {
  if (typeof a !== 'object' || a === null || typeof b !== 'object' || b === null) return b;
  const out: Record<string, unknown> = { ...(a as Record<string, unknown>) };
  for (const [k, v] of Object.entries(b as Record<string, unknown>)) out[k] = k in out ? mergeDeep(out[k], v) : v;
  return out;
}
