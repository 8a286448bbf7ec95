import type { World } from '../world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

// Layout of EyeController.io.
const DES_YAW = 0, DES_PITCH = 1, D_TORSO = 2, D_HEAD_YAW = 3, D_HEAD_PITCH = 4, PEAK = 5, ACCEL = 6, DT = 7, CAP = 8;

/**
 * The eyes (yaw and pitch relative to the head, radians). They move first: the line of sight
 * (torso + head + eyes, relative to the body) goes straight to the desired direction at saccadic
 * speed, while the eyes stay within their range (+-35 yaw, 20 up, 25 down degrees by default).
 * As the head and torso then turn, the eyes counter-rotate to hold the target (like the
 * vestibulo-ocular reflex), so for a large shift the eyes arrive first and the head settles later.
 * A moving target is pursued the same way within the speed bound.
 *
 * Speed bound: the eyes-in-head speed never exceeds `peak` (scaled by the speed class). The line
 * of sight is given the budget `peak - |head + torso speed this step|`, so that even with the
 * counter-rotation the eyes' own displacement stays within `peak * dt`.
 *
 * Hot path: `stepFromIo` takes its doubles from the preallocated `io` array (no boxed numbers per
 * call); `step` is the same computation with plain arguments. RealisationSystem inlines this
 * step (same operations) in its per-person loop; the tests hold the two bit-identical.
 */
export class EyeController {
  /**
   * stepFromIo in: [0] desired gaze yaw rel. body, [1] desired pitch (rad), [2] torso and [3, 4]
   * head (yaw, pitch) displacement this step (rad), [5] peak (rad/s), [6] accel (rad/s^2),
   * [7] dt (s), [8] highest line-of-sight pitch allowed (rad, may be Infinity).
   */
  readonly io = new Float64Array(9);

  constructor(private readonly profile: AngularProfile) {}

  /**
   * Moves the eyes of `slot` one step toward the desired gaze (yaw rel. body, pitch), after the
   * torso turned by `dTorso` and the head by (`dHeadYaw`, `dHeadPitch`) in this step.
   * `pitchCap` is the highest line-of-sight pitch allowed this step.
   */
  step(
    world: World, state: RealisationState, slot: number,
    desiredYaw: number, desiredPitch: number,
    dTorso: number, dHeadYaw: number, dHeadPitch: number,
    peak: number, accel: number, dt: number, p: RealisationParams, pitchCap: number,
  ): void {
    const io = this.io;
    io[DES_YAW] = desiredYaw; io[DES_PITCH] = desiredPitch;
    io[D_TORSO] = dTorso; io[D_HEAD_YAW] = dHeadYaw; io[D_HEAD_PITCH] = dHeadPitch;
    io[PEAK] = peak; io[ACCEL] = accel; io[DT] = dt; io[CAP] = pitchCap;
    this.stepFromIo(world, state, slot, p);
  }

  /** `step` on `io[0..8]`. */
  stepFromIo(world: World, state: RealisationState, slot: number, p: RealisationParams): void {
    const io = this.io;
    const dTorso = io[D_TORSO]!;
    const dHeadYaw = io[D_HEAD_YAW]!;
    const dHeadPitch = io[D_HEAD_PITCH]!;
    const peak = io[PEAK]!;
    const dt = io[DT]!;
    const t1 = world.torsoYaw[slot]!;
    const hy1 = world.headYaw[slot]!;
    const hp1 = world.headPitch[slot]!;
    const ey0 = world.eyeYaw[slot]!;
    const ep0 = world.eyePitch[slot]!;
    // Line of sight at the start of the step, relative to the body.
    const gy0 = t1 - dTorso + (hy1 - dHeadYaw) + ey0;
    const gp0 = hp1 - dHeadPitch + ep0;
    const cy = dTorso + dHeadYaw;
    const carried = Math.sqrt(cy * cy + dHeadPitch * dHeadPitch) / dt;
    const budget = peak > carried ? peak - carried : 0;
    const pio = this.profile.io;
    pio[0] = gy0; pio[1] = gp0; pio[2] = state.gazeVelYaw[slot]!; pio[3] = state.gazeVelPitch[slot]!;
    pio[4] = io[DES_YAW]!; pio[5] = io[DES_PITCH]!; pio[6] = budget; pio[7] = io[ACCEL]!; pio[8] = dt;
    this.profile.run();
    const pitchCap = io[CAP]!;
    const py = pio[10]!;
    const gp = py < pitchCap ? py : pitchCap;
    const yr = p.eyeYawRange;
    const vy = pio[9]! - t1 - hy1;
    const ey = vy < -yr ? -yr : vy > yr ? yr : vy;
    const down = -p.eyeDown;
    const up = p.eyeUp;
    const vp = gp - hp1;
    const ep = vp < down ? down : vp > up ? up : vp;
    world.eyeYaw[slot] = ey;
    world.eyePitch[slot] = ep;
    // Actual line-of-sight velocity (after the range clamp), so the profile does not wind up.
    state.gazeVelYaw[slot] = (t1 + hy1 + ey - gy0) / dt;
    state.gazeVelPitch[slot] = (hp1 + ep - gp0) / dt;
  }
}
