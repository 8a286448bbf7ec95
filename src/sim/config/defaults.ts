import defaultsJson from '../../../data/defaults.json';
import { parseConfig } from './validate-config';
import type { SimConfig } from './config-schema';

/** Deep copy of plain JSON data. */
export function cloneJson<T>(v: T): T {
  return JSON.parse(JSON.stringify(v)) as T;
}

const DEFAULTS: SimConfig = parseConfig(defaultsJson);

/** A fresh copy of the default configuration (data/defaults.json), validated. */
export function defaultConfig(): SimConfig {
  return cloneJson(DEFAULTS);
}

type Plain = { [k: string]: unknown };
/** A partial configuration: any subset of the fields, nested. */
export type DeepPartial<T> = { [K in keyof T]?: T[K] extends object ? (T[K] extends unknown[] ? T[K] : DeepPartial<T[K]> | null) : T[K] };

function isPlain(v: unknown): v is Plain {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/** Merges `patch` into a copy of `base` (objects merged key by key, everything else replaced). */
export function mergeConfig<T>(base: T, patch: unknown): T {
  if (!isPlain(patch) || !isPlain(base)) return cloneJson(patch as T);
  const out: Plain = cloneJson(base as unknown as Plain);
  for (const [k, v] of Object.entries(patch)) {
    if (k === '__proto__' || k === 'constructor' || k === 'prototype') continue;
    out[k] = isPlain(v) && isPlain(out[k]) ? mergeConfig(out[k], v) : cloneJson(v);
  }
  return out as T;
}

/** Validated configuration from the defaults overlaid with a partial patch; throws ConfigError on bad values. */
export function configWith(patch: unknown): SimConfig {
  return parseConfig(mergeConfig(defaultConfig(), patch));
}
