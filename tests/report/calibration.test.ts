import { describe, expect, it } from 'vitest';
import { configWith } from '../../src/sim/config/defaults';
import { busstopStart, factor, groundOnDeclineFloor, streetPatch, streetStart, triangularAvgRange, updateBusstop, updateStreet } from '../../src/report/calibration';
import { paperTable2 } from '../../src/report/paper-tables';
import { poolTable2 } from '../../src/report/pool-results';
import { computeTable1 } from '../../src/report/table1-report';
import { computeTable2, type Table2Result } from '../../src/report/table2-report';
import { desiredStreetTimes } from '../../src/report/calibration';
import { emptySources, type StreetSources } from '../../src/report/street-sources';
import { gaze, syntheticTrace } from '../trace/synthetic-trace';

/** Sources whose rows produce exactly `shares` (far-side shops at 40% of shops, pickets 30% far). */
function sourcesFor(shares: Record<string, number>): StreetSources {
  const s = emptySources();
  s.near.sameGender = shares.sameGender!;
  s.near.oppositeGender = shares.oppositeGender!;
  s.near.shops = shares.shops!;
  s.far.shops = shares.shops! * (0.4 / 0.6);
  s.near.cars = shares.cars!;
  s.near.other = shares.unknown! / 2;
  s.far.other = (shares.unknown! / 2) * (0.3 / 0.7);
  s.fallback.ground = shares.ground!;
  s.fallback.ahead = shares.unknown! / 2;
  s.fallback.otherSide = Math.max(0, shares.otherSide! - s.far.shops - s.far.other);
  s.totalS = Object.values(s.near).reduce((a, b) => a + b, 0) + Object.values(s.far).reduce((a, b) => a + b, 0) + Object.values(s.fallback).reduce((a, b) => a + b, 0);
  return s;
}

/** A Table 2 result with the given shares and mean durations (rows otherwise empty). */
function t2With(shares: Record<string, number>, means: Record<string, number> = {}): Table2Result {
  const base = computeTable2(syntheticTrace());
  const rows = base.rows.map((r) => ({ ...r, share: shares[r.row] ?? 0, meanDurationS: means[r.row] ?? r.paperAvgS, durationsCounted: 100 }));
  return { ...base, rows, shares: Object.fromEntries(rows.map((r) => [r.row, r.share])) as Table2Result['shares'] };
}

