import { Flag, type World } from '../world/world';
import type { NeighbourBuffer } from '../spatial/neighbour-index';

/** Tuning of the avoidance between people (from the scene's steering section). */
export interface AvoidanceParams {
  horizonS: number;
  avoidGainMps: number;
  separationGainMps: number;
}

/** Distance beyond contact plus comfort over which the separation push grows, metres. */
const SEPARATION_BAND_M = 0.3;

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const PERSON = Flag.person, ACTIVE = Flag.active;

/**
 * Collision avoidance between people: adds to acc[0], acc[1] a velocity correction (m/s) for the
 * person in `self` (who keeps `comfort[self]` metres beyond contact) from the people in `nb`
 * (other entities are skipped). Two parts:
 * - anticipation: for each neighbour, the time of closest approach at the current velocities; if
 *   it comes within the horizon and the predicted miss distance is under contact plus comfort,
 *   steer away from the predicted meeting point, more strongly the sooner it is (people slow and
 *   pass rather than bump);
 * - separation: a push away from anyone already closer than contact plus comfort plus a band.
 * A head-on case with no sideways offset is broken to the walker's right, deterministically.
 */
export function avoidPeople(world: World, self: number, nb: NeighbourBuffer, comfort: Float64Array, p: AvoidanceParams, acc: Float64Array): void {
  const { posX, posY, velX, velY, radius, flags } = world;
  const xi = posX[self]!, yi = posY[self]!, vxi = velX[self]!, vyi = velY[self]!, ri = radius[self]!;
  const comfortM = comfort[self]!;
  let ax = 0, ay = 0;
  for (let k = 0; k < nb.count; k++) {
    const j = nb.ids[k]!;
    if ((flags[j]! & PERSON) === 0) continue;
    const px = posX[j]! - xi, py = posY[j]! - yi;
    const d = Math.sqrt(px * px + py * py);
    const rsum = ri + radius[j]! + comfortM;
    // Separation.
    const band = rsum + SEPARATION_BAND_M;
    if (d < band && d > 1e-9) {
      const s = p.separationGainMps * (band - d) / SEPARATION_BAND_M;
      ax -= (px / d) * s; ay -= (py / d) * s;
    }
    // Anticipation: relative velocity of self with respect to j.
    const wx = vxi - velX[j]!, wy = vyi - velY[j]!;
    const w2 = wx * wx + wy * wy;
    if (w2 < 1e-6) continue;
    const tca = (px * wx + py * wy) / w2;
    if (tca <= 0 || tca > p.horizonS) continue;
    // j's position relative to self at the time of closest approach.
    let mx = px - wx * tca, my = py - wy * tca;
    let dm = Math.sqrt(mx * mx + my * my);
    const reach = rsum + 0.1;
    if (dm >= reach) continue;
    if (dm < 1e-3) {
      // Head-on: pretend j passes on self's left, so self goes right.
      const w = Math.sqrt(w2);
      mx = -wy / w; my = wx / w; dm = 1;
    } else { mx /= dm; my /= dm; }
    const s = p.avoidGainMps * (1 - tca / p.horizonS) * (reach - Math.min(dm, reach)) / reach;
    ax -= mx * s; ay -= my * s;
  }
  acc[0] = acc[0]! + ax;
  acc[1] = acc[1]! + ay;
}

/**
 * Hard non-overlap between people: moves `self` out of anyone closer than the sum of their radii
 * (half the overlap when the other also moves, all of it when the other stands still). The
 * candidates are ids[from .. from + count) (ascending slots: a neighbour query's result or a
 * walker's contact list; non-people and removed slots are skipped). Positions are updated in
 * place; candidates are processed in ascending order, so the result is deterministic.
 */
export function separateHard(world: World, self: number, ids: Int32Array, from: number, count: number, otherMoves: (slot: number) => boolean): void {
  const { posX, posY, radius, flags } = world;
  const end = from + count;
  for (let k = from; k < end; k++) {
    const j = ids[k]!;
    if ((flags[j]! & PERSON) === 0 || (flags[j]! & ACTIVE) === 0) continue;
    const px = posX[self]! - posX[j]!, py = posY[self]! - posY[j]!;
    const min = radius[self]! + radius[j]!;
    const d2 = px * px + py * py;
    if (d2 >= min * min) continue;
    const d = Math.sqrt(d2);
    const share = otherMoves(j) ? 0.5 : 1;
    let nx: number, ny: number;
    if (d > 1e-9) { nx = px / d; ny = py / d; } else { nx = self < j ? -1 : 1; ny = 0; }
    posX[self] = posX[self]! + nx * (min - d) * share;
    posY[self] = posY[self]! + ny * (min - d) * share;
  }
}
