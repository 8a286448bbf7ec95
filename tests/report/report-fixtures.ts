import { paperTable1 } from '../../src/report/paper-tables';
import { summariseTable1, type Table1Cell } from '../../src/report/table1-report';
import { buildReport, type TraceReport } from '../../src/report/trace-report';
import { syntheticTrace } from '../trace/synthetic-trace';

/** Table 1 cells on the paper's values, with `changes` (per "zone.type": exposure, share, mean duration) applied. */
export function cells(changes: Record<string, { exposureS?: number; share?: number; meanS?: number }> = {}): Table1Cell[] {
  return paperTable1().map((p) => {
    const ch = changes[`${p.zone}.${p.type}`] ?? {};
    const exposureS = ch.exposureS ?? 100;
    const share = ch.share ?? p.share ?? 0;
    const mean = ch.meanS ?? p.avgDurationS;
    return {
      zone: p.zone, type: p.type, exposureS, lookedS: share * exposureS, share, gazes: 10, durationsCounted: 10, meanDurationS: mean,
      paperExposureS: p.exposureS, paperLookedS: p.lookedS, paperShare: p.share ?? 0, paperAvgS: p.avgDurationS,
      shareDiff: share - (p.share ?? 0), meanDurationRelDiff: mean !== null && p.avgDurationS !== null ? (mean - p.avgDurationS) / p.avgDurationS : null,
    };
  });
}

/** A waiting run's report with the given Table 1 cells, seed and Study 1 outcome. */
export function waitingReport(seed: number, c: Table1Cell[], holds: boolean | null): TraceReport {
  const base = buildReport(syntheticTrace());
  return { ...base, scene: 'busstop', situation: 'waiting', seed, table1: summariseTable1(c, 30), study1: { ...base.study1, holds } };
}

/** A walking run's report with its TVD and ground row's mean duration set. */
export function walkingReport(seed: number, tvd: number, groundMeanS: number, outside = 0): TraceReport {
  const base = buildReport(syntheticTrace());
  const rows = base.table2.rows.map((r) => (r.row === 'ground' ? { ...r, meanDurationS: groundMeanS, meanDurationRelDiff: (groundMeanS - r.paperAvgS!) / r.paperAvgS!, outsidePaperRange: outside } : { ...r, meanDurationS: r.paperAvgS, meanDurationRelDiff: r.paperAvgS === null ? null : 0 }));
  return { ...base, seed, table2: { ...base.table2, rows, tvd } };
}
