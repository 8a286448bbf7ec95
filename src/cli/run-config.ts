import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { formatBytes, MAX_CONFIG_BYTES } from '../io/file-limits';
import type { SimConfig } from '../sim/config/config-schema';
import { defaultConfig, mergeConfig } from '../sim/config/defaults';
import { validateConfig } from '../sim/config/validate-config';
import { calibratedPreset } from '../report/calibrated-defaults';
import { UsageError } from './cli-args';
import { sceneNames } from '../sim/scene/scene-registry';
import nonePreset from '../../data/presets/none.json';
import paperPreset from '../../data/presets/paper.json';
import randomPreset from '../../data/presets/random.json';

/** Named starting points of a run: the calibrated defaults (default), the plain defaults, the paper's numbers, the two baselines. */
export const PRESETS = ['calibrated', 'defaults', 'paper', 'none', 'random'] as const;
export type PresetName = (typeof PRESETS)[number];
/** Names a preset written by `calibrate --observed` may not take. */
export const BUILT_IN_PRESETS: readonly string[] = PRESETS;

function withoutComments(v: unknown): unknown {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return v;
  const out: Record<string, unknown> = {};
  for (const [k, x] of Object.entries(v as Record<string, unknown>)) if (k !== '$comment') out[k] = withoutComments(x);
  return out;
}

const PRESET_DIR = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'data', 'presets');

/**
 * The presets `npm run calibrate --observed FILE` wrote (data/presets/<name>.json with a `config`
 * and the observations they were fitted to), by name, in name order.
 */
export function observedPresetNames(dir = PRESET_DIR): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir)
    .filter((f) => f.endsWith('.json'))
    .map((f) => f.slice(0, -5))
    .filter((n) => !BUILT_IN_PRESETS.includes(n))
    .filter((n) => {
      try {
        const j = JSON.parse(readFileSync(join(dir, `${n}.json`), 'utf8')) as Record<string, unknown>;
        return j.observed !== undefined && j.config !== null && typeof j.config === 'object';
      } catch {
        return false;
      }
    })
    .sort();
}

/** Every preset a run can start from: the built-in ones, then those calibrated to other observations. */
export function presetNames(): string[] {
  return [...PRESETS, ...observedPresetNames()];
}

/** The partial configuration of a preset (a built-in one, or one calibrated to other observations: over the calibrated defaults). */
export function presetPatch(name: string): unknown {
  if (!(PRESETS as readonly string[]).includes(name)) {
    const file = JSON.parse(readFileSync(join(PRESET_DIR, `${name}.json`), 'utf8')) as { config: unknown };
    return mergeConfig(calibratedPreset(), withoutComments(file.config));
  }
  switch (name as PresetName) {
    case 'calibrated': return calibratedPreset();
    case 'defaults': return {};
    case 'paper': return withoutComments(paperPreset);
    case 'none': return mergeConfig(calibratedPreset(), withoutComments(nonePreset));
    case 'random': return mergeConfig(calibratedPreset(), withoutComments(randomPreset));
  }
}

/**
 * Reads a configuration file (a full configuration or a partial one overlaid on the defaults);
 * throws UsageError for an unreadable file or malformed JSON.
 */
export function readConfigFile(path: string): unknown {
  let text: string;
  try {
    // Refuse a huge file by its size before reading it (the panel's import limit).
    const size = statSync(path).size;
    if (size > MAX_CONFIG_BYTES) throw new UsageError(`--config ${path} is ${formatBytes(size)}; expected at most ${formatBytes(MAX_CONFIG_BYTES)} (a configuration is a few kB)`);
    text = readFileSync(path, 'utf8');
  } catch (e) {
    if (e instanceof UsageError) throw e;
    throw new UsageError(`--config ${path}: cannot read the file (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  try {
    const v: unknown = JSON.parse(text);
    if (v === null || typeof v !== 'object' || Array.isArray(v)) throw new UsageError(`--config ${path}: expected a JSON object (a configuration), got ${Array.isArray(v) ? 'an array' : JSON.stringify(v)}`);
    return withoutComments(v);
  } catch (e) {
    if (e instanceof UsageError) throw e;
    throw new UsageError(`--config ${path}: malformed JSON (${(e as Error).message})`);
  }
}

export interface RunConfigInput {
  scene: string;
  preset?: string;
  configFile?: string;
  seed?: number;
  subjects?: number;
}

/**
 * The configuration of a headless run: the defaults, then the preset (calibrated by default),
 * then the --config file, then the flags (scene, seed, subjects). Throws UsageError listing every
 * invalid field of the result with its path, value and what was expected.
 */
export function buildRunConfig(input: RunConfigInput): SimConfig {
  let cfg: unknown = mergeConfig(defaultConfig(), presetPatch(input.preset ?? 'calibrated'));
  if (input.configFile !== undefined) {
    const file = readConfigFile(input.configFile);
    // A scene named in the file must exist, even though --scenario then picks the scene to run.
    const named = file !== null && typeof file === 'object' ? (file as Record<string, unknown>).scene : undefined;
    if (named !== undefined && !(typeof named === 'string' && sceneNames().includes(named))) {
      throw new UsageError(`--config ${input.configFile}: scene: got ${JSON.stringify(named)}; expected one of ${sceneNames().join(', ')}`);
    }
    cfg = mergeConfig(cfg, file);
  }
  const flags: Record<string, unknown> = { scene: input.scene };
  if (input.seed !== undefined) flags.seed = input.seed;
  if (input.subjects !== undefined) flags.crowd = { subjects: input.subjects };
  cfg = mergeConfig(cfg, flags);
  const r = validateConfig(cfg);
  if (!r.ok) {
    const where = input.configFile !== undefined ? `--config ${input.configFile}` : 'configuration';
    throw new UsageError(`${where}: invalid configuration:\n${r.issues.map((i) => `  - ${i.message}`).join('\n')}`);
  }
  return r.value;
}
