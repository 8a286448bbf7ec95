import { FIDELITY_TARGETS, table1Check, table2Check } from './fidelity-targets';
import type { TraceReport } from './trace-report';

/** One target on one run: held or not, and the figures behind it. */
export interface Verdict {
  target: string;
  ok: boolean;
  detail: string;
}

const f1 = (v: number | null | undefined) => (v === null || v === undefined ? '-' : v.toFixed(1));

/**
 * Issue 7's targets on one run's report, with the figures that decide each (the cells or rows
 * that miss). Bus stop (waiting): Table 1 shares, Table 1 mean durations, Study 1. Street
 * (walking): Table 2's distance, its mean durations, no full gaze outside the paper's min-max.
 */
export function fidelityVerdicts(r: TraceReport): Verdict[] {
  const T = FIDELITY_TARGETS;
  if (r.situation === 'waiting') {
    const c = table1Check(r.table1);
    const worst = c.cells.reduce((m, x) => Math.max(m, Math.abs(x.shareDiff!)), 0);
    const worstM = c.timed.reduce((m, x) => Math.max(m, Math.abs(x.meanDurationRelDiff!)), 0);
    const s1 = r.study1;
    return [
      {
        target: `Table 1 shares within ${T.table1ShareDiff * 100} pp`, ok: c.sharesOk,
        detail: `${c.cells.length - c.offShares.length}/${c.cells.length} cells, worst ${(worst * 100).toFixed(1)} pp`
          + (c.sharesOk ? '' : `; off: ${c.offShares.map((x) => `${x.zone}.${x.type} ${(x.share! * 100).toFixed(1)}% vs ${(x.paperShare * 100).toFixed(0)}%`).join(', ')}`),
      },
      {
        target: `Table 1 mean durations within ${T.table1DurationRelDiff * 100}%`, ok: c.durationsOk,
        detail: `${c.timed.length - c.offDurations.length}/${c.timed.length} cells, worst ${(worstM * 100).toFixed(1)}%`
          + (c.durationsOk ? '' : `; off: ${c.offDurations.map((x) => `${x.zone}.${x.type} ${x.meanDurationS!.toFixed(2)} s vs ${x.paperAvgS} s (n ${x.durationsCounted})`).join(', ')}`),
      },
      {
        target: "Study 1's observations hold", ok: s1.holds === true,
        detail: s1.holds === null
          ? 'not computable (a glance style absent)'
          : s1.groups.short.windows.map((w, i) => {
            const l = s1.groups.long.windows[i]!;
            return `w${i + 1} ${f1(w.meanDurationS)}/${f1(l.meanDurationS)} s ${f1(w.meanDistinctPerMin)}/${f1(l.meanDistinctPerMin)} per min`;
          }).join(', ') + ' (short/long)',
      },
    ];
  }
  const c = table2Check(r.table2);
  const worstM = c.timed.reduce((m, x) => Math.max(m, Math.abs(x.meanDurationRelDiff ?? 1)), 0);
  return [
    { target: `Table 2 TVD <= ${T.table2Tvd}`, ok: c.tvdOk, detail: `TVD ${r.table2.tvd.toFixed(4)}` },
    {
      target: `Table 2 mean durations within ${T.table2DurationRelDiff * 100}%`, ok: c.durationsOk,
      detail: `${c.timed.length - c.offDurations.length}/${c.timed.length} rows, worst ${(worstM * 100).toFixed(1)}%`
        + (c.durationsOk ? '' : `; off: ${c.offDurations.map((x) => `${x.row} ${x.meanDurationS?.toFixed(3)} s vs ${x.paperAvgS} s`).join(', ')}`),
    },
    { target: 'Table 2 no duration outside min-max', ok: c.rangeOk, detail: c.rangeOk ? 'none outside' : c.outside.map((x) => `${x.row}: ${x.outsidePaperRange}`).join(', ') },
  ];
}
