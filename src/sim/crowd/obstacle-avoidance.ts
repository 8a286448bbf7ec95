import type { StaticObstacles } from './static-obstacles';

/** Tuning of obstacle avoidance: clearance kept (m), push strength (m/s), look-ahead (s). */
export interface ObstacleParams {
  marginM: number;
  gainMps: number;
  lookAheadS: number;
}

/**
 * Obstacle avoidance for a person of radius `r` at tile point (x, y) moving at (vx, vy) m/s toward
 * the goal direction (gx, gy) (its path-following velocity): adds to acc[0], acc[1] a push (m/s)
 * away from solid objects closer than the margin, checked at the current position and at the
 * point the person will reach in `lookAheadS`. When the obstacle stands in the way of the goal,
 * the push also slides along its surface on the side of the goal, so that the person walks around
 * boxes and posts instead of stalling in front of them (the usual local minimum of pure repulsion).
 * `tmp` is scratch (2 numbers).
 */
export function avoidObstacles(obs: StaticObstacles, x: number, y: number, vx: number, vy: number, gx: number, gy: number, r: number, p: ObstacleParams, acc: Float64Array, tmp: Float64Array): void {
  const c = obs.cellOf(x, y);
  const end = obs.cellStart[c + 1]!;
  const fx = x + vx * p.lookAheadS, fy = y + vy * p.lookAheadS;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    pushFrom(obs, o, x, y, gx, gy, r, p, acc, tmp);
    pushFrom(obs, o, fx, fy, gx, gy, r, p, acc, tmp);
  }
}

/** One repulsion-and-slide term of avoidObstacles for obstacle `o` seen from (x, y). */
function pushFrom(obs: StaticObstacles, o: number, x: number, y: number, gx: number, gy: number, r: number, p: ObstacleParams, acc: Float64Array, tmp: Float64Array): void {
  if (obs.farFrom(o, x, y, p.marginM + r)) return;
  const d = obs.closest(o, x, y, tmp) - r;
  if (d >= p.marginM) return;
  let nx = x - tmp[0]!, ny = y - tmp[1]!;
  const n = Math.sqrt(nx * nx + ny * ny);
  if (n < 1e-9) return;
  // Inside: the surface point lies outward, so the outward normal is reversed.
  if (d + r < 0) { nx = -nx; ny = -ny; }
  nx /= n; ny /= n;
  const s = (p.gainMps * (p.marginM - Math.max(d, 0))) / p.marginM;
  let ax = nx * s, ay = ny * s;
  if (nx * gx + ny * gy < 0) {
    // In the way: slide along the surface toward the goal's side (left if exactly head-on).
    let tx = -ny, ty = nx;
    if (tx * gx + ty * gy < 0) { tx = -tx; ty = -ty; }
    ax += tx * s * 1.5; ay += ty * s * 1.5;
  }
  acc[0] = acc[0]! + ax; acc[1] = acc[1]! + ay;
}

/**
 * Hard constraint: moves tile point (pos[0], pos[1]) of a person of radius `r` out of every solid
 * obstacle it overlaps (to touching distance), in place. `tmp` is scratch (2 numbers).
 */
export function pushOutOfObstacles(obs: StaticObstacles, pos: Float64Array, r: number, tmp: Float64Array): void {
  const c = obs.cellOf(pos[0]!, pos[1]!);
  const end = obs.cellStart[c + 1]!;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    const x = pos[0]!, y = pos[1]!;
    if (obs.farFrom(o, x, y, r)) continue;
    const d = obs.closest(o, x, y, tmp);
    if (d >= r) continue;
    let nx = x - tmp[0]!, ny = y - tmp[1]!;
    const n = Math.sqrt(nx * nx + ny * ny);
    if (n < 1e-9) { nx = 1; ny = 0; } else { nx /= n; ny /= n; }
    // Inside: the surface point lies outward from the centre, so the outward normal is reversed.
    if (d < 0) { nx = -nx; ny = -ny; }
    pos[0] = tmp[0]! + nx * r;
    pos[1] = tmp[1]! + ny * r;
  }
}
