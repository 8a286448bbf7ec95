/** Limits of the browser's fixed-step loop. */
export interface FixedStepLimits {
  /** Fixed simulation step, seconds (1 / stepHz). */
  dtS: number;
  /** Longest wall-clock frame counted, seconds: a hidden tab or a long frame never adds more (no jump). */
  maxFrameS: number;
  /** Most simulation steps run in one frame. */
  maxStepsPerFrame: number;
  /** Wall-clock budget for stepping per frame, milliseconds: beyond it the frame stops stepping. */
  budgetMs: number;
}

export const DEFAULT_LIMITS: Omit<FixedStepLimits, 'dtS'> = { maxFrameS: 0.1, maxStepsPerFrame: 8, budgetMs: 10 };

/**
 * Turns wall-clock frame times into whole fixed simulation steps. Frame time is clamped to
 * `maxFrameS` and scaled by the time scale, accumulated, and paid out in steps of `dtS`, at most
 * `maxStepsPerFrame` per frame. The caller runs the granted steps while its per-frame budget
 * (`budgetMs`) lasts (always at least one); `endFrame` then drops what could not be run, so the simulation
 * runs slower than real time instead of piling up a backlog (and `behind` says so).
 * Reads no clock itself: the app passes wall times in (testable, and src/sim stays clock-free).
 */
export class FixedStepClock {
  private accS = 0;
  /** Steps granted for the current frame. */
  private granted = 0;
  /** The last frame could not run all the steps its time asked for. */
  behind = false;
  /** Simulated seconds requested by frames (after the clamp) and actually run, for the speed ratio. */
  requestedS = 0;
  ranS = 0;

  constructor(public limits: FixedStepLimits) {}

  /** Starts a frame that lasted `wallS` seconds at time scale `scale`; returns the steps it may run. */
  beginFrame(wallS: number, scale: number): number {
    const clamped = Math.min(Math.max(0, wallS), this.limits.maxFrameS) * Math.max(0, scale);
    this.requestedS += clamped;
    this.accS += clamped;
    const due = Math.floor(this.accS / this.limits.dtS + 1e-9);
    this.granted = Math.min(due, this.limits.maxStepsPerFrame);
    return this.granted;
  }

  /** Ends the frame after `stepsRun` steps: pays them out and drops any backlog beyond one step. */
  endFrame(stepsRun: number): void {
    this.accS -= stepsRun * this.limits.dtS;
    this.ranS += stepsRun * this.limits.dtS;
    if (this.accS >= this.limits.dtS) {
      this.behind = true;
      // Drop the excess: keep only the fraction of a step, never a backlog.
      this.accS = this.accS % this.limits.dtS;
    } else {
      this.behind = false;
      if (this.accS < 0) this.accS = 0;
    }
  }

  /** Forgets accumulated time (on pause, restart, or after a single step). */
  reset(): void {
    this.accS = 0;
    this.granted = 0;
    this.behind = false;
  }

  /** Ratio of simulated time run to simulated time asked for since the last call (1 = keeping up). */
  takeSpeedRatio(): number {
    const r = this.requestedS > 0 ? this.ranS / this.requestedS : 1;
    this.requestedS = 0;
    this.ranS = 0;
    return r;
  }
}
