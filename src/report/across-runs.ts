import { compared, FIDELITY_TARGETS, shareOk, table1Check, table1DurationOk, table2Check, table2DurationOk } from './fidelity-targets';
import type { TraceReport } from './trace-report';
import type { ObservedTables } from '../observe/observed-tables';
import { observationRefs } from './paper-tables';
import { poolTable1, poolTable2 } from './pool-results';
import type { Table1Result } from './table1-report';
import type { Table2Result } from './table2-report';

/** Mean, sample standard deviation, minimum and maximum of a figure over the runs that have it. */
export interface Spread {
  runs: number;
  mean: number | null;
  /** Sample standard deviation (n - 1), null under 2 runs. */
  sd: number | null;
  min: number | null;
  max: number | null;
}

export function spreadOf(values: readonly number[]): Spread {
  const n = values.length;
  if (n === 0) return { runs: 0, mean: null, sd: null, min: null, max: null };
  let sum = 0;
  for (const v of values) sum += v;
  const mean = sum / n;
  let ss = 0;
  for (const v of values) ss += (v - mean) ** 2;
  return { runs: n, mean, sd: n > 1 ? Math.sqrt(ss / (n - 1)) : null, min: Math.min(...values), max: Math.max(...values) };
}

export interface AcrossRunsTable1Cell {
  zone: string;
  type: 'object' | 'person';
  paperShare: number;
  paperAvgS: number | null;
  /** The cell's share over the runs where it had at least table1MinExposureS present. */
  share: Spread;
  /** Of those runs, how many had the share within table1ShareDiff of the paper's. */
  shareWithin: number;
  /** Mean duration over the same runs (those with a full gaze in the cell, when the paper gives an average). */
  meanDurationS: Spread;
  durationWithin: number;
}

export interface AcrossRunsTable2Row {
  row: string;
  label: string;
  paperShare: number;
  paperAvgS: number | null;
  share: Spread;
  meanDurationS: Spread;
  /** Runs whose mean duration in this row is within table2DurationRelDiff of the paper's (rows with a paper average). */
  durationWithin: number;
}

/**
 * How a figure varies from run to run (seed to seed) with one configuration, and on how many runs
 * each of issue 7's targets holds: the run-to-run spread that a single run's table carries.
 */
export interface AcrossRuns {
  runs: number;
  table1: {
    cells: AcrossRunsTable1Cell[];
    /** Runs where every compared cell's share is within bounds / every compared mean duration is / both. */
    runsSharesWithin: number;
    runsDurationsWithin: number;
    runsAllWithin: number;
  } | null;
  table2: {
    rows: AcrossRunsTable2Row[];
    tvd: Spread;
    runsTvdWithin: number;
    runsDurationsWithin: number;
    /** Runs with no full gaze outside the paper's min-max. */
    runsRangeWithin: number;
    runsAllWithin: number;
  } | null;
  /** Runs where Study 1's observations hold, out of the runs where they can be checked (both groups present). */
  study1: { holds: number; checked: number } | null;
}

/** One run's targets (null where the run's situation has no such target). */
export interface PerRunCheck {
  name: string;
  seed: number;
  durationS: number;
  table1SharesWithin: boolean | null;
  table1DurationsWithin: boolean | null;
  /** Largest |share - paper| over the run's compared Table 1 cells (0..1), or null. */
  table1MaxShareDiff: number | null;
  table2Tvd: number | null;
  table2DurationsWithin: boolean | null;
  table2RangeWithin: boolean | null;
  study1Holds: boolean | null;
}

/** The reports of several runs of one scene, pooled and with their run-to-run spread (`npm run report -- A B ...`). */
export interface MultiRunReport {
  scene: string;
  situation: 'waiting' | 'walking';
  behaviour: string;
  runs: number;
  seeds: number[];
  /** The observation sets compared with (those of the first report; see TraceReport.observed). */
  observed: TraceReport['observed'];
  /** Each run's targets, in the order given. */
  perRun: PerRunCheck[];
  /** The runs pooled as one: times and counts add (Table 1's compared cells: at least table1MinExposureS per run on average). */
  pooled: { table1: Table1Result; table2: Table2Result };
  acrossRuns: AcrossRuns;
}

