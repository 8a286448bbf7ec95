import type { Table1Cell, Table1Result } from './table1-report';
import type { Table2Result, Table2RowResult } from './table2-report';

/**
 * Issue 7's fidelity targets for one run with the calibrated defaults (bus stop: 9 subjects,
 * 900 s; street: 16 subjects, 600 s). Shares are 0..1, durations relative ((sim - paper) / paper).
 */
export const FIDELITY_TARGETS = {
  /** Table 1: cells with at least this many seconds present are compared. */
  table1MinExposureS: 30,
  /** Table 1: |share - paper| at most 5 percentage points. */
  table1ShareDiff: 0.05,
  /** Table 1: |mean duration - paper| / paper at most 15%. */
  table1DurationRelDiff: 0.15,
  /** Table 2: total variation distance at most 0.03. */
  table2Tvd: 0.03,
  /** Table 2: |mean duration - paper| / paper at most 10% per row. */
  table2DurationRelDiff: 0.1,
} as const;

/** A Table 1 cell a run is held to: it has a share and at least table1MinExposureS present. */
export const compared = (c: Table1Cell): boolean => c.share !== null && c.exposureS >= FIDELITY_TARGETS.table1MinExposureS;
/** A compared cell's share is within table1ShareDiff of the paper's. */
export const shareOk = (c: Table1Cell): boolean => Math.abs(c.shareDiff!) <= FIDELITY_TARGETS.table1ShareDiff;
/** A cell with a mean duration and a paper average (meanDurationRelDiff set) is within table1DurationRelDiff. */
export const table1DurationOk = (c: Table1Cell): boolean => Math.abs(c.meanDurationRelDiff!) <= FIDELITY_TARGETS.table1DurationRelDiff;
/** A Table 2 row with a paper average has a mean duration within table2DurationRelDiff (none at all counts as a miss). */
export const table2DurationOk = (x: Table2RowResult): boolean => x.meanDurationRelDiff !== null && Math.abs(x.meanDurationRelDiff) <= FIDELITY_TARGETS.table2DurationRelDiff;

/** One run's Table 1 check: the compared cells, those with a mean duration to compare, and the misses. */
export function table1Check(t1: Table1Result) {
  const cells = t1.cells.filter(compared);
  const timed = cells.filter((c) => c.meanDurationRelDiff !== null);
  const offShares = cells.filter((c) => !shareOk(c));
  const offDurations = timed.filter((c) => !table1DurationOk(c));
  return { cells, timed, offShares, offDurations, sharesOk: offShares.length === 0, durationsOk: offDurations.length === 0 };
}

/** One run's Table 2 check: the distance, the rows with a paper average and their misses, the rows with a full gaze outside the paper's min-max. */
export function table2Check(t2: Table2Result) {
  const timed = t2.rows.filter((x) => x.paperAvgS !== null);
  const offDurations = timed.filter((x) => !table2DurationOk(x));
  const outside = t2.rows.filter((x) => x.outsidePaperRange > 0);
  return { tvdOk: t2.tvd <= FIDELITY_TARGETS.table2Tvd, timed, offDurations, outside, durationsOk: offDurations.length === 0, rangeOk: outside.length === 0 };
}
