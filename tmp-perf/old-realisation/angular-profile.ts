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
 * A single instance is reused for every person (results in fields, no allocation per call).
 */
export class AngularProfile {
  /** New yaw, radians. */
  x = 0;
  /** New pitch, radians. */
  y = 0;
  /** New velocity, radians per second (the step's actual displacement divided by dt). */
  vx = 0;
  vy = 0;
  /** Length of this step's displacement, radians. */
  moved = 0;

  /**
   * Moves (x, y) with velocity (vx, vy) toward (gx, gy) for dt seconds with speed at most
   * `peak` (rad/s) and speed change at most `accel * dt` (rad/s^2 * s); writes the fields.
   */
  step(x: number, y: number, vx: number, vy: number, gx: number, gy: number, peak: number, accel: number, dt: number): void {
    const ex = gx - x;
    const ey = gy - y;
    const d = Math.sqrt(ex * ex + ey * ey);
    if (d <= 1e-12 || peak <= 0) {
      this.x = d <= 1e-12 ? gx : x;
      this.y = d <= 1e-12 ? gy : y;
      this.vx = 0;
      this.vy = 0;
      this.moved = d <= 1e-12 ? d : 0;
      return;
    }
    const ux = ex / d;
    const uy = ey / d;
    // Speed carried over along the new direction (never negative: no backwards drift).
    const along = vx * ux + vy * uy;
    let s = along > 0 ? along : 0;
    s += accel * dt;
    const brake = Math.sqrt(2 * accel * d);
    if (s > brake) s = brake;
    if (s > peak) s = peak;
    const len = s * dt;
    if (len >= d) {
      // Arrives within this step: land on the goal (displacement d <= peak * dt).
      this.x = gx;
      this.y = gy;
      this.vx = ex / dt;
      this.vy = ey / dt;
      this.moved = d;
      return;
    }
    this.x = x + ux * len;
    this.y = y + uy * len;
    this.vx = ux * s;
    this.vy = uy * s;
    this.moved = len;
  }
}
