import type { Simulation } from '../sim/simulation';
import type { Trace } from './trace-format';
import { TraceRecorder, type TraceRecorderOptions } from './trace-recorder';

/**
 * Runs `sim` for `seconds` simulated seconds (whole steps), sampling the trace after every step,
 * then finishes the run (open gazes end with cause run-end) and returns the trace. `onProgress`
 * gets the fraction done (0..1) about a hundred times in the run.
 */
export function runAndRecord(sim: Simulation, seconds: number, onProgress?: (fraction: number) => void): Trace {
  const rec = new TraceRecorder(sim);
  runSteps(sim, rec, seconds, onProgress);
  sim.finish();
  const t = rec.toTrace();
  rec.dispose();
  return t;
}

/** Like runAndRecord but streams the trace as NDJSON to `sink` (memory stays flat on long runs). */
export function runAndStream(sim: Simulation, seconds: number, sink: (chunk: string) => void, onProgress?: (fraction: number) => void, options: Omit<TraceRecorderOptions, 'sink'> = {}): void {
  const rec = new TraceRecorder(sim, { ...options, sink });
  runSteps(sim, rec, seconds, onProgress);
  sim.finish();
  rec.end();
}

function runSteps(sim: Simulation, rec: TraceRecorder, seconds: number, onProgress?: (fraction: number) => void): void {
  const steps = Math.round(seconds * sim.config.stepHz);
  const every = Math.max(1, Math.floor(steps / 100));
  for (let i = 1; i <= steps; i++) {
    sim.step();
    rec.sample();
    if (onProgress && (i % every === 0 || i === steps)) onProgress(i / steps);
  }
}
