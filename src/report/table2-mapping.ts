import type { TraceGaze } from '../trace/trace-format';
import type { Table2Row } from './paper-tables';

/**
 * How the model's gazes map onto the paper's Table 2 rows (stated in every report and in
 * data/README.md, "Report mapping"):
 * - any target or direction on the far side of the street (farSide), and the otherSide fallback -> otherSide
 * - persons -> sameGender / oppositeGender (by the gaze's decision type)
 * - shops -> shops; cars and buses -> cars
 * - other objects (pickets, lamps, signs, bins, ...) -> unknown (the paper's "other" category has no row)
 * - fallback ground -> ground; fallback ahead, left, right, and random gaze -> unknown
 */
export const TABLE2_MAPPING_TEXT = [
  'persons -> Same/Opposite Gender (by the gaze\'s decision type)',
  'shops -> Shops; cars and buses -> Cars',
  'other objects (pickets, lamps, signs, bins, ...) -> Unknown',
  'fallback ground -> Ground',
  'fallback other side, and any target on the far side of the street -> Other Side',
  'fallback ahead / left / right, random gaze -> Unknown',
  'camera row left out (no camera in the simulation), the other rows renormalised',
];

/** The Table 2 row of one gaze; null for a gaze that is not a gaze (direction none). */
export function table2RowOf(g: TraceGaze): Table2Row | null {
  if (g.direction === 'none') return null;
  if (g.farSide || g.direction === 'otherSide') return 'otherSide';
  if (g.direction === 'ground') return 'ground';
  if (g.direction !== 'entity') return 'unknown';
  if (g.targetType === 'sameGender' || g.targetType === 'oppositeGender') return g.targetType;
  if (g.targetKind === 'person') return 'unknown';
  if (g.targetKind === 'shop' || g.targetType === 'shops') return 'shops';
  if (g.targetKind === 'car' || g.targetKind === 'bus' || g.targetType === 'cars') return 'cars';
  return 'unknown';
}

/** Gazes whose duration was cut by the end of observation (run end, subject leaving, still open): left out of duration statistics. */
export function isCensored(g: TraceGaze): boolean {
  return g.endCause === null || g.endCause === 'run-end' || g.endCause === 'subject-left';
}
