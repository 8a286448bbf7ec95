import { clamp as clampImported } from '../../src/sim/math/det-math';
import type { World } from '../../src/sim/world/world';
import type { AngularProfile } from './angular-profile';
import type { RealisationParams } from './realisation-params';
import type { RealisationState } from './realisation-state';

/** Imported binding copied into a local once (it can be an accessor call in the hot loop under tsx). */
const clamp = clampImported;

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
 */
export class EyeController {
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
    const pr = this.profile;
    pr.step(gy0, gp0, state.gazeVelYaw[slot]!, state.gazeVelPitch[slot]!, desiredYaw, desiredPitch, budget, accel, dt);
    const gp = pr.y < pitchCap ? pr.y : pitchCap;
    const ey = clamp(pr.x - t1 - hy1, -p.eyeYawRange, p.eyeYawRange);
    const ep = clamp(gp - hp1, -p.eyeDown, p.eyeUp);
    world.eyeYaw[slot] = ey;
    world.eyePitch[slot] = ep;
    // Actual line-of-sight velocity (after the range clamp), so the profile does not wind up.
    state.gazeVelYaw[slot] = (t1 + hy1 + ey - gy0) / dt;
    state.gazeVelPitch[slot] = (hp1 + ep - gp0) / dt;
  }
}
