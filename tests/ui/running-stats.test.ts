import { describe, expect, it } from 'vitest';
import { parseObservedTables, type ObservedTables } from '../../src/observe/observed-tables';
import { PAPER_STUDY1 } from '../../src/report/paper-tables';
import { RunningStats, streetRowOf } from '../../src/ui/running-stats';
import { gazeRecord } from '../io/trace-fixture';

describe('running statistics for the live chart', () => {
  it('street: gaze-time shares per Table 2 row, beside Table 2 renormalised without the camera', () => {
    const s = new RunningStats('walking');
    s.addGaze(gazeRecord({ id: 0, agent: 1, start: 0, end: 3, direction: 'ground' }));
    s.addGaze(gazeRecord({ id: 1, agent: 1, start: 3, end: 4, direction: 'entity', targetType: 'cars' }));
    s.addGaze(gazeRecord({ id: 2, agent: 1, start: 4, end: 6, direction: 'entity', targetType: 'cars' }));
    const rows = new Map(s.rows().map((r) => [r.key, r]));
    expect(rows.get('ground')!.share).toBeCloseTo(0.5, 12);
    expect(rows.get('cars')!.share).toBeCloseTo(0.5, 12);
    expect(rows.get('cars')!.meanS).toBeCloseTo(1.5, 12);
    expect(rows.get('cars')!.count).toBe(2);
    expect(rows.get('shops')!.share).toBe(0);
    expect(rows.get('shops')!.meanS).toBeNull();
    // The report's renormalisation: time on target over the rows without the camera (23.25 s of 240.24 s).
    expect(rows.get('cars')!.paperShare).toBeCloseTo(23.25 / 240.24, 12);
    expect([...rows.keys()]).toEqual(['sameGender', 'oppositeGender', 'shops', 'cars', 'ground', 'otherSide', 'unknown']);
    expect(rows.get('ground')!.paperMeanS).toBe(1.5);
    expect(s.gazes).toBe(3);
  });

  it('compares with imported observations for their situation, the paper for the other', () => {
    const s = new RunningStats('waiting');
    const other = JSON.parse(JSON.stringify(PAPER_STUDY1)) as ObservedTables;
    other.name = 'elsewhere';
    other.table1!.cells.find((c) => c.zone === 'social' && c.type === 'person')!.share = 0.3;
    other.table1!.cells.find((c) => c.zone === 'social' && c.type === 'person')!.lookedS = 0.3 * 96.68;
    s.setObserved(parseObservedTables(other));
    expect(s.observed.name).toBe('elsewhere');
    expect(s.rows().find((r) => r.key === 'social.person')!.paperShare).toBe(0.3);
    s.reset('walking');
    expect(s.observed.name).toBe('paper-study2');
    s.setObserved(null);
    s.reset('waiting');
    expect(s.rows().find((r) => r.key === 'social.person')!.paperShare).toBe(0.47);
  });

  it("street rows follow the report's mapping: far side -> other side, other objects and ahead/left/right/random -> unknown", () => {
    const g = (p: Partial<Parameters<typeof streetRowOf>[0]>) => gazeRecord({ id: 0, agent: 1, start: 0, end: 1, ...p });
    expect(streetRowOf(g({ direction: 'entity', targetType: 'shops', targetKind: 'shop', farSide: true }))).toBe('otherSide');
    expect(streetRowOf(g({ direction: 'entity', targetType: 'shops', targetKind: 'shop' }))).toBe('shops');
    expect(streetRowOf(g({ direction: 'entity', targetType: 'other', targetKind: 'lamp' }))).toBe('unknown');
    expect(streetRowOf(g({ direction: 'otherSide', targetType: 'otherSide' }))).toBe('otherSide');
    for (const d of ['ahead', 'left', 'right', 'random'] as const) expect(streetRowOf(g({ direction: d, targetType: d }))).toBe('unknown');
  });

  it('mean durations leave out gazes cut by the subject leaving or the run ending', () => {
    const s = new RunningStats('walking');
    s.addGaze(gazeRecord({ id: 0, agent: 1, start: 0, end: 1, direction: 'ground' }));
    s.addGaze(gazeRecord({ id: 1, agent: 1, start: 1, end: 1.2, direction: 'ground', endCause: 'subject-left' }));
    const ground = s.rows().find((r) => r.key === 'ground')!;
    expect(ground.meanS).toBe(1);
    expect(ground.count).toBe(2);
    expect(ground.share).toBe(1);
  });

  it('bus stop: looked share = gaze time / presence time per zone and type (Table 1)', () => {
    const s = new RunningStats('waiting');
    s.addGaze(gazeRecord({ id: 0, agent: 1, start: 0, end: 2, situation: 'waiting', direction: 'entity', targetType: 'social.person' }));
    s.add({ type: 'exposure', agent: 1, time: 10, exposureS: { 'social.person': 8 } });
    const row = s.rows().find((r) => r.key === 'social.person')!;
    expect(row.share).toBeCloseTo(0.25, 12);
    expect(row.paperShare).toBe(0.47);
    expect(row.paperMeanS).toBe(22.6);
    expect(s.rows().find((r) => r.key === 'public.object')!.share).toBeNull();
    s.reset('walking');
    expect(s.gazes).toBe(0);
  });
});
