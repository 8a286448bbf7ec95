import type { World } from '../world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

/**
 * The torso (yaw relative to the body, radians): it turns only for large, lasting gaze shifts,
 * slowly (peak about 12 degrees/s). When the desired gaze yaw is beyond `thresholdDeg` and the
 * gaze is planned to last at least `minGazeS`, the torso takes the part beyond the threshold
 * (within its range), so the head and eyes keep the rest; for any other gaze it relaxes back
 * toward the body facing (0). Rotation about the vertical only.
 */
export class TorsoController {
  /** Signed yaw change of the last `step`, radians. */
  delta = 0;

  constructor(private readonly profile: AngularProfile) {}

  /** Torso goal relative to the body for a desired gaze yaw (rel. body, radians) and the gaze's planned duration (s). */
  goal(desiredYaw: number, plannedS: number, p: RealisationParams): number {
    const a = desiredYaw < 0 ? -desiredYaw : desiredYaw;
    if (a <= p.torsoThreshold || plannedS < p.torsoMinGazeS) return 0;
    let t = a - p.torsoThreshold;
    if (t > p.torsoYawRange) t = p.torsoYawRange;
    return desiredYaw < 0 ? -t : t;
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
