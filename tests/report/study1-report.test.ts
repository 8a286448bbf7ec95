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

  it('null when a group is empty', () => {
    const t = trace([7]);
    t.people = [subject(1)];
    expect(computeStudy1(t).holds).toBeNull();
  });
});
