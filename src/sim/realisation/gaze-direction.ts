import { DEG, datan2, TWO_PI, wrapAngle } from '../math/det-math';
import { GazeMode, type World } from '../world/world';

// Imported bindings copied into locals once (they can be accessor calls in the hot loop under tsx).
const atan2 = datan2;
const wrap = wrapAngle;
const MODE_NONE = GazeMode.none;
const TAU = TWO_PI;
const MODE_RANDOM = GazeMode.random;

/** Beyond this yaw from the body facing (150 degrees) a target counts as behind. */
export const BEHIND_YAW = 150 * DEG;
const BEHIND = BEHIND_YAW;

/**
 * The desired gaze direction of a person: the direction from its eyes (position at eye height
 * `lookH`) to the world point the behaviour aims at (`gazePoint{X,Y,H}`), as a yaw relative to
 * the body facing (radians, positive to the left) and a pitch (radians, positive up).
 *
 * - `none` looks straight ahead along the body facing, level.
 * - Every idle mode except `random` is kept at or below level (pitch <= 0): the paper's subjects
 *   "almost never look up, up-left or up-right" (Study 2). A point above eye height (a lamp top,
 *   a bus roof) is looked at level, in its direction. Only the `random` baseline may look up.
 * - A target nearly behind (beyond +-150 degrees) is taken on the side nearer to `nearYaw` (the
 *   current realised gaze yaw relative to the body, radians), so that it does not flip between
 *   +180 and -180 degrees from step to step; the yaw may then exceed PI (out of reach anyway).
 *
 * Reused for every person: inputs and results in the preallocated `io` array, no allocation.
 * RealisationSystem inlines this computation (same operations) in its per-person loop; this class
 * is its readable definition, used by the reference loop in the tests.
 */
export class GazeDirection {
  /** In: [0] current gaze yaw rel. body (rad). Out: [1] desired yaw rel. body, [2] desired pitch (rad). */
  readonly io = new Float64Array(3);

  /** Desired gaze yaw relative to the body, radians (may exceed PI after unwrapping). */
  get yaw(): number { return this.io[1]!; }
  /** Desired gaze pitch, radians, positive up. */
  get pitch(): number { return this.io[2]!; }

  /** Computes the desired direction of person `slot`; `nearYaw` is its current gaze yaw relative to the body. */
  compute(world: World, slot: number, nearYaw: number): void {
    this.io[0] = nearYaw;
    this.computeFromIo(world, slot);
  }

  /** `compute` with `nearYaw` in `io[0]`, results in `io[1..2]` (no double passed through the call). */
  computeFromIo(world: World, slot: number): void {
    const io = this.io;
    const mode = world.gazeMode[slot]!;
    if (mode === MODE_NONE) {
      io[1] = 0;
      io[2] = 0;
      return;
    }
    const dx = world.gazePointX[slot]! - world.posX[slot]!;
    const dy = world.gazePointY[slot]! - world.posY[slot]!;
    const dh = world.gazePointH[slot]! - world.lookH[slot]!;
    const horiz = Math.sqrt(dx * dx + dy * dy);
    let yaw = 0;
    if (horiz > 1e-9) {
      yaw = wrap(atan2(dy, dx) - world.bodyYaw[slot]!);
      if (yaw > BEHIND || yaw < -BEHIND) {
        // Nearly behind: keep turning on the side the gaze is on rather than flipping across.
        const nearYaw = io[0]!;
        const alt = yaw > 0 ? yaw - TAU : yaw + TAU;
        const dAlt = alt - nearYaw;
        const dYaw = yaw - nearYaw;
        if (dAlt * dAlt < dYaw * dYaw) yaw = alt;
      }
    }
    let pitch = horiz > 1e-9 || dh !== 0 ? atan2(dh, horiz) : 0;
    if (mode !== MODE_RANDOM && pitch > 0) pitch = 0;
    io[1] = yaw;
    io[2] = pitch;
  }
}
