import type { GazeEvent } from '../sim/events/gaze-event';
import { csvRow, type CsvValue } from './csv-writer';

/** Columns of the gazes CSV, in order (times seconds, distance metres, bearing degrees positive to the left). */
export const GAZE_CSV_COLUMNS = [
  'id', 'agent', 'situation', 'start', 'end', 'duration', 'direction', 'targetId', 'targetKind', 'targetType',
  'zone', 'area', 'distanceM', 'bearingDeg', 'reason', 'endCause',
] as const;

/** The gaze fields the CSV needs (a GazeEvent or a trace gaze). */
export type CsvGaze = Pick<GazeEvent, 'id' | 'agent' | 'situation' | 'start' | 'end' | 'direction' | 'targetId' | 'targetKind' | 'targetType' | 'zone' | 'area' | 'distanceM' | 'bearingDeg' | 'reason' | 'endCause'>;

/** Rounds to `d` decimals for display (not used by the simulation). */
function r(x: number | null, d: number): number | null {
  if (x === null) return null;
  const f = 10 ** d;
  return Math.round(x * f) / f;
}

/** The CSV row of one gaze (duration = end - start, seconds). */
export function gazeCsvRow(g: CsvGaze): string {
  const values: CsvValue[] = [
    g.id, g.agent, g.situation, r(g.start, 4), r(g.end, 4), r(g.end - g.start, 4), g.direction, g.targetId, g.targetKind, g.targetType,
    g.zone, g.area, r(g.distanceM, 3), r(g.bearingDeg, 2), g.reason, g.endCause,
  ];
  return csvRow(values);
}

/** The gazes CSV as text pieces: the header row, then one row per gaze (for chunked Blob building). */
export function* gazesCsvParts(gazes: Iterable<CsvGaze>): Generator<string> {
  yield csvRow(GAZE_CSV_COLUMNS);
  for (const g of gazes) yield gazeCsvRow(g);
}

/** The whole gazes CSV as one string (small exports and tests). */
export function gazesCsv(gazes: Iterable<CsvGaze>): string {
  let s = '';
  for (const p of gazesCsvParts(gazes)) s += p;
  return s;
}
