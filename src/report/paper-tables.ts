import study1Json from '../../data/paper/study1.json';
import study2Json from '../../data/paper/study2.json';
import type { ZoneName } from '../sim/config/config-schema';
import { parseObservedTables, TABLE2_ROWS, type ObservedTables, type Table2Row } from '../observe/observed-tables';

export { TABLE2_ROWS, type Table2Row };

/**
 * The observations a run is compared with: the paper's by default (data/paper/study1.json for
 * waiting, Table 1; data/paper/study2.json for walking, Table 2), or any other observed-tables
 * set (`--observed FILE`, the panel's import). The functions below give a set's tables in the
 * shape the report and the calibration read; their default argument is the paper's.
 */
export const PAPER_STUDY1: ObservedTables = parseObservedTables(study1Json);
export const PAPER_STUDY2: ObservedTables = parseObservedTables(study2Json);

/** The paper's observations of a situation (Study 1 waiting, Study 2 walking). */
export function paperObservations(situation: 'waiting' | 'walking'): ObservedTables {
  return situation === 'waiting' ? PAPER_STUDY1 : PAPER_STUDY2;
}

/** Whether an observation set's name is one of the paper's (its figures are then labelled "paper" in the report). */
export function isPaperName(name: string): boolean {
  return name === PAPER_STUDY1.name || name === PAPER_STUDY2.name;
}

/** The reference sets of one comparison: Table 1's (waiting) and Table 2's (walking). */
export interface ObservationRefs {
  waiting: ObservedTables;
  walking: ObservedTables;
}

/** The paper's for both tables, with `observed` (if any) in place of the paper's for its situation. */
export function observationRefs(observed?: ObservedTables | null): ObservationRefs {
  return {
    waiting: observed && observed.situation === 'waiting' ? observed : PAPER_STUDY1,
    walking: observed && observed.situation === 'walking' ? observed : PAPER_STUDY2,
  };
}

export interface PaperTable2Row {
  row: Table2Row;
  label: string;
  /** Share of gaze time with the camera row left out and the rest renormalised (0..1). */
  share: number;
  timeOnTargetS: number;
  avgS: number | null;
  minS: number | null;
  maxS: number | null;
}

/**
 * Table 2 of a walking observation set without the camera row, shares renormalised over the
 * remaining rows' time on target (the paper's: same gender 3.2%, opposite 5.4%, shops 14.0%,
 * cars 9.7%, ground 26.9%, other side 17.2%, unknown 23.7%).
 */
export function paperTable2(obs: ObservedTables = PAPER_STUDY2): PaperTable2Row[] {
  const t2 = obs.table2;
  if (!t2) throw new Error(`observations ${obs.name} (${obs.situation}) have no Table 2`);
  return TABLE2_ROWS.map((name) => {
    const r = t2.rows.find((x) => x.row === name);
    if (!r) throw new Error(`observations ${obs.name} have no Table 2 row ${name}`);
    return { row: name, label: r.label, share: r.share ?? 0, timeOnTargetS: r.timeOnTargetS, avgS: r.meanDurationS, minS: r.minDurationS, maxS: r.maxDurationS };
  });
}

export interface PaperTable1Cell {
  zone: ZoneName;
  type: 'object' | 'person';
  lookedS: number;
  exposureS: number;
  /** The looked-at share of the time present; null when the observations saw no target of the cell. */
  share: number | null;
  avgDurationS: number | null;
}

/** Table 1 of a waiting observation set: per zone and object/person, in the set's order. */
export function paperTable1(obs: ObservedTables = PAPER_STUDY1): PaperTable1Cell[] {
  const t1 = obs.table1;
  if (!t1) throw new Error(`observations ${obs.name} (${obs.situation}) have no Table 1`);
  return t1.cells.map((c) => ({ zone: c.zone, type: c.type, lookedS: c.lookedS, exposureS: c.exposureS, share: c.share, avgDurationS: c.meanDurationS }));
}
