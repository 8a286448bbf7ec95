import type { World } from '../world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

// Layout of TorsoController.io.
const DESIRED = 0, PLANNED = 1, CURRENT = 2, GOAL_OUT = 3;
const GOAL = 4, PEAK = 5, ACCEL = 6, DT = 7, DELTA = 8;

/**
 * The torso (yaw relative to the body, radians): it turns only for large, lasting gaze shifts,
 * slowly (peak about 12 degrees/s). When the desired gaze yaw is beyond `thresholdDeg` and the
 * gaze is planned to last at least `minGazeS`, the torso takes the part beyond the threshold
 * (within its range), so the head and eyes keep the rest. A large but short glance leaves the
 * torso where it is; a gaze within the threshold lets it relax back toward the body facing (0).
 * Either way the torso turns at least as far as needed to bring the target within reach of head
 * and eyes (range permitting).
 * Rotation about the vertical only.
 *
 * Hot path: `goalFromIo` and `stepFromIo` exchange doubles through the preallocated `io` array
 * (no boxed numbers per call); `goal` and `step` are the same computations with plain arguments.
 * RealisationSystem calls `goalFromIo` on gaze shifts and inlines the per-step goal and step
 * (same operations) in its loop; the tests hold the two bit-identical.
 */
export class TorsoController {
  /**
   * goalFromIo in: [0] desired gaze yaw rel. body (rad), [1] planned gaze duration (s), [2] current
   * torso yaw (rad); out: [3] goal (rad). stepFromIo in: [4] goal (rad), [5] peak (rad/s),
   * [6] accel (rad/s^2), [7] dt (s); out: [8] signed yaw change (rad).
   */
  readonly io = new Float64Array(9);

  constructor(private readonly profile: AngularProfile) {}

  /** Signed yaw change of the last step, radians. */
  get delta(): number { return this.io[DELTA]!; }

  /**
   * Torso goal relative to the body for a desired gaze yaw (rel. body, radians), the gaze's planned
   * duration (s) and the torso's current yaw (radians).
   */
  goal(desiredYaw: number, plannedS: number, current: number, p: RealisationParams): number {
    const io = this.io;
    io[DESIRED] = desiredYaw; io[PLANNED] = plannedS; io[CURRENT] = current;
    this.goalFromIo(p);
    return io[GOAL_OUT]!;
  }

  /** `goal` on `io[0..2]`, result in `io[3]`. */
  goalFromIo(p: RealisationParams): void {
    const io = this.io;
    const desiredYaw = io[DESIRED]!;
    const a = desiredYaw < 0 ? -desiredYaw : desiredYaw;
    let g: number;
    if (a <= p.torsoThreshold) g = 0;
    else if (io[PLANNED]! < p.torsoMinGazeS) g = io[CURRENT]!;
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
    io[GOAL_OUT] = g;
  }

  /** Moves the torso of `slot` one step toward `goal` at up to `peak` rad/s (speed class applied by the caller). */
  step(world: World, state: RealisationState, slot: number, goal: number, peak: number, accel: number, dt: number, p: RealisationParams): void {
    const io = this.io;
    io[GOAL] = goal; io[PEAK] = peak; io[ACCEL] = accel; io[DT] = dt;
    this.stepFromIo(world, state, slot, p);
  }

  /** `step` on `io[4..7]`, signed yaw change in `io[8]`. */
  stepFromIo(world: World, state: RealisationState, slot: number, p: RealisationParams): void {
    const io = this.io;
    const x0 = world.torsoYaw[slot]!;
    const pio = this.profile.io;
    pio[0] = x0; pio[1] = 0; pio[2] = state.torsoVel[slot]!; pio[3] = 0;
    pio[4] = io[GOAL]!; pio[5] = 0; pio[6] = io[PEAK]!; pio[7] = io[ACCEL]!; pio[8] = io[DT]!;
    this.profile.run();
    let x = pio[9]!;
    if (x > p.torsoYawRange) x = p.torsoYawRange;
    else if (x < -p.torsoYawRange) x = -p.torsoYawRange;
    world.torsoYaw[slot] = x;
    state.torsoVel[slot] = pio[11]!;
    io[DELTA] = x - x0;
  }
}
