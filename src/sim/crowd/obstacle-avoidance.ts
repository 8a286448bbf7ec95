import type { StaticObstacles } from './static-obstacles';

/** Tuning of obstacle avoidance: clearance kept (m), push strength (m/s), look-ahead (s). */
export interface ObstacleParams {
  marginM: number;
  gainMps: number;
  lookAheadS: number;
}

/**
 * Layout of the input array of avoidObstacles: a person's tile position (m), velocity (m/s), goal
 * direction (its path-following velocity, m/s) and radius (m). Numbers go through a Float64Array
 * because V8 boxes every number passed to a call it does not inline (one allocation each).
 */
export const AvoidIn = { x: 0, y: 1, vx: 2, vy: 3, gx: 4, gy: 5, r: 6, size: 7 } as const;

/** Slack kept below a reach when deciding that a list holds every obstacle needed, metres (covers rounding). */
export const REACH_SLACK_M = 1e-6;
/** Larger than any obstacle index: the end marker of a merged list. */
const NO_OBSTACLE = 0x7fffffff;

/**
 * Obstacle avoidance for a person of radius r at tile point (x, y) moving at (vx, vy) m/s toward
 * the goal direction (gx, gy) (inputs in `io`, see AvoidIn): adds to acc[0], acc[1] a push (m/s)
 * away from solid objects closer than the margin, checked at the current position and at the
 * point the person will reach in `lookAheadS`. When the obstacle stands in the way of the goal,
 * the push also slides along its surface on the side of the goal, so that the person walks around
 * boxes and posts instead of stalling in front of them (the usual local minimum of pure repulsion).
 * `q` is scratch (StaticObstacles.SCRATCH numbers). Allocates nothing.
 *
 * Fast path: only obstacles within the margin of a point add a term, so the near lists (reach
 * `obs.nearReachM`) of the current point's cell and of the look-ahead point's cell hold every one;
 * merged in ascending obstacle order, current point before look-ahead point for the same obstacle,
 * they add the same terms in the same order as `avoidObstaclesAll` over the long-reach list of the
 * current cell, so the result is identical to the bit. When a point lies outside the grid, the
 * clearance exceeds the near reach or the look-ahead exceeds the long reach, it is that function.
 */
export function avoidObstacles(obs: StaticObstacles, io: Float64Array, p: ObstacleParams, acc: Float64Array, q: Float64Array): void {
  const x = io[0]!, y = io[1]!, r = io[6]!, vx = io[2]!, vy = io[3]!;
  const fx = x + vx * p.lookAheadS, fy = y + vy * p.lookAheadS;
  const clear = p.marginM + r;
  // The long-reach list of the current cell holds every obstacle within `clear` of the look-ahead
  // point only while the look-ahead distance stays within the rest of the long reach.
  const ahead = obs.reachM - clear - REACH_SLACK_M;
  if (clear < obs.nearReachM - REACH_SLACK_M && ahead > 0 && (vx * vx + vy * vy) * p.lookAheadS * p.lookAheadS < ahead * ahead) {
    q[0] = x; q[1] = y;
    const c0 = obs.cellInside(q);
    q[0] = fx; q[1] = fy;
    const c1 = obs.cellInside(q);
    if (c0 >= 0 && c1 >= 0) {
      const start = obs.nearStart, items = obs.nearItems;
      let a = start[c0]!, b = start[c1]!;
      const aEnd = start[c0 + 1]!, bEnd = start[c1 + 1]!;
      while (a < aEnd || b < bEnd) {
        const oa = a < aEnd ? items[a]! : NO_OBSTACLE, ob = b < bEnd ? items[b]! : NO_OBSTACLE;
        if (oa <= ob) { q[0] = x; q[1] = y; a++; addObstacleTerm(obs, oa, io, p, acc, q); }
        else { q[0] = fx; q[1] = fy; b++; addObstacleTerm(obs, ob, io, p, acc, q); }
      }
      return;
    }
  }
  avoidObstaclesAll(obs, io, p, acc, q);
}

/**
 * The plain form of avoidObstacles: every obstacle of the current point's long-reach cell list,
 * each tested at the current point, then at the look-ahead point (the reference the fast path
 * must match).
 */
export function avoidObstaclesAll(obs: StaticObstacles, io: Float64Array, p: ObstacleParams, acc: Float64Array, q: Float64Array): void {
  const x = io[0]!, y = io[1]!;
  q[0] = x; q[1] = y;
  const c = obs.cellAt(q);
  const end = obs.cellStart[c + 1]!;
  const fx = x + io[2]! * p.lookAheadS, fy = y + io[3]! * p.lookAheadS;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    // One repulsion-and-slide term from the current point, then one from the look-ahead point.
    q[0] = x; q[1] = y;
    addObstacleTerm(obs, o, io, p, acc, q);
    q[0] = fx; q[1] = fy;
    addObstacleTerm(obs, o, io, p, acc, q);
  }
}

