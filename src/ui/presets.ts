import paperJson from '../../data/presets/paper.json';
import noneJson from '../../data/presets/none.json';
import randomJson from '../../data/presets/random.json';
import type { SimConfig } from '../sim/config/config-schema';
import { mergeConfig } from '../sim/config/defaults';
import { stripAnnotations } from '../io/config-diff';
import { isPlainObject } from '../io/config-path';

/** The presets the panel offers. */
export type PresetName = 'paper' | 'calibrated' | 'none' | 'random';

export const PRESET_LABELS: Record<PresetName, string> = {
  paper: "Paper's numbers",
  calibrated: 'Calibrated',
  none: 'No gaze',
  random: 'Random gaze',
};

/** Run settings a preset never changes: which scene, seed, step, crowd and trace settings. */
export const RUN_KEYS = ['scene', 'seed', 'stepHz', 'crowd', 'trace'] as const;

const TOP_KEYS = new Set(['version', 'seed', 'scene', 'behaviour', 'stepHz', 'perception', 'waiting', 'walking', 'memory', 'watchfulness', 'profiles', 'realisation', 'directions', 'randomGaze', 'crowd', 'trace']);

/**
 * The configuration patch of a calibration file (data/calibrated/<scene>.json, written by
 * `npm run calibrate`): its `config` (or `patch`) object when present, else its keys that are
 * configuration keys (metadata such as the fit's distance and the command are left out).
 */
export function calibratedPatch(file: unknown): Record<string, unknown> | null {
  if (!isPlainObject(file)) return null;
  for (const k of ['config', 'patch', 'inputs']) if (isPlainObject(file[k])) return stripAnnotations(file[k]) as Record<string, unknown>;
  const out: Record<string, unknown> = {};
  for (const k of Object.keys(file)) if (TOP_KEYS.has(k) && k !== 'version') out[k] = file[k];
  return Object.keys(out).length > 0 ? (stripAnnotations(out) as Record<string, unknown>) : null;
}

const CALIBRATED_FILES = import.meta.glob('../../data/calibrated/*.json', { eager: true, import: 'default' }) as Record<string, unknown>;

/** Calibration patches by scene name. */
export function calibratedPatches(files: Record<string, unknown> = CALIBRATED_FILES): Record<string, Record<string, unknown>> {
  const out: Record<string, Record<string, unknown>> = {};
  for (const [file, content] of Object.entries(files)) {
    const scene = file.slice(file.lastIndexOf('/') + 1).replace(/\.json$/, '');
    const patch = calibratedPatch(content);
    if (patch) out[scene] = patch;
  }
  return out;
}

const PRESET_FILES = import.meta.glob('../../data/presets/*.json', { eager: true, import: 'default' }) as Record<string, unknown>;

/** A preset `npm run calibrate --observed` wrote: calibrated to other observations for one scene. */
export interface ObservedPreset {
  name: string;
  scenario: string;
  /** The observations' label, for the button's tooltip. */
  label: string;
  patch: Record<string, unknown>;
}

/** The presets calibrated to other observations among data/presets/*.json (those with an `observed` and a `config`), by name. */
export function observedPresets(files: Record<string, unknown> = PRESET_FILES): ObservedPreset[] {
  const out: ObservedPreset[] = [];
  for (const [file, content] of Object.entries(files)) {
    if (!isPlainObject(content) || !isPlainObject(content.observed) || !isPlainObject(content.config)) continue;
    const name = file.slice(file.lastIndexOf('/') + 1).replace(/\.json$/, '');
    out.push({ name, scenario: String(content.scenario ?? ''), label: String(content.observed.label ?? name), patch: stripAnnotations(content.config) as Record<string, unknown> });
  }
  return out.sort((a, b) => a.name.localeCompare(b.name));
}

/** The patch of a preset for a scene, or null when there is none (no calibration for the scene yet). The calibrated preset holds every scene's calibration, the given scene's winning. */
export function presetPatch(name: PresetName | string, scene: string, calibrated = calibratedPatches(), observed = observedPresets()): Record<string, unknown> | null {
  const extra = observed.find((p) => p.name === name);
  // A preset calibrated to other observations: over every scene's calibration, as `npm run sim --preset` does.
  if (extra) {
    let base: Record<string, unknown> = {};
    for (const n of Object.keys(calibrated).sort((a, b) => (a === extra.scenario ? 1 : b === extra.scenario ? -1 : a.localeCompare(b)))) base = mergeConfig(base, calibrated[n]);
    return { ...mergeConfig(base, extra.patch), behaviour: 'model' };
  }
  switch (name as PresetName) {
    case 'paper':
      return stripAnnotations(paperJson) as Record<string, unknown>;
    case 'none':
      return stripAnnotations(noneJson) as Record<string, unknown>;
    case 'random':
      return stripAnnotations(randomJson) as Record<string, unknown>;
    case 'calibrated': {
      // The scene's own calibration first, the other scenes' after (they touch disjoint sections: walking, waiting).
      const names = Object.keys(calibrated).sort((a, b) => (a === scene ? -1 : b === scene ? 1 : a.localeCompare(b)));
      if (!names.includes(scene)) return null;
      let out: Record<string, unknown> = {};
      for (const n of names.reverse()) out = mergeConfig(out, calibrated[n]);
      return { ...out, behaviour: 'model' };
    }
  }
}

/**
 * A preset's candidate configuration: the defaults overlaid with the preset's patch, keeping the
 * current run settings (RUN_KEYS), so that choosing a preset changes the model, not the run.
 * Not validated here: the panel validates every candidate.
 */
export function presetCandidate(patch: Record<string, unknown>, defaults: SimConfig, current: SimConfig): unknown {
  const merged = mergeConfig(defaults, patch) as unknown as Record<string, unknown>;
  for (const k of RUN_KEYS) merged[k] = JSON.parse(JSON.stringify(current[k])) as unknown;
  return merged;
}
