import type { ObservedTables } from '../observe/observed-tables';
import { paperTable2, PAPER_STUDY2, TABLE2_ROWS, type Table2Row } from './paper-tables';
import { summariseTable1, type Table1Cell, type Table1Result } from './table1-report';
import { totalVariation, type Table2Result, type Table2RowResult } from './table2-report';

/**
 * Pools Table 2 results of several runs (seeds) as if they were one run: times and gaze counts
 * add, mean durations are weighted by their counts, min/max over all, shares and TVD recomputed.
 */
export function poolTable2(results: readonly Table2Result[], observed: ObservedTables = PAPER_STUDY2): Table2Result {
  const paper = paperTable2(observed);
  let total = 0;
  for (const r of results) total += r.totalS;
  const noGaze = !(total > 0);
  const rows: Table2RowResult[] = paper.map((p) => {
    let timeS = 0, gazes = 0, n = 0, sum = 0, outside = 0;
    let min: number | null = null;
    let max: number | null = null;
    for (const r of results) {
      const x = r.rows.find((y) => y.row === p.row)!;
      timeS += x.timeS;
      gazes += x.gazes;
      outside += x.outsidePaperRange;
      if (x.meanDurationS !== null) {
        sum += x.meanDurationS * x.durationsCounted;
        n += x.durationsCounted;
      }
      if (x.minDurationS !== null) min = min === null ? x.minDurationS : Math.min(min, x.minDurationS);
      if (x.maxDurationS !== null) max = max === null ? x.maxDurationS : Math.max(max, x.maxDurationS);
    }
    const mean = n > 0 ? sum / n : null;
    return {
      row: p.row, label: p.label, timeS, share: noGaze ? (p.row === 'unknown' ? 1 : 0) : timeS / total, paperShare: p.share, gazes, durationsCounted: n,
      meanDurationS: mean, minDurationS: min, maxDurationS: max, paperAvgS: p.avgS, paperMinS: p.minS, paperMaxS: p.maxS,
      meanDurationRelDiff: mean !== null && p.avgS !== null ? (mean - p.avgS) / p.avgS : null, outsidePaperRange: outside,
    };
  });
  const shares = Object.fromEntries(rows.map((r) => [r.row, r.share])) as Record<Table2Row, number>;
  const meanDurationS = Object.fromEntries(rows.map((r) => [r.row, r.meanDurationS])) as Record<Table2Row, number | null>;
  void TABLE2_ROWS;
  return { totalS: total, noGaze, rows, shares, meanDurationS, tvd: totalVariation(rows.map((r) => r.share), rows.map((r) => r.paperShare)) };
}

/** Pools Table 1 results of several runs: exposure and looked time add, means weighted by counts. */
export function poolTable1(results: readonly Table1Result[], minExposureS = 30): Table1Result {
  const first = results[0];
  if (!first) throw new Error('poolTable1: no results');
  const cells: Table1Cell[] = first.cells.map((c0, i) => {
    let ex = 0, lk = 0, gazes = 0, n = 0, sum = 0;
    for (const r of results) {
      const c = r.cells[i]!;
      ex += c.exposureS;
      lk += c.lookedS;
      gazes += c.gazes;
      if (c.meanDurationS !== null) {
        sum += c.meanDurationS * c.durationsCounted;
        n += c.durationsCounted;
      }
    }
    const share = ex > 0 ? lk / ex : null;
    const mean = n > 0 ? sum / n : null;
    return {
      ...c0, exposureS: ex, lookedS: lk, share, gazes, durationsCounted: n, meanDurationS: mean,
      shareDiff: share === null || !(c0.paperExposureS > 0) ? null : share - c0.paperShare,
      meanDurationRelDiff: mean !== null && c0.paperAvgS !== null ? (mean - c0.paperAvgS) / c0.paperAvgS : null,
    };
  });
  return summariseTable1(cells, minExposureS);
}
