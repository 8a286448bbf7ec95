import type { World } from '../../src/sim/world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

/**
 * The torso (yaw relative to the body, radians): it turns only for large, lasting gaze shifts,
 * slowly (peak about 12 degrees/s). When the desired gaze yaw is beyond `thresholdDeg` and the
 * gaze is planned to last at least `minGazeS`, the torso takes the part beyond the threshold
 * (within its range), so the head and eyes keep the rest. A large but short glance leaves the
 * torso where it is; a gaze within the threshold lets it relax back toward the body facing (0).
 * Either way the torso turns at least as far as needed to bring the target within reach of head
 * and eyes (range permitting).
 * Rotation about the vertical only.
 */
export class TorsoController {
  /** Signed yaw change of the last `step`, radians. */
  delta = 0;

  constructor(private readonly profile: AngularProfile) {}

  /**
   * Torso goal relative to the body for a desired gaze yaw (rel. body, radians), the gaze's planned
   * duration (s) and the torso's current yaw (radians).
   */
  goal(desiredYaw: number, plannedS: number, current: number, p: RealisationParams): number {
    const a = desiredYaw < 0 ? -desiredYaw : desiredYaw;
    let g: number;
    if (a <= p.torsoThreshold) g = 0;
    else if (plannedS < p.torsoMinGazeS) g = current;
    else {
      const t = a - p.torsoThreshold;
      g = desiredYaw < 0 ? -t : t;
    }
    // Never leave the target out of reach of head and eyes when the torso could bring it in.
    const reach = p.headYawRange + p.eyeYawRange;
    if (g < desiredYaw - reach) g = desiredYaw - reach;
    else if (g > desiredYaw + reach) g = desiredYaw + reach;
    if (g > p.torsoYawRange) g = p.torsoYawRange;
    else if (g < -p.torsoYawRange) g = -p.torsoYawRange;
    return g;
  }

  /** Moves the torso of `slot` one step toward `goal` at up to `peak` rad/s (speed class applied by the caller). */
  step(world: World, state: RealisationState, slot: number, goal: number, peak: number, accel: number, dt: number, p: RealisationParams): void {
    const x0 = world.torsoYaw[slot]!;
    const pr = this.profile;
    pr.step(x0, 0, state.torsoVel[slot]!, 0, goal, 0, peak, accel, dt);
    let x = pr.x;
    if (x > p.torsoYawRange) x = p.torsoYawRange;
    else if (x < -p.torsoYawRange) x = -p.torsoYawRange;
    world.torsoYaw[slot] = x;
    state.torsoVel[slot] = pr.vx;
    this.delta = x - x0;
  }
}
