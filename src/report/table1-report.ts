import { ZONE_NAMES, type ZoneName } from '../sim/config/config-schema';
import type { Trace, TraceGaze } from '../trace/trace-format';
import { FIDELITY_TARGETS } from './fidelity-targets';
import { paperTable1, PAPER_STUDY1 } from './paper-tables';
import type { ObservedTables } from '../observe/observed-tables';
import { isCensored } from './table2-mapping';

export interface Table1Cell {
  zone: ZoneName;
  type: 'object' | 'person';
  /** Seconds entities of this type were present in this zone around the waiting subjects (summed over entities and subjects). */
  exposureS: number;
  /** Seconds the subjects looked at targets of this zone and type (zone and type at decision time). */
  lookedS: number;
  /** lookedS / exposureS, or null without exposure. */
  share: number | null;
  gazes: number;
  /** Gazes with a full duration (not censored), over which meanDurationS is taken. */
  durationsCounted: number;
  /** Mean duration of the full-duration gazes of this cell, or null. */
  meanDurationS: number | null;
  paperExposureS: number;
  paperLookedS: number;
  /** The observed share (0 when the observations saw no target of the cell: paperExposureS 0, shareDiff null). */
  paperShare: number;
  paperAvgS: number | null;
  /** share - paperShare, or null. */
  shareDiff: number | null;
  /** (mean - paper) / paper, or null. */
  meanDurationRelDiff: number | null;
}

export interface Table1Result {
  cells: Table1Cell[];
  /** Cells with at least `minExposureS` exposure that are within 5 percentage points of the paper's share, out of how many. */
  minExposureS: number;
  qualifying: number;
  withinShare: number;
  /** Largest |share - paper| over qualifying cells (0..1), or null if none qualifies. */
  maxShareDiff: number | null;
  /** Exposure-weighted mean |share - paper| over cells with exposure (the calibration's distance). */
  weightedShareDiff: number | null;
}

/** The Table 1 cell key of a waiting gaze at an entity (`<zone>.object|person`), or null. */
export function table1KeyOf(g: TraceGaze): string | null {
  if (g.direction !== 'entity' || g.zone === null) return null;
  const m = /^(intimate|personal|social|public|extra)\.(object|person)$/.exec(g.targetType);
  if (m) return g.targetType;
  return `${g.zone}.${g.targetKind === 'person' ? 'person' : 'object'}`;
}

/**
 * Table 1 from a trace: per zone and object/person, the waiting subjects' exposure (from the
 * exposure summaries; the last summary of each subject counts), the time they looked at such
 * targets, the share and the mean gaze duration, beside the observed ones (the paper's by default).
 */
export function computeTable1(trace: Trace, minExposureS: number = FIDELITY_TARGETS.table1MinExposureS, observed: ObservedTables = PAPER_STUDY1): Table1Result {
  const lastExposure = new Map<number, { time: number; exposureS: Record<string, number> }>();
  for (const x of trace.exposures) {
    const prev = lastExposure.get(x.agent);
    if (!prev || x.time >= prev.time) lastExposure.set(x.agent, x);
  }
  const exposure = new Map<string, number>();
  for (const agent of [...lastExposure.keys()].sort((a, b) => a - b)) {
    const x = lastExposure.get(agent)!.exposureS;
    for (const k of Object.keys(x).sort()) exposure.set(k, (exposure.get(k) ?? 0) + x[k]!);
  }
  const looked = new Map<string, number>();
  const n = new Map<string, number>();
  const durSum = new Map<string, number>();
  const durN = new Map<string, number>();
  for (const g of trace.gazes) {
    if (g.situation !== 'waiting') continue;
    const k = table1KeyOf(g);
    if (k === null) continue;
    const d = g.end - g.start;
    looked.set(k, (looked.get(k) ?? 0) + d);
    n.set(k, (n.get(k) ?? 0) + 1);
    if (!isCensored(g)) {
      durSum.set(k, (durSum.get(k) ?? 0) + d);
      durN.set(k, (durN.get(k) ?? 0) + 1);
    }
  }
  const paper = paperTable1(observed);
  const cells: Table1Cell[] = [];
  for (const zone of ZONE_NAMES) {
    for (const type of ['object', 'person'] as const) {
      const k = `${zone}.${type}`;
      const p = paper.find((c) => c.zone === zone && c.type === type)!;
      const ex = exposure.get(k) ?? 0;
      const lk = looked.get(k) ?? 0;
      const share = ex > 0 ? lk / ex : null;
      const mean = (durN.get(k) ?? 0) > 0 ? durSum.get(k)! / durN.get(k)! : null;
      cells.push({
        zone, type, exposureS: ex, lookedS: lk, share, gazes: n.get(k) ?? 0, durationsCounted: durN.get(k) ?? 0, meanDurationS: mean,
        paperExposureS: p.exposureS, paperLookedS: p.lookedS, paperShare: p.share ?? 0, paperAvgS: p.avgDurationS,
        shareDiff: share === null || p.share === null ? null : share - p.share,
        meanDurationRelDiff: mean !== null && p.avgDurationS !== null ? (mean - p.avgDurationS) / p.avgDurationS : null,
      });
    }
  }
  return summariseTable1(cells, minExposureS);
}

/**
 * The distance of Table 1 cells from the paper: how many cells with at least `minExposureS`
 * seconds present are within 5 percentage points, the largest difference among them, and the
 * exposure-weighted mean absolute difference over every cell with a share.
 */
export function summariseTable1(cells: Table1Cell[], minExposureS: number): Table1Result {
  let qualifying = 0;
  let within = 0;
  let maxDiff: number | null = null;
  let wSum = 0;
  let wTot = 0;
  for (const c of cells) {
    if (c.shareDiff === null) continue;
    wSum += Math.abs(c.shareDiff) * c.exposureS;
    wTot += c.exposureS;
    if (c.exposureS < minExposureS) continue;
    qualifying++;
    if (Math.abs(c.shareDiff) <= FIDELITY_TARGETS.table1ShareDiff) within++;
    maxDiff = Math.max(maxDiff ?? 0, Math.abs(c.shareDiff));
  }
  return { cells, minExposureS, qualifying, withinShare: within, maxShareDiff: maxDiff, weightedShareDiff: wTot > 0 ? wSum / wTot : null };
}
