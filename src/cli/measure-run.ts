import type { ObservedTables } from '../observe/observed-tables';
import { observationRefs } from '../report/paper-tables';
import type { SimConfig } from '../sim/config/config-schema';
import { getScene } from '../sim/scene/scene-registry';
import { Simulation } from '../sim/simulation';
import { computeStudy1 } from '../report/study1-report';
import { computeTable1, type Table1Result } from '../report/table1-report';
import { computeTable2, type Table2Result } from '../report/table2-report';
import { TraceRecorder } from '../trace/trace-recorder';
import { computeStreetSources, type StreetSources } from '../report/street-sources';

/** What one measured run gives the calibration: the two tables and whether Study 1's observations hold. */
export interface RunMeasure {
  seed: number;
  table2: Table2Result;
  table1: Table1Result;
  study1Holds: boolean | null;
  sources: StreetSources;
}

/**
 * Runs one configuration headless for `seconds` (tracks off: only events are needed) and
 * measures the tables from its trace, exactly as `npm run report` would, against the paper's
 * observations or `observed` for its situation. `onProgress` gets 0..1.
 */
export function measureRun(cfg: SimConfig, seconds: number, onProgress?: (f: number) => void, observed?: ObservedTables | null): RunMeasure {
  const c: SimConfig = { ...cfg, trace: { ...cfg.trace, tracks: false } };
  const sim = new Simulation(c, getScene(c.scene));
  const rec = new TraceRecorder(sim);
  const steps = Math.round(seconds * c.stepHz);
  const every = Math.max(1, Math.floor(steps / 50));
  for (let i = 1; i <= steps; i++) {
    sim.step();
    if (onProgress && i % every === 0) onProgress(i / steps);
  }
  sim.finish();
  const trace = rec.toTrace();
  rec.dispose();
  const refs = observationRefs(observed);
  return { seed: c.seed, table2: computeTable2(trace, refs.walking), table1: computeTable1(trace, undefined, refs.waiting), study1Holds: computeStudy1(trace).holds, sources: computeStreetSources(trace) };
}
