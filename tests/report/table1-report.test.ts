import { describe, expect, it } from 'vitest';
import { computeTable1, table1KeyOf } from '../../src/report/table1-report';
import type { Trace, TraceGaze } from '../../src/trace/trace-format';
import { gaze, syntheticTrace } from '../trace/synthetic-trace';

function waitingTrace(gazes: TraceGaze[], exposures: Trace['exposures']): Trace {
  const t = syntheticTrace();
  t.situation = 'waiting';
  t.gazes = gazes;
  t.exposures = exposures;
  return t;
}

const look = (id: number, agent: number, start: number, end: number, targetType: string, extra: Partial<TraceGaze> = {}) => {
  const [zone, type] = targetType.split('.') as [TraceGaze['zone'], string];
  return gaze({ id, agent, start, end, situation: 'waiting', direction: 'entity', targetId: 9, targetKind: type === 'person' ? 'person' : 'bench', targetType, zone, reason: 'choice', ...extra });
};

describe('computeTable1', () => {
  it('exposure from the last summary per subject, looked time per zone and type, share and mean duration', () => {
    const t = computeTable1(
      waitingTrace(
        [look(0, 1, 0, 10, 'social.person'), look(1, 1, 10, 14, 'social.person'), look(2, 2, 0, 6, 'intimate.object'), look(3, 2, 6, 8, 'social.person', { endCause: 'run-end' }), gaze({ id: 4, agent: 1, start: 14, end: 16, situation: 'waiting' })],
        [
          { agent: 1, time: 5, exposureS: { 'social.person': 10 } },
          { agent: 1, time: 20, exposureS: { 'social.person': 30, 'intimate.object': 1 } },
          { agent: 2, time: 20, exposureS: { 'social.person': 10, 'intimate.object': 6 } },
        ],
      ),
    );
    const sp = t.cells.find((c) => c.zone === 'social' && c.type === 'person')!;
    expect(sp.exposureS).toBe(40);
    expect(sp.lookedS).toBe(16);
    expect(sp.share).toBeCloseTo(0.4, 12);
    expect(sp.gazes).toBe(3);
    expect(sp.meanDurationS).toBe(7); // (10 + 4) / 2: the run-end gaze is censored
    expect(sp.shareDiff).toBeCloseTo(0.4 - 0.47, 12);
    expect(sp.meanDurationRelDiff).toBeCloseTo((7 - 22.6) / 22.6, 12);
    const io = t.cells.find((c) => c.zone === 'intimate' && c.type === 'object')!;
    expect([io.exposureS, io.lookedS, io.share]).toEqual([7, 6, 6 / 7]);
    // Only social.person has >= 30 s: 1 qualifying cell, 7 pp off -> not within 5 pp.
    expect([t.qualifying, t.withinShare]).toEqual([1, 0]);
    expect(t.maxShareDiff).toBeCloseTo(0.07, 12);
    expect(t.weightedShareDiff).toBeCloseTo((0.07 * 40 + Math.abs(6 / 7 - 1) * 7) / 47, 12);
    expect(t.cells).toHaveLength(10);
    expect(t.cells.find((c) => c.zone === 'extra' && c.type === 'object')!.share).toBeNull();
  });

  it('keys a gaze by its decision type, falling back to zone and kind', () => {
    expect(table1KeyOf(look(0, 1, 0, 1, 'public.person'))).toBe('public.person');
    expect(table1KeyOf(gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'entity', targetKind: 'bus', targetType: 'x', zone: 'extra' }))).toBe('extra.object');
    expect(table1KeyOf(gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'ground' }))).toBeNull();
  });
});