/**
 * The repulsion-and-slide term of obstacle `o` at the tile point (q[0], q[1]) for the person in
 * `io`, added to acc (nothing when the point is at least the margin clear of it).
 */
function addObstacleTerm(obs: StaticObstacles, o: number, io: Float64Array, p: ObstacleParams, acc: Float64Array, q: Float64Array): void {
  const px = q[0]!, py = q[1]!, r = io[6]!, margin = p.marginM;
  q[5] = margin + r;
  if (obs.farFrom(o, q)) return;
  obs.nearest(o, q);
  const d = q[4]! - r;
  if (d >= margin) return;
  let nx = px - q[2]!, ny = py - q[3]!;
  const n = Math.sqrt(nx * nx + ny * ny);
  if (n < 1e-9) return;
  // Inside: the surface point lies outward, so the outward normal is reversed.
  if (d + r < 0) { nx = -nx; ny = -ny; }
  nx /= n; ny /= n;
  const gx = io[4]!, gy = io[5]!;
  const s = (p.gainMps * (margin - Math.max(d, 0))) / margin;
  let ax = nx * s, ay = ny * s;
  if (nx * gx + ny * gy < 0) {
    // In the way: slide along the surface toward the goal's side (left if exactly head-on).
    let tx = -ny, ty = nx;
    if (tx * gx + ty * gy < 0) { tx = -tx; ty = -ty; }
    // Never toward a side with no room to pass (a post by the kerb): the other way round.
    if (tx * obs.passX[o]! + ty * obs.passY[o]! < 0) { tx = -tx; ty = -ty; }
    ax += tx * s * 1.5; ay += ty * s * 1.5;
  }
  acc[0] = acc[0]! + ax; acc[1] = acc[1]! + ay;
}

/**
 * Hard constraint: moves the tile point (pos[0], pos[1]) of a person of radius pos[2] out of every
 * solid obstacle it overlaps (to touching distance), in place, in ascending obstacle order over
 * the long-reach list of the point's cell. `q` is scratch (StaticObstacles.SCRATCH numbers).
 * Allocates nothing.
 *
 * Fast path: an obstacle of that list but not of the near list is farther than `obs.nearReachM`
 * from every point of the cell, so while the pushes so far moved the point less than
 * nearReachM - radius it cannot overlap it: the near list alone gives the same pushes. Past that
 * drift (a rare deep overlap) the rest of the long-reach list is processed as the plain loop would.
 */
export function pushOutOfObstacles(obs: StaticObstacles, pos: Float64Array, q: Float64Array): void {
  const r = pos[2]!, x0 = pos[0]!, y0 = pos[1]!;
  const slack = obs.nearReachM - r - REACH_SLACK_M;
  q[0] = x0; q[1] = y0;
  const cn = slack > 0 ? obs.cellInside(q) : -1;
  // (q[0], q[1]) still hold (x0, y0).
  if (cn < 0) { pushOutFrom(obs, pos, q, -1); return; }
  const end = obs.nearStart[cn + 1]!;
  for (let k = obs.nearStart[cn]!; k < end; k++) {
    const o = obs.nearItems[k]!;
    if (!pushOutOf(obs, o, pos, q)) continue;
    const dx = pos[0]! - x0, dy = pos[1]! - y0;
    if (dx * dx + dy * dy >= slack * slack) { q[0] = x0; q[1] = y0; pushOutFrom(obs, pos, q, o); return; }
  }
}

/**
 * The plain loop of pushOutOfObstacles over the long-reach list of the cell of the tile point
 * (q[0], q[1]) (where the person stood before any push), from the first obstacle after `after`
 * (-1: all; the reference the fast path must match).
 */
export function pushOutFrom(obs: StaticObstacles, pos: Float64Array, q: Float64Array, after: number): void {
  const c = obs.cellAt(q);
  const end = obs.cellStart[c + 1]!;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    if (o > after) pushOutOf(obs, o, pos, q);
  }
}

/** Moves the person at (pos[0], pos[1]) of radius pos[2] out of obstacle `o` if it overlaps it; returns whether it moved. */
function pushOutOf(obs: StaticObstacles, o: number, pos: Float64Array, q: Float64Array): boolean {
  const x = pos[0]!, y = pos[1]!, r = pos[2]!;
  q[0] = x; q[1] = y; q[5] = r;
  if (obs.farFrom(o, q)) return false;
  obs.nearest(o, q);
  const d = q[4]!;
  if (d >= r) return false;
  let nx = x - q[2]!, ny = y - q[3]!;
  const n = Math.sqrt(nx * nx + ny * ny);
  if (n < 1e-9) { nx = 1; ny = 0; } else { nx /= n; ny /= n; }
  // Inside: the surface point lies outward from the centre, so the outward normal is reversed.
  if (d < 0) { nx = -nx; ny = -ny; }
  pos[0] = q[2]! + nx * r;
  pos[1] = q[3]! + ny * r;
  return true;
}
