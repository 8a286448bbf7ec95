import { DEG } from '../../../src/sim/math/det-math';
import type { World } from '../../../src/sim/world/world';

/** Per-step samples of one person's realised angles (degrees) and lid, recorded after every step. */
export class PoseRecorder {
  t: number[] = [];
  torso: number[] = [];
  headYaw: number[] = [];
  headPitch: number[] = [];
  eyeYaw: number[] = [];
  eyePitch: number[] = [];
  lid: number[] = [];

  constructor(private readonly world: World, readonly slot: number) {}

  sample(time: number): void {
    const w = this.world;
    const s = this.slot;
    this.t.push(time);
    this.torso.push(w.torsoYaw[s]! / DEG);
    this.headYaw.push(w.headYaw[s]! / DEG);
    this.headPitch.push(w.headPitch[s]! / DEG);
    this.eyeYaw.push(w.eyeYaw[s]! / DEG);
    this.eyePitch.push(w.eyePitch[s]! / DEG);
    this.lid.push(w.lid[s]!);
  }

  get length(): number {
    return this.t.length;
  }

  /** Head orientation relative to the body (torso + head yaw, head pitch), degrees, at sample i. */
  headBodyYaw(i: number): number {
    return this.torso[i]! + this.headYaw[i]!;
  }

  /** Line of sight relative to the body (torso + head + eyes yaw; head + eyes pitch), degrees. */
  gazeYaw(i: number): number {
    return this.torso[i]! + this.headYaw[i]! + this.eyeYaw[i]!;
  }
  gazePitch(i: number): number {
    return this.headPitch[i]! + this.eyePitch[i]!;
  }
}

/** A head movement seen in a recording: rest, motion, rest (head relative to the body). */
export interface HeadMovement {
  /** Time the head started moving (start of its first moving step), seconds. */
  onset: number;
  /** Time the head came to rest (end of its last moving step), seconds. */
  settle: number;
  /** Sample indices of the last rest sample before and the last moving sample. */
  i0: number;
  i1: number;
  /** Angular distance between the rest positions before and after, degrees. */
  amplitudeDeg: number;
}

/**
 * Splits a recording into head movements: maximal runs of steps in which the head (relative to
 * the body) moves faster than `restDegS`, with the distance between the rest positions around it.
 */
export function headMovements(r: PoseRecorder, dt: number, restDegS = 0.5): HeadMovement[] {
  const out: HeadMovement[] = [];
  let start = -1;
  for (let i = 1; i < r.length; i++) {
    const dy = r.headBodyYaw(i) - r.headBodyYaw(i - 1);
    const dp = r.headPitch[i]! - r.headPitch[i - 1]!;
    const moving = Math.hypot(dy, dp) / dt > restDegS;
    if (moving && start < 0) start = i - 1;
    if (!moving && start >= 0) {
      const i1 = i - 1;
      const amp = Math.hypot(r.headBodyYaw(i1) - r.headBodyYaw(start), r.headPitch[i1]! - r.headPitch[start]!);
      out.push({ onset: r.t[start]!, settle: r.t[i1]!, i0: start, i1, amplitudeDeg: amp });
      start = -1;
    }
  }
  return out;
}