describe('calibration update rules', () => {
  it('groundOnDecline is kept at least at the floor where the ground is still the aversion\'s most likely direction, and not above what that needs', () => {
    const pAversion = (g: number, w: Record<'ground' | 'ahead' | 'left' | 'right' | 'otherSide', number>) => {
      const W = w.ground + w.ahead + w.left + w.right + w.otherSide;
      return { ground: g + ((1 - g) * w.ground) / W, others: Math.max(w.ahead, w.left, w.right, w.otherSide) * (1 - g) / W };
    };
    for (const w of [
      { ground: 0.0654, ahead: 1, left: 0.4086, right: 0.4087, otherSide: 0.0177 },
      { ground: 0, ahead: 0.2, left: 1, right: 0.9, otherSide: 0.3 },
      { ground: 0.5, ahead: 1, left: 0, right: 0, otherSide: 0 },
    ]) {
      const g = groundOnDeclineFloor(w);
      const at = pAversion(g, w);
      expect(at.ground).toBeGreaterThanOrEqual(at.others);
      // 0.001 below the floor, another direction would be the more likely one.
      const below = pAversion(g - 0.001, w);
      expect(below.ground).toBeLessThan(below.others);
    }
    // Ground already the heaviest weight: no floor is needed.
    expect(groundOnDeclineFloor({ ground: 1, ahead: 0.5, left: 0.2, right: 0.2, otherSide: 0.1 })).toBe(0);
  });

  it('factor: target/measured, clamped to [1/3, 3], damped', () => {
    expect(factor(0.2, 0.1, 1, 0)).toBeCloseTo(2, 12);
    expect(factor(0.5, 0.01, 1, 0)).toBe(3);
    expect(factor(0.01, 0.5, 1, 0)).toBeCloseTo(1 / 3, 12);
    expect(factor(0.2, 0.1, 0.5, 0)).toBeCloseTo(Math.SQRT2, 12);
  });

  it('triangular averages reachable without clamping the mode', () => {
    expect(triangularAvgRange(0.5, 2.5)).toEqual([1.5 - 1 / 3, 1.5 + 1 / 3]);
  });

  it('street: a row measured too low gets more weight, one too high less; all stay probabilities', () => {
    const start = streetStart(configWith({ scene: 'street' }));
    expect(start.walking.durationDistribution).toBe('triangular');
    expect(start.watchfulness.minGazeS).toBe(0.5);
    const paper = Object.fromEntries(paperTable2().map((p) => [p.row, p.share]));
    const measured = { ...paper, ground: paper.ground! / 2, otherSide: paper.otherSide! * 1.5, cars: paper.cars! / 2 };
    const next = updateStreet(start, t2With(measured), sourcesFor(measured));
    const w0 = start.walking.fallback.weights;
    const w1 = next.walking.fallback.weights;
    expect(w1.ground / w1.ahead).toBeGreaterThan(w0.ground / w0.ahead);
    expect(w1.otherSide / w1.ahead).toBeLessThan(w0.otherSide / w0.ahead);
    expect(next.walking.table.cars.look).toBeGreaterThan(start.walking.table.cars.look);
    expect(next.walking.table.cars.choice / next.walking.table.shops.choice).toBeGreaterThan(start.walking.table.cars.choice / start.walking.table.shops.choice);
    for (const row of Object.values(next.walking.table)) {
      for (const v of [row.choice, row.look]) {
        expect(v).toBeGreaterThan(0);
        expect(v).toBeLessThanOrEqual(1);
      }
    }
    // Valid configuration, and its patch overlays to the same walking inputs.
    expect(() => configWith(streetPatch(next))).not.toThrow();
    expect(configWith(streetPatch(next)).walking.table.cars.look).toBe(next.walking.table.cars.look);
  });

  it('street: mean durations too short raise the draw average, within the triangular range', () => {
    const start = streetStart(configWith({ scene: 'street' }));
    const paper = Object.fromEntries(paperTable2().map((p) => [p.row, p.share]));
    const next = updateStreet(start, t2With(paper, { sameGender: 0.5, ground: 1.0 }), sourcesFor(paper));
    expect(next.walking.table.sameGender.avgS).toBeGreaterThan(start.walking.table.sameGender.avgS);
    const g = next.walking.fallback.durations.ground;
    expect(g.avgS).toBeGreaterThan(1.5);
    expect(g.avgS).toBeLessThanOrEqual(triangularAvgRange(g.minS, g.maxS)[1]);
  });

  it('street: an exact outcome changes nothing but rounding', () => {
    const start = streetStart(configWith({ scene: 'street' }));
    const paper = Object.fromEntries(paperTable2().map((p) => [p.row, p.share]));
    const next = updateStreet(start, t2With(paper), sourcesFor(paper));
    expect(next.walking.fallback.weights.ground / next.walking.fallback.weights.ahead).toBeCloseTo(start.walking.fallback.weights.ground / start.walking.fallback.weights.ahead, 3);
  });

  it('street: desired times keep each category\'s far/near ratio and give Other Side\'s rest to the fallback', () => {
    const paper = Object.fromEntries(paperTable2().map((p) => [p.row, p.share]));
    const want = desiredStreetTimes(sourcesFor(paper));
    expect(want.category.shops).toBeCloseTo(paper.shops! / 0.6, 9);
    expect(want.category.sameGender).toBeCloseTo(paper.sameGender!, 9);
    expect(want.fallback.ground).toBeCloseTo(paper.ground!, 9);
    const otherSide = want.category.shops * 0.4 + want.category.other * 0.3 + want.fallback.otherSide;
    expect(otherSide).toBeCloseTo(paper.otherSide!, 9);
    const unknown = want.category.other * 0.7 + want.fallback.ahead + want.fallback.left + want.fallback.right;
    expect(unknown).toBeCloseTo(paper.unknown!, 9);
  });

  it('street: when far-side shops alone overfill Other Side (infeasible), far pickets and the otherSide fallback drop to 0', () => {
    const paper = Object.fromEntries(paperTable2().map((p) => [p.row, p.share]));
    const s = sourcesFor(paper);
    s.far.shops = s.near.shops * 1.5;
    const want = desiredStreetTimes(s);
    expect(want.fallback.otherSide).toBe(0);
    expect(want.category.shops * 0.6).toBeGreaterThan(paper.otherSide!);
    expect(want.category.other).toBe(0);
  });

  it('bus stop: look rises where the share is too low, 0 where the paper has 0, durations scale', () => {
    const start = busstopStart(configWith({ scene: 'busstop' }));
    const tr = syntheticTrace();
    tr.situation = 'waiting';
    tr.gazes = [gaze({ id: 0, agent: 1, start: 0, end: 5, situation: 'waiting', direction: 'entity', targetId: 3, targetKind: 'person', targetType: 'social.person', zone: 'social' })];
    for (let i = 1; i < 5; i++) tr.gazes.push(gaze({ id: i, agent: 1, start: i * 10, end: i * 10 + 5, situation: 'waiting', direction: 'entity', targetId: 3, targetKind: 'person', targetType: 'social.person', zone: 'social' }));
    tr.exposures = [{ agent: 1, time: 60, exposureS: { 'social.person': 100, 'intimate.person': 20 } }];
    const next = updateBusstop(start, computeTable1(tr));
    // 25 s of 100 s vs the paper's 47%: look up; durations 5 s vs 22.6 s: scaled up.
    expect(next.waiting.table.social.person.look).toBeGreaterThan(start.waiting.table.social.person.look);
    expect(next.waiting.table.social.person.avgS).toBeGreaterThan(start.waiting.table.social.person.avgS);
    expect(next.waiting.table.intimate.person.look).toBe(0);
    expect(() => configWith({ waiting: next.waiting })).not.toThrow();
  });

  it('pooling two runs equals the report of both runs\' gazes together', () => {
    const a = syntheticTrace();
    const b = syntheticTrace();
    b.gazes = b.gazes.map((g) => ({ ...g, end: g.start + (g.end - g.start) * 2 }));
    const both = syntheticTrace();
    both.gazes = [...a.gazes, ...b.gazes.map((g) => ({ ...g, id: g.id + 100 }))];
    const pooled = poolTable2([computeTable2(a), computeTable2(b)]);
    const direct = computeTable2(both);
    expect(pooled.tvd).toBeCloseTo(direct.tvd, 12);
    for (const r of direct.rows) expect(pooled.meanDurationS[r.row] ?? -1).toBeCloseTo(r.meanDurationS ?? -1, 12);
  });
});
