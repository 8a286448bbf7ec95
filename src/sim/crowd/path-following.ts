import { CrowdAgents, MAX_PATH_POINTS, PointFlag } from './crowd-agents';

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const EXACT = PointFlag.exact;

/**
 * Path following: the point a walker heads for is its current waypoint shifted sideways by the
 * walker's lateral offset (`CrowdAgents.lat`, metres, positive to the left of the segment leading
 * to the waypoint), so that a crowd spreads over the width of its route instead of walking in
 * single file. Exact points (spots, doors) are not shifted.
 *
 * Writes the target (tile coordinates) to out[0], out[1] and the unit direction of the segment
 * leading to it to out[2], out[3]; returns the waypoint's flags.
 */
export function currentTarget(a: CrowdAgents, slot: number, out: Float64Array): number {
  const base = slot * MAX_PATH_POINTS;
  const k = a.pathIdx[slot]!;
  const n = a.pathLen[slot]!;
  const px = a.pathX[base + k]!, py = a.pathY[base + k]!;
  let dx = 1, dy = 0;
  if (k > 0) { dx = px - a.pathX[base + k - 1]!; dy = py - a.pathY[base + k - 1]!; }
  else if (n > 1) { dx = a.pathX[base + 1]! - px; dy = a.pathY[base + 1]! - py; }
  const len = Math.sqrt(dx * dx + dy * dy);
  if (len > 1e-9) { dx /= len; dy /= len; } else { dx = 1; dy = 0; }
  out[2] = dx; out[3] = dy;
  const f = a.pathFlags[base + k]!;
  if ((f & EXACT) !== 0) { out[0] = px; out[1] = py; return f; }
  const lat = a.lat[slot]!;
  out[0] = px - dy * lat;
  out[1] = py + dx * lat;
  return f;
}

/**
 * Whether a walker has reached its current target: `t` holds the target and segment direction
 * written by currentTarget (t[0..3]), the walker's tile position (t[4], t[5], metres) and the
 * reach radii (t[6] for ordinary points, t[7] for exact ones, metres). Reached when within the
 * reach of the target, or, for ordinary points, past the line through it across the segment.
 * Numbers go through `t` so that the hot loop passes none (V8 boxes numbers passed to calls).
 */
export function reachedTarget(t: Float64Array, flags: number): boolean {
  const dx = t[4]! - t[0]!, dy = t[5]! - t[1]!;
  const d2 = dx * dx + dy * dy;
  if ((flags & EXACT) !== 0) return d2 < t[7]! * t[7]!;
  return d2 < t[6]! * t[6]! || dx * t[2]! + dy * t[3]! >= 0;
}