function acrossTable1(reports: readonly TraceReport[], checks: readonly ReturnType<typeof table1Check>[]): NonNullable<AcrossRuns['table1']> {
  const cells = reports[0]!.table1.cells.map((c0, i): AcrossRunsTable1Cell => {
    const run = reports.map((r) => r.table1.cells[i]!).filter(compared);
    const timed = run.filter((c) => c.meanDurationRelDiff !== null);
    return {
      zone: c0.zone, type: c0.type, paperShare: c0.paperShare, paperAvgS: c0.paperAvgS,
      share: spreadOf(run.map((c) => c.share!)), shareWithin: run.filter(shareOk).length,
      meanDurationS: spreadOf(timed.map((c) => c.meanDurationS!)), durationWithin: timed.filter(table1DurationOk).length,
    };
  });
  return {
    cells,
    runsSharesWithin: checks.filter((c) => c.sharesOk).length,
    runsDurationsWithin: checks.filter((c) => c.durationsOk).length,
    runsAllWithin: checks.filter((c) => c.sharesOk && c.durationsOk).length,
  };
}

function acrossTable2(reports: readonly TraceReport[], checks: readonly ReturnType<typeof table2Check>[]): NonNullable<AcrossRuns['table2']> {
  const rows = reports[0]!.table2.rows.map((x0, i): AcrossRunsTable2Row => {
    const run = reports.map((r) => r.table2.rows[i]!);
    const timed = run.filter((x) => x.meanDurationRelDiff !== null);
    return {
      row: x0.row, label: x0.label, paperShare: x0.paperShare, paperAvgS: x0.paperAvgS,
      share: spreadOf(run.map((x) => x.share)), meanDurationS: spreadOf(timed.map((x) => x.meanDurationS!)), durationWithin: timed.filter(table2DurationOk).length,
    };
  });
  return {
    rows,
    tvd: spreadOf(reports.map((r) => r.table2.tvd)),
    runsTvdWithin: checks.filter((c) => c.tvdOk).length,
    runsDurationsWithin: checks.filter((c) => c.durationsOk).length,
    runsRangeWithin: checks.filter((c) => c.rangeOk).length,
    runsAllWithin: checks.filter((c) => c.tvdOk && c.durationsOk && c.rangeOk).length,
  };
}

/**
 * The reports of several runs of one scene, situation and behaviour, pooled and with their
 * run-to-run spread. Throws an Error naming the first report that does not match the first.
 * Waiting runs get Table 1 and Study 1 across runs, walking runs Table 2.
 */
export function buildMultiRunReport(reports: readonly TraceReport[], names: readonly string[] = reports.map((_, i) => `trace ${i + 1}`), observed?: ObservedTables | null): MultiRunReport {
  const first = reports[0];
  if (!first) throw new Error('no traces to report on');
  for (let i = 1; i < reports.length; i++) {
    const r = reports[i]!;
    for (const f of ['scene', 'situation', 'behaviour'] as const) {
      if (r[f] !== first[f]) throw new Error(`${names[i]}: ${f} is "${r[f]}" but ${names[0]}'s is "${first[f]}"; runs pooled in one report must share scene, situation and behaviour`);
    }
  }
  const waiting = first.situation === 'waiting';
  const checks1 = waiting ? reports.map((r) => table1Check(r.table1)) : [];
  const checks2 = waiting ? [] : reports.map((r) => table2Check(r.table2));
  const checked = reports.filter((r) => r.study1.holds !== null);
  return {
    scene: first.scene,
    situation: first.situation,
    behaviour: first.behaviour,
    runs: reports.length,
    seeds: reports.map((r) => r.seed),
    observed: first.observed,
    perRun: reports.map((r, i): PerRunCheck => {
      const c1 = checks1[i] ?? null;
      const c2 = checks2[i] ?? null;
      return {
        name: names[i]!, seed: r.seed, durationS: r.durationS,
        table1SharesWithin: c1 && c1.sharesOk, table1DurationsWithin: c1 && c1.durationsOk,
        table1MaxShareDiff: c1 && c1.cells.length > 0 ? Math.max(...c1.cells.map((c) => Math.abs(c.shareDiff!))) : null,
        table2Tvd: waiting ? null : r.table2.tvd, table2DurationsWithin: c2 && c2.durationsOk, table2RangeWithin: c2 && c2.rangeOk,
        study1Holds: waiting ? r.study1.holds : null,
      };
    }),
    pooled: {
      table1: poolTable1(reports.map((r) => r.table1), FIDELITY_TARGETS.table1MinExposureS * reports.length),
      table2: poolTable2(reports.map((r) => r.table2), observationRefs(observed).walking),
    },
    acrossRuns: {
      runs: reports.length,
      table1: waiting ? acrossTable1(reports, checks1) : null,
      table2: waiting ? null : acrossTable2(reports, checks2),
      study1: waiting ? { holds: checked.filter((r) => r.study1.holds === true).length, checked: checked.length } : null,
    },
  };
}
