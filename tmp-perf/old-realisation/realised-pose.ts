import { DEG, wrapAngle } from '../../src/sim/math/det-math';
import type { World } from '../../src/sim/world/world';

const RAD_TO_DEG = 1 / DEG;

/** The realised gaze pose of one person, degrees (yaw positive to the left, pitch positive up) and lid 0..1. */
export interface RealisedPose {
  /** Torso yaw relative to the body facing. */
  torsoYawDeg: number;
  /** Head yaw and pitch relative to the torso. */
  headYawDeg: number;
  headPitchDeg: number;
  /** Eye yaw and pitch relative to the head. */
  eyeYawDeg: number;
  eyePitchDeg: number;
  /** Line of sight in the world: body + torso + head + eyes yaw (wrapped to (-180, 180]), head + eyes pitch. */
  gazeWorldYawDeg: number;
  gazePitchDeg: number;
  /** Eyelid closure, 0 open to 1 closed; above 0 means mid-blink. */
  lid: number;
}

/** A pose object to reuse with `readRealisedPose` (allocate once per reader, not per sample). */
export function newRealisedPose(): RealisedPose {
  return { torsoYawDeg: 0, headYawDeg: 0, headPitchDeg: 0, eyeYawDeg: 0, eyePitchDeg: 0, gazeWorldYawDeg: 0, gazePitchDeg: 0, lid: 0 };
}

/**
 * Reads the realised angles of the person in `slot` into `out` (degrees), for traces and the
 * scene. RealisationSystem keeps the world arrays current every step, so any sampling rate
 * (for example `config.trace.sampleHz`) can read them after a step; radians are in
 * `World.torsoYaw`, `headYaw`, `headPitch`, `eyeYaw`, `eyePitch` and `lid` directly.
 */
export function readRealisedPose(world: World, slot: number, out: RealisedPose): RealisedPose {
  const t = world.torsoYaw[slot]!;
  const hy = world.headYaw[slot]!;
  const hp = world.headPitch[slot]!;
  const ey = world.eyeYaw[slot]!;
  const ep = world.eyePitch[slot]!;
  out.torsoYawDeg = t * RAD_TO_DEG;
  out.headYawDeg = hy * RAD_TO_DEG;
  out.headPitchDeg = hp * RAD_TO_DEG;
  out.eyeYawDeg = ey * RAD_TO_DEG;
  out.eyePitchDeg = ep * RAD_TO_DEG;
  out.gazeWorldYawDeg = wrapAngle(world.bodyYaw[slot]! + t + hy + ey) * RAD_TO_DEG;
  out.gazePitchDeg = (hp + ep) * RAD_TO_DEG;
  out.lid = world.lid[slot]!;
  return out;
}

/** True while the person in `slot` is mid-blink (lids not fully open), for the scene. */
export function isMidBlink(world: World, slot: number): boolean {
  return world.lid[slot]! > 0;
}
