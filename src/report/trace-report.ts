import type { ObservedTables } from '../observe/observed-tables';
import type { Trace } from '../trace/trace-format';
import { FIDELITY_TARGETS } from './fidelity-targets';
import { isPaperName, observationRefs } from './paper-tables';
import { computeStudy1, STUDY1_WINDOWS, type Study1Result } from './study1-report';
import { computeTable1, type Table1Result } from './table1-report';
import { TABLE2_MAPPING_TEXT } from './table2-mapping';
import { computeTable2, type Table2Result } from './table2-report';

/** Everything `npm run report` shows, computed from the trace alone (printed as text, or as this object with --json). */
export interface TraceReport {
  scene: string;
  situation: 'waiting' | 'walking';
  seed: number;
  behaviour: string;
  durationS: number;
  subjects: number;
  gazes: number;
  mapping: string[];
  /** The observation sets compared with: Table 1's (waiting) and Table 2's (walking), by name and label. */
  observed: { waiting: { name: string; label: string }; walking: { name: string; label: string } };
  table2: Table2Result;
  table1: Table1Result;
  study1: Study1Result;
}

/**
 * The report of a trace against the paper's observations, or against `observed` for its situation
 * (an observed-tables set: `npm run report -- TRACE --observed FILE`); the other table keeps the paper's.
 */
export function buildReport(trace: Trace, observed?: ObservedTables | null): TraceReport {
  const refs = observationRefs(observed);
  return {
    scene: trace.scene,
    situation: trace.situation,
    seed: trace.seed,
    behaviour: trace.config.behaviour,
    durationS: trace.durationS,
    subjects: trace.people.filter((p) => p.subject).length,
    gazes: trace.gazes.length,
    mapping: TABLE2_MAPPING_TEXT,
    observed: { waiting: { name: refs.waiting.name, label: refs.waiting.label }, walking: { name: refs.walking.name, label: refs.walking.label } },
    table2: computeTable2(trace, refs.walking),
    table1: computeTable1(trace, undefined, refs.waiting),
    study1: computeStudy1(trace),
  };
}

export const pct = (v: number | null) => (v === null ? '-' : `${(v * 100).toFixed(1)}%`);
export const sec = (v: number | null, d = 2) => (v === null ? '-' : v.toFixed(d));
export const rel = (v: number | null) => (v === null ? '' : `${v >= 0 ? '+' : ''}${(v * 100).toFixed(0)}%`);

/** Formats rows as a left/right aligned text table (first column left, others right). */
export function textTable(header: string[], rows: string[][]): string {
  const w = header.map((h, i) => Math.max(h.length, ...rows.map((r) => (r[i] ?? '').length)));
  const fmt = (r: string[]) => r.map((c, i) => (i === 0 ? c.padEnd(w[i]!) : c.padStart(w[i]!))).join('  ');
  return [fmt(header), w.map((n) => '-'.repeat(n)).join('  '), ...rows.map(fmt)].join('\n');
}

function bar(v: number, max: number, width = 24): string {
  const n = max > 0 ? Math.round((v / max) * width) : 0;
  return '#'.repeat(Math.max(0, Math.min(width, n)));
}

/** Table 2's text section (table, distance, notes and the row mapping). */
export function formatTable2Section(t2: Table2Result, mapping: readonly string[], title = 'Table 2 (street): share of gaze time per target type, camera row left out, rest renormalised', ref = 'paper', who = 'sim'): string[] {
  const out: string[] = ['', title];
  if (t2.noGaze) out.push('  (no gazes in the trace: the subjects look ahead, counted as Unknown)');
  out.push(
    textTable(
      ['type', `${who} time s`, `${who} %`, `${ref} %`, 'gazes', 'avg s', `${ref} avg`, 'diff', 'min s', 'max s', `${ref} min-max`, 'outside'],
      t2.rows.map((x) => [
        x.label, x.timeS.toFixed(1), pct(x.share), pct(x.paperShare), String(x.gazes), sec(x.meanDurationS), sec(x.paperAvgS), rel(x.meanDurationRelDiff),
        sec(x.minDurationS), sec(x.maxDurationS), x.paperMinS === null ? '-' : `${x.paperMinS}-${x.paperMaxS}`, x.paperMinS === null ? '' : String(x.outsidePaperRange),
      ]),
    ),
  );
  out.push(`Total variation distance to the ${ref === 'paper' ? 'paper' : 'observations'}: ${t2.tvd.toFixed(4)} (target <= ${FIDELITY_TARGETS.table2Tvd})`);
  out.push(`Durations: gazes cut by the end of the ${who === 'sim' ? 'run or the subject leaving' : 'observation'} are left out of avg/min/max ("outside": full gazes outside the ${ref === 'paper' ? 'paper\'s' : 'observed'} min-max).`);
  if (mapping.length > 0) out.push('Mapping of the model onto the paper\'s rows:', ...mapping.map((m) => `  - ${m}`));
  return out;
}

