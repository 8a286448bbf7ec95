import busstopJson from '../../data/calibrated/busstop.json';
import streetJson from '../../data/calibrated/street.json';
import { cloneJson, configWith, mergeConfig } from '../sim/config/defaults';
import type { SimConfig } from '../sim/config/config-schema';

/** What `npm run calibrate` writes to data/calibrated/<scenario>.json. */
export interface CalibratedFile {
  $comment?: string;
  scenario: string;
  /** The command line that produced the file (null until calibrated). */
  command: string | null;
  /** The fit: distance of the calibrated outcome to the paper's table, and how it was measured. */
  fit: unknown;
  /** Partial configuration overlaid on data/defaults.json. */
  config: Record<string, unknown>;
}

const FILES: Record<string, CalibratedFile> = {
  street: streetJson as CalibratedFile,
  busstop: busstopJson as CalibratedFile,
};

/**
 * The calibrated partial configuration of a scene (the walking inputs for `street`, the waiting
 * inputs for `busstop`), to overlay on data/defaults.json: `configWith(calibratedDefaults(scene))`.
 * An empty object for a scene without calibration.
 */
export function calibratedDefaults(scene: string): Record<string, unknown> {
  const f = Object.prototype.hasOwnProperty.call(FILES, scene) ? FILES[scene] : undefined;
  return f ? cloneJson(f.config) : {};
}

/** Both scenes' calibrated values together (they touch disjoint sections: walking and waiting). */
export function calibratedPreset(): Record<string, unknown> {
  let out: Record<string, unknown> = {};
  for (const name of Object.keys(FILES).sort()) out = mergeConfig(out, FILES[name]!.config);
  return out;
}

/** The full configuration for a scene with its calibrated defaults applied (validated). */
export function calibratedConfig(scene: string): SimConfig {
  return configWith(mergeConfig(calibratedPreset(), { scene }));
}

/** The calibration file of a scene as written (for reports: fit distance and command). */
export function calibrationInfo(scene: string): CalibratedFile | null {
  const f = Object.prototype.hasOwnProperty.call(FILES, scene) ? FILES[scene] : undefined;
  return f ? cloneJson(f) : null;
}
