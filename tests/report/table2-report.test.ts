import { describe, expect, it } from 'vitest';
import { paperTable2 } from '../../src/report/paper-tables';
import { table2RowOf } from '../../src/report/table2-mapping';
import { computeTable2, totalVariation } from '../../src/report/table2-report';
import type { TraceGaze } from '../../src/trace/trace-format';
import { gaze, syntheticTrace } from '../trace/synthetic-trace';

describe('paper Table 2 without the camera row', () => {
  it('renormalises the seven rows to the shares in MODEL.md', () => {
    const p = Object.fromEntries(paperTable2().map((r) => [r.row, Math.round(r.share * 1000) / 10]));
    expect(p).toEqual({ sameGender: 3.2, oppositeGender: 5.4, shops: 14.0, cars: 9.7, ground: 26.9, otherSide: 17.2, unknown: 23.7 });
    expect(paperTable2().reduce((s, r) => s + r.share, 0)).toBeCloseTo(1, 12);
  });
});

describe('mapping of the model onto Table 2 rows', () => {
  const e = (extra: Partial<TraceGaze>) => gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'entity', targetId: 5, reason: 'choice', ...extra });
  const cases: [string, TraceGaze, string | null][] = [
    ['a same-gender person', e({ targetKind: 'person', targetType: 'sameGender' }), 'sameGender'],
    ['an opposite-gender person', e({ targetKind: 'person', targetType: 'oppositeGender' }), 'oppositeGender'],
    ['a person across the street', e({ targetKind: 'person', targetType: 'sameGender', farSide: true }), 'otherSide'],
    ['a shop', e({ targetKind: 'shop', targetType: 'shops' }), 'shops'],
    ['a shop across the street', e({ targetKind: 'shop', targetType: 'shops', farSide: true }), 'otherSide'],
    ['a car', e({ targetKind: 'car', targetType: 'cars' }), 'cars'],
    ['a bus', e({ targetKind: 'bus', targetType: 'cars' }), 'cars'],
    ['a picket', e({ targetKind: 'picket', targetType: 'other' }), 'unknown'],
    ['a lamp', e({ targetKind: 'lamp', targetType: 'other' }), 'unknown'],
    ['the ground', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'ground' }), 'ground'],
    ['the other side', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'otherSide' }), 'otherSide'],
    ['ahead', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'ahead' }), 'unknown'],
    ['left', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'left' }), 'unknown'],
    ['right', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'right' }), 'unknown'],
    ['a random direction', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'random' }), 'unknown'],
    ['no gaze', gaze({ id: 0, agent: 1, start: 0, end: 1, direction: 'none' }), null],
  ];
  for (const [name, g, row] of cases) it(`${name} -> ${row}`, () => expect(table2RowOf(g)).toBe(row));
});

describe('computeTable2', () => {
  it('shares of gaze time, TVD and durations of the synthetic trace', () => {
    // Synthetic: ground 1.5 s, opposite gender 0.75, shops 0.75, other side 1.25 (interrupted), ahead 0.75 (run-end).
    const t = computeTable2(syntheticTrace());
    expect(t.totalS).toBeCloseTo(5, 12);
    expect(t.shares.ground).toBeCloseTo(0.3, 12);
    expect(t.shares.oppositeGender).toBeCloseTo(0.15, 12);
    expect(t.shares.shops).toBeCloseTo(0.15, 12);
    expect(t.shares.otherSide).toBeCloseTo(0.25, 12);
    expect(t.shares.unknown).toBeCloseTo(0.15, 12);
    expect(t.shares.cars).toBe(0);
    const paper = paperTable2();
    const expected = 0.5 * paper.reduce((s, p) => s + Math.abs((t.shares[p.row] ?? 0) - p.share), 0);
    expect(t.tvd).toBeCloseTo(expected, 12);
    // The run-end gaze counts for time but not for durations.
    const unk = t.rows.find((r) => r.row === 'unknown')!;
    expect([unk.gazes, unk.durationsCounted, unk.meanDurationS]).toEqual([1, 0, null]);
    expect(t.meanDurationS.ground).toBeCloseTo(1.5, 12);
    const opp = t.rows.find((r) => r.row === 'oppositeGender')!;
    expect(opp.meanDurationRelDiff).toBeCloseTo((0.75 - 0.72) / 0.72, 12);
    expect(opp.outsidePaperRange).toBe(0);
  });

  it('counts full gazes outside the paper\'s min-max', () => {
    const tr = syntheticTrace();
    tr.gazes = [
      gaze({ id: 0, agent: 1, start: 0, end: 0.1 }),
      gaze({ id: 1, agent: 1, start: 1, end: 3 }),
      gaze({ id: 2, agent: 1, start: 3, end: 6 }),
      gaze({ id: 3, agent: 1, start: 6, end: 9, endCause: 'subject-left' }),
    ];
    const g = computeTable2(tr).rows.find((r) => r.row === 'ground')!;
    expect(g.outsidePaperRange).toBe(2);
    expect(g.minDurationS).toBeCloseTo(0.1, 12);
    expect(g.maxDurationS).toBe(3);
  });

  it('the paper\'s own shares have distance 0; no gaze at all is far (looking ahead = unknown)', () => {
    const p = paperTable2();
    expect(totalVariation(p.map((r) => r.share), p.map((r) => r.share))).toBe(0);
    const tr = syntheticTrace();
    tr.gazes = [];
    const t = computeTable2(tr);
    expect(t.noGaze).toBe(true);
    expect(t.shares.unknown).toBe(1);
    expect(t.tvd).toBeCloseTo(1 - p.find((r) => r.row === 'unknown')!.share, 12);
    expect(t.tvd).toBeGreaterThan(0.7);
  });

  it('ignores waiting gazes', () => {
    const tr = syntheticTrace();
    for (const g of tr.gazes) g.situation = 'waiting';
    expect(computeTable2(tr).totalS).toBe(0);
  });
});
