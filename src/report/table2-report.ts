import { roundTo } from '../sim/math/det-math';
import type { Trace } from '../trace/trace-format';
import type { ObservedTables } from '../observe/observed-tables';
import { paperTable2, PAPER_STUDY2, TABLE2_ROWS, type Table2Row } from './paper-tables';
import { isCensored, table2RowOf } from './table2-mapping';

export interface Table2RowResult {
  row: Table2Row;
  label: string;
  /** Simulated gaze time in this row, seconds. */
  timeS: number;
  share: number;
  paperShare: number;
  /** Gazes in this row (all) and those with a full duration (not censored). */
  gazes: number;
  durationsCounted: number;
  meanDurationS: number | null;
  minDurationS: number | null;
  maxDurationS: number | null;
  paperAvgS: number | null;
  paperMinS: number | null;
  paperMaxS: number | null;
  /** Relative difference of the mean duration to the paper's average ((sim - paper) / paper), or null. */
  meanDurationRelDiff: number | null;
  /** Full-duration gazes outside the paper's [min, max] (with 1 ms tolerance for trace rounding). */
  outsidePaperRange: number;
}

export interface Table2Result {
  /** Walking subjects' gaze time, seconds. */
  totalS: number;
  /** True when the trace has no walking gaze at all (the no-gaze baseline): shares are then those of looking ahead. */
  noGaze: boolean;
  rows: Table2RowResult[];
  shares: Record<Table2Row, number>;
  meanDurationS: Record<Table2Row, number | null>;
  /** Total variation distance between the simulated and the paper's shares: 0.5 * sum |sim - paper|. */
  tvd: number;
}

/** Total variation distance of two distributions over the same keys. */
export function totalVariation(a: readonly number[], b: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += Math.abs(a[i]! - b[i]!);
  return 0.5 * s;
}

/**
 * Table 2 from a trace: the walking subjects' gaze time per paper row (mapping in
 * table2-mapping.ts), shares, the total variation distance to the paper's renormalised shares,
 * and mean/min/max duration per row over gazes with a full duration, beside the observed ones
 * (the paper's by default).
 */
export function computeTable2(trace: Trace, observed: ObservedTables = PAPER_STUDY2): Table2Result {
  const paper = paperTable2(observed);
  const time = new Map<Table2Row, number>();
  const count = new Map<Table2Row, number>();
  const durs = new Map<Table2Row, number[]>();
  for (const r of TABLE2_ROWS) {
    time.set(r, 0);
    count.set(r, 0);
    durs.set(r, []);
  }
  let total = 0;
  for (const g of trace.gazes) {
    if (g.situation !== 'walking') continue;
    const row = table2RowOf(g);
    if (row === null) continue;
    const d = g.end - g.start;
    time.set(row, time.get(row)! + d);
    count.set(row, count.get(row)! + 1);
    total += d;
    if (!isCensored(g)) durs.get(row)!.push(d);
  }
  const noGaze = !(total > 0);
  const rows: Table2RowResult[] = paper.map((p) => {
    const ds = durs.get(p.row)!;
    let sum = 0;
    let min = Infinity;
    let max = -Infinity;
    let outside = 0;
    for (const d of ds) {
      sum += d;
      if (d < min) min = d;
      if (d > max) max = d;
      if (p.minS !== null && p.maxS !== null && (d < p.minS - 1e-3 || d > p.maxS + 1e-3)) outside++;
    }
    const mean = ds.length > 0 ? sum / ds.length : null;
    const share = noGaze ? (p.row === 'unknown' ? 1 : 0) : time.get(p.row)! / total;
    return {
      row: p.row,
      label: p.label,
      timeS: roundTo(time.get(p.row)!, 4),
      share,
      paperShare: p.share,
      gazes: count.get(p.row)!,
      durationsCounted: ds.length,
      meanDurationS: mean,
      minDurationS: ds.length > 0 ? min : null,
      maxDurationS: ds.length > 0 ? max : null,
      paperAvgS: p.avgS,
      paperMinS: p.minS,
      paperMaxS: p.maxS,
      meanDurationRelDiff: mean !== null && p.avgS !== null ? (mean - p.avgS) / p.avgS : null,
      outsidePaperRange: outside,
    };
  });
  const shares = Object.fromEntries(rows.map((r) => [r.row, r.share])) as Record<Table2Row, number>;
  const meanDurationS = Object.fromEntries(rows.map((r) => [r.row, r.meanDurationS])) as Record<Table2Row, number | null>;
  const tvd = totalVariation(rows.map((r) => r.share), rows.map((r) => r.paperShare));
  return { totalS: total, noGaze, rows, shares, meanDurationS, tvd };
}
