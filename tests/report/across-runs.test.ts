import { describe, expect, it } from 'vitest';
import { buildMultiRunReport, spreadOf } from '../../src/report/across-runs';
import { FIDELITY_TARGETS } from '../../src/report/fidelity-targets';
import { formatMultiRunReport } from '../../src/report/multi-run-text';
import { poolTable1 } from '../../src/report/pool-results';
import { buildReport } from '../../src/report/trace-report';
import { syntheticTrace } from '../trace/synthetic-trace';
import { cells, waitingReport, walkingReport } from './report-fixtures';

describe('spreadOf', () => {
  it('gives the mean, the sample standard deviation (n - 1), the minimum and the maximum', () => {
    const s = spreadOf([1, 2, 3, 4]);
    expect(s).toMatchObject({ runs: 4, mean: 2.5, min: 1, max: 4 });
    expect(s.sd).toBeCloseTo(Math.sqrt(5 / 3), 12);
    expect(spreadOf([7])).toEqual({ runs: 1, mean: 7, sd: null, min: 7, max: 7 });
    expect(spreadOf([])).toEqual({ runs: 0, mean: null, sd: null, min: null, max: null });
  });
});

describe('buildMultiRunReport, bus stop', () => {
  const on = waitingReport(1, cells(), true);
  // 6 pp off on social person: a share miss.
  const shareMiss = waitingReport(2, cells({ 'social.person': { share: 0.53 } }), true);
  // 20 pp off but under 30 s present (not compared), and a mean duration 20% long: a duration miss.
  const durMiss = waitingReport(3, cells({ 'public.person': { exposureS: 29, share: 0.43 }, 'extra.person': { meanS: 3.6 } }), false);
  const m = buildMultiRunReport([on, shareMiss, durMiss], ['a.json', 'b.json', 'c.json']);
  const cell = (k: string) => m.acrossRuns.table1!.cells.find((c) => `${c.zone}.${c.type}` === k)!;

  it('counts the runs on which each target holds, comparing only cells with at least 30 s present', () => {
    const t1 = m.acrossRuns.table1!;
    expect([t1.runsSharesWithin, t1.runsDurationsWithin, t1.runsAllWithin]).toEqual([2, 2, 1]);
    expect(m.perRun.map((r) => [r.name, r.seed, r.table1SharesWithin, r.table1DurationsWithin, r.study1Holds])).toEqual([
      ['a.json', 1, true, true, true], ['b.json', 2, false, true, true], ['c.json', 3, true, false, false],
    ]);
    expect(m.perRun[1]!.table1MaxShareDiff).toBeCloseTo(0.06, 12);
    expect(m.acrossRuns.study1).toEqual({ holds: 2, checked: 3 });
    expect(m.acrossRuns.table2).toBeNull();
  });

  it('spreads each cell over the runs where it was compared', () => {
    expect(cell('social.person').share.runs).toBe(3);
    expect(cell('social.person').shareWithin).toBe(2);
    expect(cell('social.person').share.mean).toBeCloseTo((0.47 + 0.53 + 0.47) / 3, 12);
    expect(cell('social.person').share.max).toBeCloseTo(0.53, 12);
    expect(cell('public.person').share.runs).toBe(2);
    expect(cell('public.person').share.sd).toBe(0);
    expect(cell('extra.person').durationWithin).toBe(2);
    expect(cell('extra.person').meanDurationS.max).toBeCloseTo(3.6, 12);
    // No paper average (the intimate person cell): no duration figures.
    expect(cell('intimate.person').meanDurationS.runs).toBe(0);
  });

  it('pools the runs as one, comparing cells at 30 s present per run on average', () => {
    expect(m.pooled.table1).toEqual(poolTable1([on, shareMiss, durMiss].map((r) => r.table1), FIDELITY_TARGETS.table1MinExposureS * 3));
    expect(m.pooled.table1.minExposureS).toBe(90);
  });

  it('prints the pooled table, the spread per cell, the counts and one line per run', () => {
    const text = formatMultiRunReport(m);
    expect(text).toMatch(/^Traces: 3 runs of scene busstop \(waiting\)/);
    expect(text).toMatch(/Table 1 pooled over the 3 runs/);
    expect(text).toMatch(/Runs with every compared cell within 5 pp: 2 of 3; every mean duration within 15%: 2 of 3; both: 1 of 3/);
    expect(text).toMatch(/Study 1's observations hold on 2 of 3 runs/);
    expect(text).toMatch(/b\.json\s+2\s+NO\s+6\.0\s+yes\s+yes/);
  });

  it('refuses runs of different scenes, naming the trace', () => {
    const street = buildReport(syntheticTrace());
    expect(() => buildMultiRunReport([on, street], ['a.json', 's.json'])).toThrow(/s\.json: scene is "street" but a\.json's is "busstop"/);
    expect(() => buildMultiRunReport([])).toThrow(/no traces/);
  });
});

describe('buildMultiRunReport, street', () => {
  // Ground's paper average is 1.5 s: 1.7 s is 13% long, outside the 10% target.
  const m = buildMultiRunReport([walkingReport(1, 0.01, 1.5), walkingReport(2, 0.035, 1.55), walkingReport(3, 0.02, 1.7), walkingReport(4, 0.012, 1.5, 2)]);

  it('spreads the total variation distance and counts the runs on each target', () => {
    const t2 = m.acrossRuns.table2!;
    expect(t2.tvd.max).toBe(0.035);
    expect(t2.tvd.mean).toBeCloseTo((0.01 + 0.035 + 0.02 + 0.012) / 4, 12);
    expect([t2.runsTvdWithin, t2.runsDurationsWithin, t2.runsRangeWithin, t2.runsAllWithin]).toEqual([3, 3, 3, 1]);
    expect(t2.rows.find((r) => r.row === 'ground')!.durationWithin).toBe(3);
    expect(m.acrossRuns.table1).toBeNull();
    expect(m.acrossRuns.study1).toBeNull();
    expect(formatMultiRunReport(m)).toMatch(/<= 0\.03 on 3 of 4 runs/);
  });
});
