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

/**
 * Obstacle avoidance for a person of radius r at tile point (x, y) moving at (vx, vy) m/s toward
 * the goal direction (gx, gy) (inputs in `io`, see AvoidIn): adds to acc[0], acc[1] a push (m/s)
 * away from solid objects closer than the margin, checked at the current position and at the
 * point the person will reach in `lookAheadS`. When the obstacle stands in the way of the goal,
 * the push also slides along its surface on the side of the goal, so that the person walks around
 * boxes and posts instead of stalling in front of them (the usual local minimum of pure repulsion).
 * `q` is scratch (StaticObstacles.SCRATCH numbers). Allocates nothing.
 */
export function avoidObstacles(obs: StaticObstacles, io: Float64Array, p: ObstacleParams, acc: Float64Array, q: Float64Array): void {
  const x = io[0]!, y = io[1]!, r = io[6]!, gx = io[4]!, gy = io[5]!;
  q[0] = x; q[1] = y;
  const c = obs.cellAt(q);
  const end = obs.cellStart[c + 1]!;
  const fx = x + io[2]! * p.lookAheadS, fy = y + io[3]! * p.lookAheadS;
  const margin = p.marginM, gain = p.gainMps;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    // One repulsion-and-slide term from the current point, then one from the look-ahead point.
    for (let pass = 0; pass < 2; pass++) {
      const px = pass === 0 ? x : fx, py = pass === 0 ? y : fy;
      q[0] = px; q[1] = py; q[5] = margin + r;
      if (obs.farFrom(o, q)) continue;
      obs.nearest(o, q);
      const d = q[4]! - r;
      if (d >= margin) continue;
      let nx = px - q[2]!, ny = py - q[3]!;
      const n = Math.sqrt(nx * nx + ny * ny);
      if (n < 1e-9) continue;
      // Inside: the surface point lies outward, so the outward normal is reversed.
      if (d + r < 0) { nx = -nx; ny = -ny; }
      nx /= n; ny /= n;
      const s = (gain * (margin - Math.max(d, 0))) / margin;
      let ax = nx * s, ay = ny * s;
      if (nx * gx + ny * gy < 0) {
        // In the way: slide along the surface toward the goal's side (left if exactly head-on).
        let tx = -ny, ty = nx;
        if (tx * gx + ty * gy < 0) { tx = -tx; ty = -ty; }
        ax += tx * s * 1.5; ay += ty * s * 1.5;
      }
      acc[0] = acc[0]! + ax; acc[1] = acc[1]! + ay;
    }
  }
}

/**
 * Hard constraint: moves the tile point (pos[0], pos[1]) of a person of radius pos[2] out of every
 * solid obstacle it overlaps (to touching distance), in place. `q` is scratch
 * (StaticObstacles.SCRATCH numbers). Allocates nothing.
 */
export function pushOutOfObstacles(obs: StaticObstacles, pos: Float64Array, q: Float64Array): void {
  const r = pos[2]!;
  q[0] = pos[0]!; q[1] = pos[1]!;
  const c = obs.cellAt(q);
  const end = obs.cellStart[c + 1]!;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    const x = pos[0]!, y = pos[1]!;
    q[0] = x; q[1] = y; q[5] = r;
    if (obs.farFrom(o, q)) continue;
    obs.nearest(o, q);
    const d = q[4]!;
    if (d >= r) continue;
    let nx = x - q[2]!, ny = y - q[3]!;
    const n = Math.sqrt(nx * nx + ny * ny);
    if (n < 1e-9) { nx = 1; ny = 0; } else { nx /= n; ny /= n; }
    // Inside: the surface point lies outward from the centre, so the outward normal is reversed.
    if (d < 0) { nx = -nx; ny = -ny; }
    pos[0] = q[2]! + nx * r;
    pos[1] = q[3]! + ny * r;
  }
}
