import type { World } from '../world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

// Layout of HeadController.io.
const GAZE_YAW = 0, GAZE_PITCH = 1, GOAL_YAW_OUT = 2, GOAL_PITCH_OUT = 3;
const GOAL_YAW = 4, GOAL_PITCH = 5, PEAK = 6, ACCEL = 7, DT = 8, CAP = 9, D_YAW = 10, D_PITCH = 11;

/**
 * The head (yaw and pitch relative to the torso, radians). It follows the eyes after a latency
 * (`head.latencyS`, applied by the system) and takes over what the eyes cannot reach, after
 * Pejsa et al. (2015): the head turns at least far enough for the target to come within the
 * eyes' range, plus the share `alignment` of the rest of the way toward facing the target
 * (0: minimum, 1: the head faces the target). Peak speed about 100 degrees/s, scaled by the
 * person's speed class; always within its range (yaw +-90, up 30, down 45 degrees by default).
 *
 * Hot path: `goalFromIo` and `stepFromIo` exchange doubles through the preallocated `io` array
 * (no boxed numbers per call); `goal` and `step` are the same computations with plain arguments.
 * RealisationSystem calls `goalFromIo` on gaze shifts and inlines the per-step goal and step
 * (same operations) in its loop; the tests hold the two bit-identical.
 */
export class HeadController {
  /**
   * goalFromIo in: [0] gaze yaw rel. torso, [1] gaze pitch (rad); out: [2] goal yaw, [3] goal pitch.
   * stepFromIo in: [4] goal yaw, [5] goal pitch (rad), [6] peak (rad/s), [7] accel (rad/s^2),
   * [8] dt (s), [9] highest pitch allowed (rad); out: [10] yaw change, [11] pitch change (rad).
   */
  readonly io = new Float64Array(12);

  constructor(private readonly profile: AngularProfile) {}

  /** Goal of the last `goal` call, radians (yaw rel. torso, pitch). */
  get goalYaw(): number { return this.io[GOAL_YAW_OUT]!; }
  get goalPitch(): number { return this.io[GOAL_PITCH_OUT]!; }
  /** Displacement of the last step, radians. */
  get deltaYaw(): number { return this.io[D_YAW]!; }
  get deltaPitch(): number { return this.io[D_PITCH]!; }

  /** Head goal for a desired gaze direction relative to the torso (yaw, pitch radians); writes goalYaw/goalPitch. */
  goal(gazeYaw: number, gazePitch: number, p: RealisationParams): void {
    this.io[GAZE_YAW] = gazeYaw;
    this.io[GAZE_PITCH] = gazePitch;
    this.goalFromIo(p);
  }

  /** `goal` on `io[0..1]`, results in `io[2..3]`. */
  goalFromIo(p: RealisationParams): void {
    const io = this.io;
    const gazeYaw = io[GAZE_YAW]!;
    const gazePitch = io[GAZE_PITCH]!;
    const a = gazeYaw < 0 ? -gazeYaw : gazeYaw;
    const minYaw = a > p.eyeYawRange ? a - p.eyeYawRange : 0;
    let hy = minYaw + p.headAlignment * (a - minYaw);
    if (hy > p.headYawRange) hy = p.headYawRange;
    io[GOAL_YAW_OUT] = gazeYaw < 0 ? -hy : hy;
    let minPitch = 0;
    if (gazePitch > p.eyeUp) minPitch = gazePitch - p.eyeUp;
    else if (gazePitch < -p.eyeDown) minPitch = gazePitch + p.eyeDown;
    const v = minPitch + p.headAlignment * (gazePitch - minPitch);
    const lo = -p.headDown;
    const hi = p.headUp;
    io[GOAL_PITCH_OUT] = v < lo ? lo : v > hi ? hi : v;
  }

  /**
   * Moves the head of `slot` one step toward (goalYaw, goalPitch) at up to `peak` rad/s.
   * `pitchCap` is the highest pitch allowed this step (level for idle modes, see the system).
   */
  step(world: World, state: RealisationState, slot: number, goalYaw: number, goalPitch: number, peak: number, accel: number, dt: number, p: RealisationParams, pitchCap: number): void {
    const io = this.io;
    io[GOAL_YAW] = goalYaw; io[GOAL_PITCH] = goalPitch; io[PEAK] = peak; io[ACCEL] = accel; io[DT] = dt; io[CAP] = pitchCap;
    this.stepFromIo(world, state, slot, p);
  }

  /** `step` on `io[4..9]`, displacement in `io[10..11]`. */
  stepFromIo(world: World, state: RealisationState, slot: number, p: RealisationParams): void {
    const io = this.io;
    const y0 = world.headYaw[slot]!;
    const p0 = world.headPitch[slot]!;
    const pio = this.profile.io;
    pio[0] = y0; pio[1] = p0; pio[2] = state.headVelYaw[slot]!; pio[3] = state.headVelPitch[slot]!;
    pio[4] = io[GOAL_YAW]!; pio[5] = io[GOAL_PITCH]!; pio[6] = io[PEAK]!; pio[7] = io[ACCEL]!; pio[8] = io[DT]!;
    this.profile.run();
    const yr = p.headYawRange;
    const px = pio[9]!;
    const y = px < -yr ? -yr : px > yr ? yr : px;
    const pitchCap = io[CAP]!;
    const up = pitchCap < p.headUp ? pitchCap : p.headUp;
    const down = -p.headDown;
    const py = pio[10]!;
    const pitch = py < down ? down : py > up ? up : py;
    world.headYaw[slot] = y;
    world.headPitch[slot] = pitch;
    state.headVelYaw[slot] = pio[11]!;
    state.headVelPitch[slot] = pio[12]!;
    io[D_YAW] = y - y0;
    io[D_PITCH] = pitch - p0;
  }
}
