// Layout of AngularProfile.io (inputs, then outputs). Plain local numbers: no module-binding loads in the hot path.
const X = 0, Y = 1, VX = 2, VY = 3, GX = 4, GY = 5, PEAK = 6, ACCEL = 7, DT = 8;
const OX = 9, OY = 10, OVX = 11, OVY = 12, OMOVED = 13;

/**
 * One step of a speed- and acceleration-limited movement of a 2-D angle (yaw, pitch in radians,
 * treated as a flat plane, so "angular speed" is sqrt(dyaw^2 + dpitch^2) / dt) toward a goal.
 *
 * The position always moves along the straight line to the current goal, so it never overshoots
 * and every new position is a convex combination of the old position and the goal: if both lie
 * inside a range (a box, or "pitch <= 0"), so does the result. The speed along that line rises by
 * at most `accel * dt` per step, follows the braking curve sqrt(2 * accel * distance) near the
 * goal (bell-like velocity profile), and never exceeds `peak`: the displacement in one step is at
 * most `peak * dt`, a hard bound. Moving goals are pursued: the velocity component along the new
 * direction is carried over from step to step.
 *
 * A single instance is reused for every person. The hot path (`run`) takes its inputs from and
 * writes its results to the preallocated `io` array, so no double is passed or returned through
 * a call (which would box it on the heap when the call is not inlined): nothing is allocated.
 */
export class AngularProfile {
  /**
   * In: [0] yaw x, [1] pitch y (rad), [2] vx, [3] vy (rad/s), [4] goal yaw, [5] goal pitch (rad),
   * [6] peak (rad/s), [7] accel (rad/s^2), [8] dt (s). Out: [9] new x, [10] new y, [11] new vx,
   * [12] new vy (rad/s, this step's displacement / dt), [13] length of the displacement (rad).
   */
  readonly io = new Float64Array(14);

  /** New yaw, radians (last result). */
  get x(): number { return this.io[OX]!; }
  /** New pitch, radians. */
  get y(): number { return this.io[OY]!; }
  /** New velocity, radians per second (the step's actual displacement divided by dt). */
  get vx(): number { return this.io[OVX]!; }
  get vy(): number { return this.io[OVY]!; }
  /** Length of this step's displacement, radians. */
  get moved(): number { return this.io[OMOVED]!; }

  /**
   * Moves (x, y) with velocity (vx, vy) toward (gx, gy) for dt seconds with speed at most
   * `peak` (rad/s) and speed change at most `accel * dt` (rad/s^2 * s); results in x, y, vx, vy, moved.
   * Convenience form of `run` (fills `io`).
   */
  step(x: number, y: number, vx: number, vy: number, gx: number, gy: number, peak: number, accel: number, dt: number): void {
    const io = this.io;
    io[X] = x; io[Y] = y; io[VX] = vx; io[VY] = vy; io[GX] = gx; io[GY] = gy;
    io[PEAK] = peak; io[ACCEL] = accel; io[DT] = dt;
    this.run();
  }

  /** The step on the inputs in `io[0..8]`, results in `io[9..13]` (see `io`). */
  run(): void {
    const io = this.io;
    const x = io[X]!;
    const y = io[Y]!;
    const gx = io[GX]!;
    const gy = io[GY]!;
    const peak = io[PEAK]!;
    const ex = gx - x;
    const ey = gy - y;
    const d = Math.sqrt(ex * ex + ey * ey);
    if (d <= 1e-12 || peak <= 0) {
      io[OX] = d <= 1e-12 ? gx : x;
      io[OY] = d <= 1e-12 ? gy : y;
      io[OVX] = 0;
      io[OVY] = 0;
      io[OMOVED] = d <= 1e-12 ? d : 0;
      return;
    }
    const accel = io[ACCEL]!;
    const dt = io[DT]!;
    const ux = ex / d;
    const uy = ey / d;
    // Speed carried over along the new direction (never negative: no backwards drift).
    const along = io[VX]! * ux + io[VY]! * uy;
    let s = along > 0 ? along : 0;
    s += accel * dt;
    const brake = Math.sqrt(2 * accel * d);
    if (s > brake) s = brake;
    if (s > peak) s = peak;
    const len = s * dt;
    if (len >= d) {
      // Arrives within this step: land on the goal (displacement d <= peak * dt).
      io[OX] = gx;
      io[OY] = gy;
      io[OVX] = ex / dt;
      io[OVY] = ey / dt;
      io[OMOVED] = d;
      return;
    }
    io[OX] = x + ux * len;
    io[OY] = y + uy * len;
    io[OVX] = ux * s;
    io[OVY] = uy * s;
    io[OMOVED] = len;
  }
}
