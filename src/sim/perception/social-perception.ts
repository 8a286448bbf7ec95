import type { SimConfig } from '../config/config-schema';
import { dcos, DEG } from '../math/det-math';

/**
 * Social perception (CADIA Populus, Pedica and Vilhjalmsson 2008, as used by the paper): the
 * proxemic zone (Hall 1966) of every entity around a subject, and whether the subject *senses* it
 * socially. Intimate and personal are sensed all around; the social and public zones have a blind
 * cone behind the subject (paper: 90 and 150 degrees, full angles); the extra zone (beyond public,
 * up to the perception range) is seen only, never sensed.
 *
 * The blind cones are centred on the back direction of the subject's BODY facing (`World.bodyYaw`,
 * legs/torso root), not the head: turning the head does not move them. Classification uses dot
 * products against cosines precomputed from the configuration, never atan2.
 */

/** Zone indices, in the order of ZONE_NAMES (config-schema.ts); -1 means beyond the perception range. */
export const Zone = { intimate: 0, personal: 1, social: 2, public: 3, extra: 4, none: -1 } as const;

/** Precomputed social perception parameters (metres; cosines of half blind-cone angles). */
export interface SocialPerceptionParams {
  intimateM: number;
  personalM: number;
  socialM: number;
  publicM: number;
  /** Perception range, metres: nothing beyond it is perceived at all. */
  rangeM: number;
  /** cos(socialDeg / 2): the social blind cone's half angle. */
  socialBlindCos: number;
  /** cos(publicDeg / 2). */
  publicBlindCos: number;
  /** True when the cone is a full circle (>= 360 degrees): nothing in that zone is sensed. */
  socialBlindAll: boolean;
  publicBlindAll: boolean;
}

/** Builds the parameters from `config.perception` (once per configuration, not per pair). */
export function socialPerceptionParams(p: SimConfig['perception']): SocialPerceptionParams {
  const z = p.zones;
  return {
    intimateM: z.intimateM,
    personalM: z.personalM,
    socialM: z.socialM,
    publicM: z.publicM,
    rangeM: z.rangeM,
    socialBlindCos: dcos((p.blindCones.socialDeg / 2) * DEG),
    publicBlindCos: dcos((p.blindCones.publicDeg / 2) * DEG),
    socialBlindAll: p.blindCones.socialDeg >= 360,
    publicBlindAll: p.blindCones.publicDeg >= 360,
  };
}

/**
 * Proxemic zone of an entity at `distM` metres: intimate d < intimateM <= personal < personalM <=
 * social < socialM <= public < publicM <= extra <= rangeM; beyond rangeM: Zone.none (not perceived).
 */
export function zoneOf(distM: number, p: SocialPerceptionParams): number {
  if (distM < p.intimateM) return Zone.intimate;
  if (distM < p.personalM) return Zone.personal;
  if (distM < p.socialM) return Zone.social;
  if (distM < p.publicM) return Zone.public;
  if (distM <= p.rangeM) return Zone.extra;
  return Zone.none;
}

/**
 * True if the offset (dx, dy) (metres, entity minus subject, length `distM`) lies strictly inside
 * the blind cone behind a subject facing the unit vector (fx, fy): the angle between the offset
 * and the back direction (-fx, -fy) is below the half angle whose cosine is `halfCos`.
 * The cone's edge itself counts as sensed.
 */
export function inBlindCone(dx: number, dy: number, distM: number, fx: number, fy: number, halfCos: number): boolean {
  // dot(d, back) > cos(half) * |d|  <=>  angle(d, back) < half
  return -(dx * fx + dy * fy) > halfCos * distM;
}

/**
 * Whether the subject senses socially an entity in `zone` at offset (dx, dy), distance `distM`,
 * with its body facing the unit vector (fx, fy). Intimate and personal: always; social and public:
 * outside their blind cones; extra and beyond: never (seen only).
 */
export function sensedSocially(zone: number, dx: number, dy: number, distM: number, fx: number, fy: number, p: SocialPerceptionParams): boolean {
  if (zone === Zone.intimate || zone === Zone.personal) return true;
  if (zone === Zone.social) return !p.socialBlindAll && !inBlindCone(dx, dy, distM, fx, fy, p.socialBlindCos);
  if (zone === Zone.public) return !p.publicBlindAll && !inBlindCone(dx, dy, distM, fx, fy, p.publicBlindCos);
  return false;
}
