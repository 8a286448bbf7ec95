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
