import { clamp as clampImported } from '../../src/sim/math/det-math';
import type { World } from '../../src/sim/world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

/** Imported binding copied into a local once (it can be an accessor call in the hot loop under tsx). */
const clamp = clampImported;

/**
 * The head (yaw and pitch relative to the torso, radians). It follows the eyes after a latency
 * (`head.latencyS`, applied by the system) and takes over what the eyes cannot reach, after
 * Pejsa et al. (2015): the head turns at least far enough for the target to come within the
 * eyes' range, plus the share `alignment` of the rest of the way toward facing the target
 * (0: minimum, 1: the head faces the target). Peak speed about 100 degrees/s, scaled by the
 * person's speed class; always within its range (yaw +-90, up 30, down 45 degrees by default).
 */
export class HeadController {
  /** Goal of the last `goal` call, radians (yaw rel. torso, pitch). */
  goalYaw = 0;
  goalPitch = 0;
  /** Displacement of the last `step`, radians. */
  deltaYaw = 0;
  deltaPitch = 0;

  constructor(private readonly profile: AngularProfile) {}

  /** Head goal for a desired gaze direction relative to the torso (yaw, pitch radians); writes goalYaw/goalPitch. */
  goal(gazeYaw: number, gazePitch: number, p: RealisationParams): void {
    const a = gazeYaw < 0 ? -gazeYaw : gazeYaw;
    const minYaw = a > p.eyeYawRange ? a - p.eyeYawRange : 0;
    let hy = minYaw + p.headAlignment * (a - minYaw);
    if (hy > p.headYawRange) hy = p.headYawRange;
    this.goalYaw = gazeYaw < 0 ? -hy : hy;
    let minPitch = 0;
    if (gazePitch > p.eyeUp) minPitch = gazePitch - p.eyeUp;
    else if (gazePitch < -p.eyeDown) minPitch = gazePitch + p.eyeDown;
    this.goalPitch = clamp(minPitch + p.headAlignment * (gazePitch - minPitch), -p.headDown, p.headUp);
  }

  /**
   * Moves the head of `slot` one step toward (goalYaw, goalPitch) at up to `peak` rad/s.
   * `pitchCap` is the highest pitch allowed this step (level for idle modes, see the system).
   */
  step(world: World, state: RealisationState, slot: number, goalYaw: number, goalPitch: number, peak: number, accel: number, dt: number, p: RealisationParams, pitchCap: number): void {
    const y0 = world.headYaw[slot]!;
    const p0 = world.headPitch[slot]!;
    const pr = this.profile;
    pr.step(y0, p0, state.headVelYaw[slot]!, state.headVelPitch[slot]!, goalYaw, goalPitch, peak, accel, dt);
    const y = clamp(pr.x, -p.headYawRange, p.headYawRange);
    const up = pitchCap < p.headUp ? pitchCap : p.headUp;
    const pitch = clamp(pr.y, -p.headDown, up);
    world.headYaw[slot] = y;
    world.headPitch[slot] = pitch;
    state.headVelYaw[slot] = pr.vx;
    state.headVelPitch[slot] = pr.vy;
    this.deltaYaw = y - y0;
    this.deltaPitch = pitch - p0;
  }
}
