import type { MultiRunReport, Spread } from './across-runs';
import { FIDELITY_TARGETS } from './fidelity-targets';
import { TABLE2_MAPPING_TEXT } from './table2-mapping';
import { isPaperName } from './paper-tables';
import { formatTable1Section, formatTable2Section, pct, sec, textTable } from './trace-report';

const yesNo = (v: boolean | null) => (v === null ? '-' : v ? 'yes' : 'NO');
/** A share spread's sd in percentage points, or '-'. */
const pp = (s: Spread) => (s.sd === null ? '-' : (s.sd * 100).toFixed(1));
/** A duration spread's sd relative to its mean, or '-'. */
const relSd = (s: Spread) => (s.sd === null || s.mean === null || s.mean === 0 ? '-' : `${((s.sd / s.mean) * 100).toFixed(1)}%`);
const ofRuns = (k: number, n: number) => `${k} of ${n}`;

/**
 * The text of `npm run report -- A B ...`: the runs pooled as one table, then how each figure
 * varies from run to run and on how many runs each of issue 7's targets holds, then one line per run.
 */
export function formatMultiRunReport(m: MultiRunReport): string {
  const T = FIDELITY_TARGETS;
  const a = m.acrossRuns;
  const lengths = [...new Set(m.perRun.map((r) => r.durationS.toFixed(1)))];
  const ref1 = isPaperName(m.observed.waiting.name) ? 'paper' : 'obs';
  const ref2 = isPaperName(m.observed.walking.name) ? 'paper' : 'obs';
  const out: string[] = [
    `Traces: ${m.runs} runs of scene ${m.scene} (${m.situation}), behaviour ${m.behaviour}, ${lengths.join(' / ')} s simulated each; seeds ${m.seeds.join(', ')}`,
  ];
  for (const [o, ref] of [[m.observed.waiting, ref1], [m.observed.walking, ref2]] as const) if (ref === 'obs' && (o === m.observed.waiting ? a.table1 : a.table2)) out.push(`Observations compared with: ${o.label} (${o.name}; "obs" columns)`);
  if (a.table1) {
    out.push(...formatTable1Section(m.pooled.table1, `Table 1 pooled over the ${m.runs} runs (times and counts added; cells compared at >= ${T.table1MinExposureS} s present per run on average)`, ref1));
    out.push('', `Table 1 across runs: each cell over the runs where it had >= ${T.table1MinExposureS} s present`);
    out.push(
      textTable(
        ['zone', 'type', 'runs', `${ref1} %`, 'mean %', 'sd pp', 'min %', 'max %', `within ${T.table1ShareDiff * 100} pp`, `${ref1} avg`, 'mean s', 'sd', `within ${T.table1DurationRelDiff * 100}%`],
        a.table1.cells.map((c) => [
          c.zone, c.type, String(c.share.runs), pct(c.paperShare), pct(c.share.mean), pp(c.share), pct(c.share.min), pct(c.share.max), c.share.runs ? String(c.shareWithin) : '-',
          sec(c.paperAvgS), sec(c.meanDurationS.mean), relSd(c.meanDurationS), c.meanDurationS.runs ? String(c.durationWithin) : '-',
        ]),
      ),
    );
    out.push(
      `Runs with every compared cell within ${T.table1ShareDiff * 100} pp: ${ofRuns(a.table1.runsSharesWithin, m.runs)}; every mean duration within ${T.table1DurationRelDiff * 100}%: ${ofRuns(a.table1.runsDurationsWithin, m.runs)}; both: ${ofRuns(a.table1.runsAllWithin, m.runs)}`,
    );
  }
  if (a.table2) {
    out.push(...formatTable2Section(m.pooled.table2, TABLE2_MAPPING_TEXT, `Table 2 pooled over the ${m.runs} runs (times and counts added), camera row left out`, ref2));
    out.push('', 'Table 2 across runs');
    out.push(
      textTable(
        ['type', `${ref2} %`, 'mean %', 'sd pp', 'min %', 'max %', `${ref2} avg`, 'mean s', 'sd', `within ${T.table2DurationRelDiff * 100}%`],
        a.table2.rows.map((x) => [
          x.label, pct(x.paperShare), pct(x.share.mean), pp(x.share), pct(x.share.min), pct(x.share.max),
          sec(x.paperAvgS), sec(x.meanDurationS.mean), relSd(x.meanDurationS), x.meanDurationS.runs ? String(x.durationWithin) : '-',
        ]),
      ),
    );
    const t = a.table2.tvd;
    out.push(
      `Total variation distance per run: mean ${sec(t.mean, 4)}, sd ${sec(t.sd, 4)}, largest ${sec(t.max, 4)}; <= ${T.table2Tvd} on ${ofRuns(a.table2.runsTvdWithin, m.runs)} runs`,
      `Runs with every mean duration within ${T.table2DurationRelDiff * 100}%: ${ofRuns(a.table2.runsDurationsWithin, m.runs)}; with no full gaze outside the ${ref2 === 'paper' ? 'paper\'s' : 'observed'} min-max: ${ofRuns(a.table2.runsRangeWithin, m.runs)}; all three: ${ofRuns(a.table2.runsAllWithin, m.runs)}`,
    );
  }
  if (a.study1) out.push(`Study 1's observations hold on ${ofRuns(a.study1.holds, a.study1.checked)} runs where both glance styles are present`);
  out.push('', 'Per run');
  out.push(
    a.table1
      ? textTable(
        ['trace', 'seed', 'shares', 'largest pp', 'durations', 'study 1'],
        m.perRun.map((r) => [r.name, String(r.seed), yesNo(r.table1SharesWithin), r.table1MaxShareDiff === null ? '-' : (r.table1MaxShareDiff * 100).toFixed(1), yesNo(r.table1DurationsWithin), yesNo(r.study1Holds)]),
      )
      : textTable(
        ['trace', 'seed', 'TVD', 'durations', 'min-max'],
        m.perRun.map((r) => [r.name, String(r.seed), sec(r.table2Tvd, 4), yesNo(r.table2DurationsWithin), yesNo(r.table2RangeWithin)]),
      ),
  );
  return out.join('\n');
}
