import { datan2, wrapAngle } from '../math/det-math';
import { GazeMode, type World } from '../world/world';

/**
 * The desired gaze direction of a person: the direction from its eyes (position at eye height
 * `lookH`) to the world point the behaviour aims at (`gazePoint{X,Y,H}`), as a yaw relative to
 * the body facing (radians, positive to the left) and a pitch (radians, positive up).
 *
 * - `none` looks straight ahead along the body facing, level.
 * - Every idle mode except `random` is kept at or below level (pitch <= 0): the paper's subjects
 *   "almost never look up, up-left or up-right" (Study 2). A point above eye height (a lamp top,
 *   a bus roof) is looked at level, in its direction. Only the `random` baseline may look up.
 * - The yaw is unwrapped near `nearYaw` (the current realised gaze yaw relative to the body), so
 *   that a target straight behind does not flip between +180 and -180 degrees from step to step.
 *
 * Reused for every person: results in fields, no allocation.
 */
export class GazeDirection {
  /** Desired gaze yaw relative to the body, radians (may exceed PI after unwrapping). */
  yaw = 0;
  /** Desired gaze pitch, radians, positive up. */
  pitch = 0;

  /** Computes the desired direction of person `slot`; `nearYaw` is its current gaze yaw relative to the body. */
  compute(world: World, slot: number, nearYaw: number): void {
    const mode = world.gazeMode[slot]!;
    if (mode === GazeMode.none) {
      this.yaw = 0;
      this.pitch = 0;
      return;
    }
    const dx = world.gazePointX[slot]! - world.posX[slot]!;
    const dy = world.gazePointY[slot]! - world.posY[slot]!;
    const dh = world.gazePointH[slot]! - world.lookH[slot]!;
    const horiz = Math.sqrt(dx * dx + dy * dy);
    let yaw = 0;
    if (horiz > 1e-9) {
      yaw = wrapAngle(datan2(dy, dx) - world.bodyYaw[slot]!);
      yaw = nearYaw + wrapAngle(yaw - nearYaw);
    }
    let pitch = horiz > 1e-9 || dh !== 0 ? datan2(dh, horiz) : 0;
    if (mode !== GazeMode.random && pitch > 0) pitch = 0;
    this.yaw = yaw;
    this.pitch = pitch;
  }
}
