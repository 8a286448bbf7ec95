import type { ObservedTables } from '../observe/observed-tables';
import type { GazeEvent, SimEvent, Situation } from '../sim/events/gaze-event';
import { observationRefs, paperTable1, paperTable2, type ObservationRefs } from '../report/paper-tables';
import { isCensored, table2RowOf } from '../report/table2-mapping';

/** One row of the live statistics: simulated gaze-time share and mean duration beside the observed ones (the paper's by default). */
export interface StatsRow {
  key: string;
  label: string;
  /** Share of all gaze time (street) or of presence time looked at (bus stop), 0..1; null when unknown. */
  share: number | null;
  meanS: number | null;
  count: number;
  paperShare: number | null;
  paperMeanS: number | null;
}


/**
 * The street row of a gaze, with the report's mapping (src/report/table2-mapping.ts): the far
 * side of the street and the other-side fallback as "other side", persons by gender, shops,
 * cars and buses, the ground; other objects and the ahead, left, right and random directions
 * as "unknown".
 */
export function streetRowOf(g: GazeEvent): string {
  return table2RowOf(g) ?? 'unknown';
}

/**
 * Running statistics of the current run for the live chart, fed with simulation events: per
 * target type the gaze time and count of ended gazes; for the bus stop also the presence time
 * per type from exposure summaries (looked share = gaze time / presence time, as Table 1).
 */
export class RunningStats {
  private readonly timeS = new Map<string, number>();
  private readonly count = new Map<string, number>();
  /** Time and count of the gazes whose duration is complete (not cut by the subject leaving or the run ending), for mean durations. */
  private readonly fullS = new Map<string, number>();
  private readonly fullN = new Map<string, number>();
  private readonly exposureS = new Map<string, number>();
  private total = 0;
  situation: Situation;
  private refs: ObservationRefs = observationRefs(null);

  constructor(situation: Situation) {
    this.situation = situation;
  }

  /** Compares with `observed` (for its situation; the paper's for the other), or with the paper's again (null). */
  setObserved(observed: ObservedTables | null): void {
    this.refs = observationRefs(observed);
  }

  /** The observation set the rows are compared with now (the current situation's). */
  get observed(): ObservedTables {
    return this.refs[this.situation];
  }

  reset(situation: Situation): void {
    this.situation = situation;
    this.timeS.clear();
    this.count.clear();
    this.fullS.clear();
    this.fullN.clear();
    this.exposureS.clear();
    this.total = 0;
  }

  /** Feeds one simulation event (only gaze ends and exposures count). */
  add(e: SimEvent): void {
    if (e.type === 'gaze-end') this.addGaze(e.gaze);
    else if (e.type === 'exposure') for (const [k, v] of Object.entries(e.exposureS)) this.exposureS.set(k, (this.exposureS.get(k) ?? 0) + v);
  }

  addGaze(g: GazeEvent): void {
    if (g.direction === 'none') return;
    const key = this.situation === 'walking' ? streetRowOf(g) : g.direction === 'entity' ? g.targetType : 'fallback';
    const d = Math.max(0, g.end - g.start);
    this.timeS.set(key, (this.timeS.get(key) ?? 0) + d);
    this.count.set(key, (this.count.get(key) ?? 0) + 1);
    if (!isCensored(g)) {
      this.fullS.set(key, (this.fullS.get(key) ?? 0) + d);
      this.fullN.set(key, (this.fullN.get(key) ?? 0) + 1);
    }
    this.total += d;
  }

  /** Number of ended gazes counted. */
  get gazes(): number {
    let n = 0;
    for (const v of this.count.values()) n += v;
    return n;
  }

  /** The rows for the chart, in the paper's order. */
  rows(): StatsRow[] {
    const mean = (k: string) => {
      const n = this.fullN.get(k) ?? 0;
      return n > 0 ? (this.fullS.get(k) ?? 0) / n : null;
    };
    if (this.situation === 'walking') {
      return paperTable2(this.refs.walking).map((p) => {
        const key = p.row;
        return {
          key,
          label: p.label,
          share: this.total > 0 ? (this.timeS.get(key) ?? 0) / this.total : null,
          meanS: mean(key),
          count: this.count.get(key) ?? 0,
          paperShare: p.share,
          paperMeanS: p.avgS,
        };
      });
    }
    return paperTable1(this.refs.waiting).map((c) => {
      const key = `${c.zone}.${c.type}`;
      const exp = this.exposureS.get(key) ?? 0;
      return {
        key,
        label: `${c.zone} ${c.type}`,
        share: exp > 0 ? Math.min(1, (this.timeS.get(key) ?? 0) / exp) : null,
        meanS: mean(key),
        count: this.count.get(key) ?? 0,
        paperShare: c.share,
        paperMeanS: c.avgDurationS,
      };
    });
  }
}
