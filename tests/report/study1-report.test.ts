import { describe, expect, it } from 'vitest';
import { computeStudy1 } from '../../src/report/study1-report';
import type { TraceGaze } from '../../src/trace/trace-format';
import { gaze, subject, syntheticTrace } from '../trace/synthetic-trace';

describe('computeStudy1', () => {
  /** Subject 1 short-glancer: 0.5 s glances at a new target each; subject 2 long-glancer: 4 s gazes at two targets. */
  function trace(longTargets: number[]) {
    const t = syntheticTrace();
    t.durationS = 40;
    t.people = [subject(1), subject(2, { profile: { personality: 'introvert', glanceStyle: 'long' } })];
    const gs: TraceGaze[] = [];
    let id = 0;
    for (let i = 0; i < 40; i++) gs.push(gaze({ id: id++, agent: 1, start: i, end: i + 0.5, direction: 'entity', targetId: 100 + i, targetKind: 'person' }));
    for (let i = 0; i < 10; i++) gs.push(gaze({ id: id++, agent: 2, start: i * 4, end: i * 4 + 4, direction: 'entity', targetId: longTargets[i % longTargets.length]!, targetKind: 'shop' }));
    gs.push(gaze({ id: id++, agent: 2, start: 39, end: 40, direction: 'ground' }));
    t.gazes = gs;
    return t;
  }

  it('per subject: mean duration and distinct targets; groups by glance style; the observation holds', () => {
    const s = computeStudy1(trace([7, 8]));
    const [a, b] = s.subjects;
    expect([a!.uid, a!.glanceStyle, a!.meanDurationS, a!.distinctTargets]).toEqual([1, 'short', 0.5, 40]);
    expect([b!.uid, b!.glanceStyle, b!.meanDurationS, b!.distinctTargets]).toEqual([2, 'long', 4, 2]);
    expect(a!.windows.map((w) => w.distinctTargets)).toEqual([10, 10, 10, 10]);
    // 10 targets in each 10 s window, present all of it: 60 per minute; the long-glancer's 2 targets: 12 per minute.
    expect(a!.windows.map((w) => [w.presenceS, w.distinctPerMin])).toEqual([[10, 60], [10, 60], [10, 60], [10, 60]]);
    expect(b!.windows[0]!.distinctPerMin).toBe(12);
    expect(s.groups.short.meanDurationS).toBe(0.5);
    expect(s.groups.long.meanDistinctTargets).toBe(2);
    expect(s.holds).toBe(true);
  });

  it('reports that the observation fails when long-glancers glance shorter', () => {
    const t = trace([7]);
    for (const g of t.gazes) if (g.agent === 1) g.end = g.start + 0.9;
    for (const g of t.gazes) if (g.agent === 2 && g.direction === 'entity') g.end = g.start + 0.5;
    expect(computeStudy1(t).holds).toBe(false);
  });

  it('compares distinct targets per minute present: a long-glancer present for a quarter of a window is not counted as narrow', () => {
    // 400 s run, windows of 100 s. Short-glancer: present throughout, 1 new target every 10 s (6 per min).
    // Long-glancer A: present throughout, 4 s gazes at 2 targets. Long-glancer B: present 340-400 s only,
    // 12 new targets there (12 per min): the last window's long rate is the mean of A's and B's.
    const t = syntheticTrace();
    t.durationS = 400;
    t.people = [subject(1), subject(2, { profile: { personality: 'introvert', glanceStyle: 'long' } }), { ...subject(3, { profile: { personality: 'introvert', glanceStyle: 'long' } }), bornS: 340 }];
    const gs: TraceGaze[] = [];
    let id = 0;
    for (let i = 0; i < 40; i++) gs.push(gaze({ id: id++, agent: 1, start: i * 10, end: i * 10 + 0.5, direction: 'entity', targetId: 100 + i, targetKind: 'person' }));
    for (let i = 0; i < 100; i++) gs.push(gaze({ id: id++, agent: 2, start: i * 4, end: i * 4 + 4, direction: 'entity', targetId: 7 + (i % 2), targetKind: 'shop' }));
    for (let i = 0; i < 12; i++) gs.push(gaze({ id: id++, agent: 3, start: 340 + i * 5, end: 340 + i * 5 + 4, direction: 'entity', targetId: 500 + i, targetKind: 'shop' }));
    t.gazes = gs;
    const s = computeStudy1(t);
    const b = s.subjects.find((x) => x.uid === 3)!;
    expect(b.windows[3]!.presenceS).toBe(60);
    expect(b.windows[3]!.distinctPerMin).toBe(12);
    expect(b.windows[2]!.distinctPerMin).toBeNull();
    // Last window: short 10 targets / 100 s = 6 per min; long: mean of A (2 / 100 s = 1.2) and B (12): 6.6 per min.
    expect(s.groups.short.windows[3]!.meanDistinctPerMin).toBeCloseTo(6, 9);
    expect(s.groups.long.windows[3]!.meanDistinctPerMin).toBeCloseTo(6.6, 9);
    expect(s.holds).toBe(false);
    // Counts alone would say the short-glancer picks more (10 vs mean 7): the rate is the stricter, fairer check.
    expect(s.groups.long.windows[3]!.meanDistinctTargets).toBe(7);
  });

  it('null when a group is empty', () => {
    const t = trace([7]);
    t.people = [subject(1)];
    expect(computeStudy1(t).holds).toBeNull();
  });
});
