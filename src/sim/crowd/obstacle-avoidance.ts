import type { StaticObstacles } from './static-obstacles';

/** Tuning of obstacle avoidance: clearance kept (m), push strength (m/s), look-ahead (s). */
export interface ObstacleParams {
  marginM: number;
  gainMps: number;
  lookAheadS: number;
}

/**
 * Obstacle avoidance for a person of radius `r` at tile point (x, y) moving at (vx, vy) m/s: adds to
 * acc[0], acc[1] a push (m/s) away from solid objects closer than the margin, and, for the point
 * the person will reach in `lookAheadS`, a push that slides along the obstacle's surface (on the
 * side the person is already moving to) so that it walks around boxes and posts instead of
 * stopping in front of them. `tmp` is scratch (2 numbers).
 */
export function avoidObstacles(obs: StaticObstacles, x: number, y: number, vx: number, vy: number, r: number, p: ObstacleParams, acc: Float64Array, tmp: Float64Array): void {
  const c = obs.cellOf(x, y);
  const end = obs.cellStart[c + 1]!;
  const fx = x + vx * p.lookAheadS, fy = y + vy * p.lookAheadS;
  for (let k = obs.cellStart[c]!; k < end; k++) {
    const o = obs.cellItems[k]!;
    const d = obs.closest(o, x, y, tmp) - r;
    if (d < p.marginM) {
      let nx = x - tmp[0]!, ny = y - tmp[1]!;
      const n = Math.sqrt(nx * nx + ny * ny);
      if (n > 1e-9) {
        if (d + r < 0) { nx = -nx; ny = -ny; }
        const s = (p.gainMps * (p.marginM - Math.max(d, 0))) / p.marginM;
        acc[0] = acc[0]! + (nx / n) * s; acc[1] = acc[1]! + (ny / n) * s;
      }
    }
    const df = obs.closest(o, fx, fy, tmp) - r;
    if (df < p.marginM) {
      let nx = fx - tmp[0]!, ny = fy - tmp[1]!;
      const n = Math.sqrt(nx * nx + ny * ny);
      if (n < 1e-9) continue;
      if (df + r < 0) { nx = -nx; ny = -ny; }
      nx /= n; ny /= n;
      // Tangent on the side of the current motion.
      let tx = -ny, ty = nx;
      if (tx * vx + ty * vy < 0) { tx = -tx; ty = -ty; }
      const s = (p.gainMps * (p.marginM - Math.max(df, 0))) / p.marginM;
      acc[0] = acc[0]! + (nx * 0.5 + tx) * s; acc[1] = acc[1]! + (ny * 0.5 + ty) * s;
    }
  }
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
