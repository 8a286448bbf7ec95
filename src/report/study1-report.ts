import type { Trace } from '../trace/trace-format';
import { isCensored } from './table2-mapping';

/** Number of equal windows the run is split into to show that glance styles hold "throughout". */
export const STUDY1_WINDOWS = 4;
/** Presence in a window (seconds; at most half the window) below which a subject's distinct-target rate in it is not computed. */
export const MIN_PRESENCE_S = 30;

export interface Study1Subject {
  uid: number;
  glanceStyle: 'short' | 'long' | null;
  gazes: number;
  /** Mean duration of full-duration gazes at targets (entities), seconds, or null. */
  meanDurationS: number | null;
  /** Distinct targets (entities) looked at over the run. */
  distinctTargets: number;
  /**
   * Per window of the run: mean duration and distinct targets in that window, the seconds the
   * subject was present in it, and distinct targets per minute present (null under MIN_PRESENCE_S or half the window).
   */
  windows: { meanDurationS: number | null; distinctTargets: number; presenceS: number; distinctPerMin: number | null }[];
}

export interface Study1Group {
  subjects: number;
  /** Mean over the group's subjects of their mean durations (subjects with gazes). */
  meanDurationS: number | null;
  meanDistinctTargets: number | null;
  windows: { meanDurationS: number | null; meanDistinctTargets: number | null; meanDistinctPerMin: number | null }[];
}

export interface Study1Result {
  subjects: Study1Subject[];
  groups: { short: Study1Group; long: Study1Group };
  /**
   * Study 1's observations (1-4) hold in every window where both groups have gazes: short-glancers'
   * mean duration below long-glancers', their distinct targets per minute present above (a rate,
   * because subjects arrive and leave at different times: a subject present for half a window
   * would otherwise count as picking fewer targets). Null when a group is empty.
   */
  holds: boolean | null;
}

function mean(xs: number[]): number | null {
  if (xs.length === 0) return null;
  let s = 0;
  for (const x of xs) s += x;
  return s / xs.length;
}

/** Study 1's observations as numbers: per subject mean glance duration and distinct targets, grouped by glance style, per window of the run. */
export function computeStudy1(trace: Trace): Study1Result {
  const W = STUDY1_WINDOWS;
  const span = trace.durationS > 0 ? trace.durationS : 1;
  const subjects: Study1Subject[] = [];
  const byAgent = new Map<number, Trace['gazes']>();
  for (const g of trace.gazes) {
    if (g.direction !== 'entity' || g.targetId === null) continue;
    let list = byAgent.get(g.agent);
    if (!list) byAgent.set(g.agent, (list = []));
    list.push(g);
  }
  for (const p of trace.people) {
    if (!p.subject) continue;
    const gs = byAgent.get(p.uid) ?? [];
    const all = new Set<number>();
    const durs: number[] = [];
    const wd: number[][] = Array.from({ length: W }, () => []);
    const wt: Set<number>[] = Array.from({ length: W }, () => new Set<number>());
    for (const g of gs) {
      all.add(g.targetId!);
      const w = Math.min(W - 1, Math.max(0, Math.floor((g.start / span) * W)));
      wt[w]!.add(g.targetId!);
      if (!isCensored(g)) {
        durs.push(g.end - g.start);
        wd[w]!.push(g.end - g.start);
      }
    }
    subjects.push({
      uid: p.uid,
      glanceStyle: p.profile?.glanceStyle ?? null,
      gazes: gs.length,
      meanDurationS: mean(durs),
      distinctTargets: all.size,
      windows: wd.map((d, i) => {
        const a = (i * span) / W;
        const b = ((i + 1) * span) / W;
        const presenceS = Math.max(0, Math.min(b, p.leftS ?? span) - Math.max(a, p.bornS));
        return { meanDurationS: mean(d), distinctTargets: wt[i]!.size, presenceS, distinctPerMin: presenceS >= Math.min(MIN_PRESENCE_S, (b - a) / 2) ? wt[i]!.size / (presenceS / 60) : null };
      }),
    });
  }
  const group = (style: 'short' | 'long'): Study1Group => {
    const ss = subjects.filter((s) => s.glanceStyle === style && s.gazes > 0);
    return {
      subjects: ss.length,
      meanDurationS: mean(ss.flatMap((s) => (s.meanDurationS === null ? [] : [s.meanDurationS]))),
      meanDistinctTargets: mean(ss.map((s) => s.distinctTargets)),
      windows: Array.from({ length: W }, (_, i) => {
        const act = ss.filter((s) => s.windows[i]!.distinctTargets > 0);
        return {
          meanDurationS: mean(act.flatMap((s) => (s.windows[i]!.meanDurationS === null ? [] : [s.windows[i]!.meanDurationS!]))),
          meanDistinctTargets: mean(act.map((s) => s.windows[i]!.distinctTargets)),
          meanDistinctPerMin: mean(act.flatMap((s) => (s.windows[i]!.distinctPerMin === null ? [] : [s.windows[i]!.distinctPerMin!]))),
        };
      }),
    };
  };
  const short = group('short');
  const long = group('long');
  let holds: boolean | null = null;
  if (short.subjects > 0 && long.subjects > 0) {
    holds = true;
    for (let i = 0; i < W; i++) {
      const a = short.windows[i]!;
      const b = long.windows[i]!;
      if (a.meanDurationS === null || b.meanDurationS === null || a.meanDistinctPerMin === null || b.meanDistinctPerMin === null) continue;
      if (!(a.meanDurationS < b.meanDurationS) || !(a.meanDistinctPerMin > b.meanDistinctPerMin)) holds = false;
    }
  }
  return { subjects, groups: { short, long }, holds };
}
