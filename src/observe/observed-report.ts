import { FIDELITY_TARGETS } from '../report/fidelity-targets';
import { isPaperName, observationRefs, paperTable1, paperTable2, TABLE2_ROWS, type Table2Row } from '../report/paper-tables';
import { summariseTable1, type Table1Cell, type Table1Result } from '../report/table1-report';
import { totalVariation, type Table2Result, type Table2RowResult } from '../report/table2-report';
import { formatTable1Section, formatTable2Section, sec, textTable } from '../report/trace-report';
import type { ObservedTables } from './observed-tables';

/**
 * What `npm run observe` prints: the observed tables in the layout of `npm run report` (the
 * observations where the report has the simulation, beside the paper's), then the gaze shifts,
 * the blinks and Study 1's per-subject figures.
 */

/** An observed Table 1 as the report's Table1Result, compared with `ref` (the paper's by default). */
export function observedTable1Result(o: ObservedTables, ref: ObservedTables = observationRefs(null).waiting): Table1Result {
  const paper = paperTable1(ref);
  const cells: Table1Cell[] = (o.table1?.cells ?? []).map((c) => {
    const p = paper.find((x) => x.zone === c.zone && x.type === c.type)!;
    return {
      zone: c.zone, type: c.type, exposureS: c.exposureS, lookedS: c.lookedS, share: c.share, gazes: c.gazes ?? 0, durationsCounted: c.durationsCounted ?? 0, meanDurationS: c.meanDurationS,
      paperExposureS: p.exposureS, paperLookedS: p.lookedS, paperShare: p.share ?? 0, paperAvgS: p.avgDurationS,
      shareDiff: c.share === null || p.share === null ? null : c.share - p.share,
      meanDurationRelDiff: c.meanDurationS !== null && p.avgDurationS !== null ? (c.meanDurationS - p.avgDurationS) / p.avgDurationS : null,
    };
  });
  return summariseTable1(cells, FIDELITY_TARGETS.table1MinExposureS);
}

/** An observed Table 2 as the report's Table2Result, compared with `ref`; `durations` (seconds per row) count the full gazes outside ref's min-max. */
export function observedTable2Result(o: ObservedTables, durations: Record<string, number[]>, ref: ObservedTables = observationRefs(null).walking): Table2Result {
  const t2 = o.table2;
  if (!t2) throw new Error(`observations ${o.name} have no Table 2`);
  const rows: Table2RowResult[] = paperTable2(ref).map((p) => {
    const r = t2.rows.find((x) => x.row === p.row)!;
    const ds = durations[p.row] ?? [];
    const outside = p.minS === null || p.maxS === null ? 0 : ds.filter((d) => d < p.minS! - 1e-3 || d > p.maxS! + 1e-3).length;
    return {
      row: p.row, label: p.label, timeS: r.timeOnTargetS, share: r.share ?? 0, paperShare: p.share, gazes: r.gazes ?? 0, durationsCounted: r.durationsCounted ?? 0,
      meanDurationS: r.meanDurationS, minDurationS: r.minDurationS, maxDurationS: r.maxDurationS, paperAvgS: p.avgS, paperMinS: p.minS, paperMaxS: p.maxS,
      meanDurationRelDiff: r.meanDurationS !== null && p.avgS !== null ? (r.meanDurationS - p.avgS) / p.avgS : null,
      outsidePaperRange: outside,
    };
  });
  const shares = Object.fromEntries(rows.map((r) => [r.row, r.share])) as Record<Table2Row, number>;
  const meanDurationS = Object.fromEntries(rows.map((r) => [r.row, r.meanDurationS])) as Record<Table2Row, number | null>;
  void TABLE2_ROWS;
  return { totalS: t2.totalS, noGaze: false, rows, shares, meanDurationS, tvd: totalVariation(rows.map((r) => r.share), rows.map((r) => r.paperShare)) };
}

const rate = (v: number | null, d: number) => (v === null ? '-' : v.toFixed(d));

/** The text of `npm run observe`. */
export function formatObservedReport(o: ObservedTables, durations: Record<string, number[]>, ignoredTiers: readonly string[] = []): string {
  const ref = observationRefs(null)[o.situation];
  const refLabel = isPaperName(ref.name) ? 'paper' : 'ref';
  const out: string[] = [
    `Observations: ${o.name} (${o.situation}), ${o.subjects ?? '-'} subjects, ${rate(o.observedS, 1)} s observed (subject-seconds); ${o.files.join(', ')}`,
    `Compared with: ${ref.label} (${ref.name})`,
  ];
  if (o.situation === 'walking') {
    out.push(...formatTable2Section(observedTable2Result(o, durations, ref), [], 'Table 2: share of gaze time per target type, camera row left out, rest renormalised', refLabel, 'obs'));
    const cam = o.table2!.rows.find((r) => r.row === 'camera')!;
    out.push(`Camera: ${cam.timeOnTargetS.toFixed(1)} s (${cam.gazes ?? 0} gazes), left out of the shares and the gaze shifts`);
  } else {
    out.push(...formatTable1Section(observedTable1Result(o, ref), 'Table 1: time on target out of time present, per proxemic zone and object/person', refLabel, 'obs'));
  }
  out.push(
    '',
    textTable(
      ['figure', 'observed', refLabel],
      [
        ['gaze shifts', String(o.gazeShifts ?? '-'), String(ref.gazeShifts ?? '-')],
        ['gaze shifts per subject-second', rate(o.gazeShiftsPerSubjectS, 3), rate(ref.gazeShiftsPerSubjectS, 3)],
        ['blinks per minute', o.blinksPerMinute === null ? '- (eyelids not annotated)' : `${o.blinksPerMinute.toFixed(1)} (${o.blinks} in ${rate(o.blinkObservedS, 1)} s)`, rate(ref.blinksPerMinute, 1)],
      ],
    ),
    'Gaze shift: a gaze that does not continue the one before (same value and target, starting where it ended); camera gazes and gazes under way when observation began not counted.',
  );
  if (o.study1) {
    out.push('', 'Study 1: per subject, gazes at targets, their mean duration, distinct targets (when identified on a gaze-target-id tier)');
    out.push(
      textTable(
        ['subject', 'observed s', 'gazes', 'mean dur s', 'distinct', 'distinct per min'],
        o.study1.subjects.map((s) => [s.id, s.observedS.toFixed(1), String(s.gazes), sec(s.meanDurationS), s.distinctTargets === null ? '-' : String(s.distinctTargets), rate(s.distinctPerMin, 1)]),
      ),
    );
  }
  for (const n of o.notes) out.push(`Note: ${n}`);
  if (ignoredTiers.length > 0) out.push('', `Ignored tiers (not of the scheme's linguistic types): ${ignoredTiers.length}`, ...ignoredTiers.map((t) => `  - ${t}`));
  return out.join('\n');
}