/** Table 1's text section (table, cells within bounds, note on "present"). */
export function formatTable1Section(t1: Table1Result, title = 'Table 1 (bus stop): time on target out of time present, per proxemic zone and object/person', ref = 'paper', who = 'sim'): string[] {
  const out: string[] = ['', title];
  out.push(
    textTable(
      ['zone', 'type', 'looked s', 'present s', `${who} %`, `${ref} %`, 'diff pp', 'gazes', 'avg s', `${ref} avg`, 'diff'],
      t1.cells.map((c) => [
        c.zone, c.type, c.lookedS.toFixed(1), c.exposureS.toFixed(1), pct(c.share), pct(c.paperExposureS > 0 || c.paperShare > 0 ? c.paperShare : null), c.shareDiff === null ? '-' : (c.shareDiff * 100).toFixed(1),
        String(c.gazes), sec(c.meanDurationS), sec(c.paperAvgS), rel(c.meanDurationRelDiff),
      ]),
    ),
  );
  out.push(`Cells with >= ${t1.minExposureS} s present: ${t1.withinShare} of ${t1.qualifying} within ${FIDELITY_TARGETS.table1ShareDiff * 100} pp of the ${ref === 'paper' ? 'paper' : 'observations'}; largest difference ${t1.maxShareDiff === null ? '-' : `${(t1.maxShareDiff * 100).toFixed(1)} pp`}; exposure-weighted mean difference ${t1.weightedShareDiff === null ? '-' : `${(t1.weightedShareDiff * 100).toFixed(1)} pp`}`);
  if (who === 'sim') out.push('"present": seconds a target of the cell was the subject\'s single picked target of interest (the gaze that followed: the look, or the aversion after a declined look); see data/README.md, "Report mapping".');
  return out;
}

/** The report as human-readable text: Table 2 (walking) and/or Table 1 (waiting) beside the paper, and Study 1's figures. */
export function formatReport(r: TraceReport): string {
  const out: string[] = [];
  out.push(`Trace: scene ${r.scene} (${r.situation}), seed ${r.seed}, behaviour ${r.behaviour}, ${r.durationS.toFixed(1)} s simulated, ${r.subjects} subjects, ${r.gazes} gazes`);
  const obs = r.observed;
  const refOf = (o: { name: string }) => (isPaperName(o.name) ? 'paper' : 'obs');
  for (const o of [obs.walking, obs.waiting]) if (refOf(o) === 'obs') out.push(`Observations compared with: ${o.label} (${o.name}; "obs" columns)`);
  // The built-in scenes keep their titles; another scene is named in them.
  const t2Title = r.scene === 'street' ? undefined : `Table 2 (${r.scene}): share of gaze time per target type, camera row left out, rest renormalised`;
  const t1Title = r.scene === 'busstop' ? undefined : `Table 1 (${r.scene}): time on target out of time present, per proxemic zone and object/person`;
  if (r.situation === 'walking' || r.table2.totalS > 0) out.push(...formatTable2Section(r.table2, r.mapping, t2Title, refOf(obs.walking)));
  if (r.situation === 'waiting' || r.table1.cells.some((c) => c.lookedS > 0)) out.push(...formatTable1Section(r.table1, t1Title, refOf(obs.waiting)));
  const s1 = r.study1;
  out.push('', `Study 1 observations: per subject, mean glance duration at targets and distinct targets (run split into ${STUDY1_WINDOWS} windows)`);
  const maxDur = Math.max(0, ...s1.subjects.map((s) => s.meanDurationS ?? 0));
  const maxT = Math.max(0, ...s1.subjects.map((s) => s.distinctTargets));
  for (const style of ['short', 'long', null] as const) {
    const ss = s1.subjects.filter((s) => s.glanceStyle === style);
    if (ss.length === 0) continue;
    out.push(`  ${style === null ? 'no profile' : `${style}-glancers`}:`);
    for (const s of ss) out.push(`    #${String(s.uid).padEnd(5)} dur ${sec(s.meanDurationS).padStart(6)} s ${bar(s.meanDurationS ?? 0, maxDur).padEnd(24)} targets ${String(s.distinctTargets).padStart(4)} ${bar(s.distinctTargets, maxT)}`);
  }
  const g = s1.groups;
  out.push(
    textTable(
      ['group', 'subjects', 'mean dur s', 'distinct', ...Array.from({ length: STUDY1_WINDOWS }, (_, i) => `w${i + 1} dur/distinct/per min`)],
      (['short', 'long'] as const).map((k) => [
        `${k}-glancers`, String(g[k].subjects), sec(g[k].meanDurationS), sec(g[k].meanDistinctTargets, 1),
        ...g[k].windows.map((w) => `${sec(w.meanDurationS)}/${sec(w.meanDistinctTargets, 1)}/${sec(w.meanDistinctPerMin, 1)}`),
      ]),
    ),
  );
  out.push(`Short-glancers shorter and with more distinct targets per minute present than long-glancers in every window: ${s1.holds === null ? 'n/a (a group is empty)' : s1.holds ? 'yes' : 'NO'}`);
  // Study 1 observed waiting subjects; on a walking trace the figures are shown for reference only.
  if (r.situation === 'walking') out.push('(Study 1 observed waiting subjects at the bus stop: on a walking trace these figures are for reference, not a check.)');
  return out.join('\n');
}

/** The report as the --json object (numbers as computed). */
export function reportJson(r: TraceReport): string {
  return JSON.stringify(r, null, 2);
}
