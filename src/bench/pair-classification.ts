import { DEG, dcos } from '../sim/math/det-math';
import type { PerceptionWorkloadParams } from './perception-workload';

/** Zones in the classification code (code = zone * VIEW_CLASSES + view). */
export const ZONE_CLASSES = 4;
/** View classes: 0 central, 1 peripheral, 2 outside the view. */
export const VIEW_CLASSES = 3;
/** Number of classification codes per agent. */
export const PAIR_CLASSES = ZONE_CLASSES * VIEW_CLASSES;
/** Code of a pair that is out of range or in a blind cone. */
export const DROPPED = -1;

/**
 * Precomputed thresholds for {@link classifyPair}: squared radii, and for each angle threshold
 * the signed square c*|c| of its cosine, so that "angle to the other <= A" becomes
 * dot*|dot| >= cos(A)*|cos(A)| * d^2 with no sqrt and no atan2 (t -> t*|t| is increasing).
 */
export class PairThresholds {
  readonly intimate2: number;
  readonly personal2: number;
  readonly social2: number;
  readonly public2: number;
  /** Signed squared cosines: social and public blind-cone edges, central and peripheral half-angles. */
  readonly socialSeen: number;
  readonly publicSeen: number;
  readonly central: number;
  readonly peripheral: number;

  constructor(p: PerceptionWorkloadParams) {
    const ss = (deg: number) => { const c = dcos(deg * DEG); return c * Math.abs(c); };
    this.intimate2 = p.intimateM * p.intimateM;
    this.personal2 = p.personalM * p.personalM;
    this.social2 = p.socialM * p.socialM;
    this.public2 = p.publicM * p.publicM;
    // Seen unless the angle from the facing exceeds 180 - blind / 2 (inside the cone behind).
    this.socialSeen = ss(180 - p.socialBlindDeg / 2);
    this.publicSeen = ss(180 - p.publicBlindDeg / 2);
    this.central = ss(p.centralDeg / 2);
    this.peripheral = ss(p.peripheralDeg / 2);
  }
}

/**
 * Classifies the other agent at offset (dx, dy) metres, squared distance d2, from an agent facing
 * the unit vector (fx, fy): returns zone * VIEW_CLASSES + view, or DROPPED if it is beyond the
 * public zone or in a blind cone. Zones: intimate d < 0.45, personal < 1.2, social < 3.6,
 * public <= 7.6 m (inclusive, like the neighbour query). Intimate and personal are sensed all
 * around. A point on a cone's edge counts as inside the view (>=). Coincident agents (d = 0) are
 * central. Shared by the fast path and the reference, so both classify identically.
 */
export function classifyPair(t: PairThresholds, dx: number, dy: number, d2: number, fx: number, fy: number): number {
  const zone = pairZone(t, d2);
  if (zone < 0) return DROPPED;
  const dot = dx * fx + dy * fy;
  return pairClass(t, zone, dot * Math.abs(dot), d2);
}

/** Proxemic zone of a squared distance d2 (m^2): 0 intimate, 1 personal, 2 social, 3 public, DROPPED beyond. */
export function pairZone(t: PairThresholds, d2: number): number {
  if (d2 > t.public2) return DROPPED;
  return d2 < t.intimate2 ? 0 : d2 < t.personal2 ? 1 : d2 < t.social2 ? 2 : 3;
}

/**
 * Class code of a pair in `zone` whose direction has signed squared cosine `s` times d2
 * (s = dot * |dot| with dot = offset . facing), or DROPPED if in the zone's blind cone. Every
 * test is `s >= threshold * d2` for one of the four thresholds of {@link PairThresholds}.
 */
export function pairClass(t: PairThresholds, zone: number, s: number, d2: number): number {
  if (zone === 2 && !(s >= t.socialSeen * d2)) return DROPPED;
  if (zone === 3 && !(s >= t.publicSeen * d2)) return DROPPED;
  const view = s >= t.central * d2 ? 0 : s >= t.peripheral * d2 ? 1 : 2;
  return zone * VIEW_CLASSES + view;
}

