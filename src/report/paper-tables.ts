import table1Json from '../../data/paper/table1.json';
import table2Json from '../../data/paper/table2.json';
import type { ZoneName } from '../sim/config/config-schema';

/** The paper's Table 2 rows without the camera (the camera is not in the simulated street). */
export const TABLE2_ROWS = ['sameGender', 'oppositeGender', 'shops', 'cars', 'ground', 'otherSide', 'unknown'] as const;
export type Table2Row = (typeof TABLE2_ROWS)[number];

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

interface Table2File {
  rows: { row: string; label: string; share: number; timeOnTargetS: number; avgS: number | null; minS: number | null; maxS: number | null }[];
}

/**
 * Table 2 of the paper (data/paper/table2.json) without the camera row, shares renormalised over
 * the remaining rows' time on target (same gender 3.2%, opposite 5.4%, shops 14.0%, cars 9.7%,
 * ground 26.9%, other side 17.2%, unknown 23.7%).
 */
export function paperTable2(): PaperTable2Row[] {
  const file = table2Json as Table2File;
  const rows = file.rows.filter((r) => (TABLE2_ROWS as readonly string[]).includes(r.row));
  let total = 0;
  for (const r of rows) total += r.timeOnTargetS;
  return TABLE2_ROWS.map((name) => {
    const r = rows.find((x) => x.row === name);
    if (!r) throw new Error(`data/paper/table2.json has no row ${name}`);
    return { row: name, label: r.label, share: r.timeOnTargetS / total, timeOnTargetS: r.timeOnTargetS, avgS: r.avgS, minS: r.minS, maxS: r.maxS };
  });
}

export interface PaperTable1Cell {
  zone: ZoneName;
  type: 'object' | 'person';
  lookedS: number;
  exposureS: number;
  share: number;
  avgDurationS: number | null;
}

/** Table 1 of the paper (data/paper/table1.json): per zone and object/person, in the file's order. */
export function paperTable1(): PaperTable1Cell[] {
  return (table1Json as { cells: PaperTable1Cell[] }).cells.map((c) => ({ ...c }));
}
