import type { Simulation } from '../sim/simulation';
import { TraceRecorder } from '../trace/trace-recorder';
import type { Trace } from '../trace/trace-format';

/** Above this many subjects the browser does not record by default (memory grows with subjects x time). */
export const DEFAULT_TRACE_SUBJECT_LIMIT = 400;

/**
 * The app's small bridge to the trace recorder (src/trace): records the current run in memory,
 * samples after each step, and exports the trace so far. Kept through a crash of the simulation
 * loop so the run up to the last good step can still be exported. Recording is off for very large
 * crowds unless asked for (`force`), because a browser tab holds the whole trace in memory.
 */
export class TraceAdapter {
  private recorder: TraceRecorder | null = null;
  /** Why recording is off, or null when it is on. */
  offReason: string | null = null;

  /** Starts recording `sim` (a fresh run); any previous recorder is dropped. */
  attach(sim: Simulation, subjects: number, force = false, enabled = true): void {
    this.detach();
    if (!enabled) {
      this.offReason = 'trace recording off (?trace=off)';
      return;
    }
    if (!force && subjects > DEFAULT_TRACE_SUBJECT_LIMIT) {
      this.offReason = `trace recording off for ${subjects} subjects (over ${DEFAULT_TRACE_SUBJECT_LIMIT}; add ?trace=on to force)`;
      return;
    }
    this.offReason = null;
    this.recorder = new TraceRecorder(sim);
  }

  get recording(): boolean {
    return this.recorder !== null;
  }

  /** Call after every simulation step. */
  afterStep(): void {
    this.recorder?.sample();
  }

  /** The trace so far (open gazes included with endCause null), or null when not recording. */
  exportTrace(): Trace | null {
    return this.recorder ? this.recorder.toTrace() : null;
  }

  detach(): void {
    this.recorder?.dispose();
    this.recorder = null;
  }
}
