import type { SimConfig } from '../sim/config/config-schema';
import { mergeConfig } from '../sim/config/defaults';
import type { ConfigIssue } from '../sim/config/validate-config';
import { checkConfig, type ConfigCheckOptions } from './config-check';
import { diffConfig } from './config-diff';
import { isPlainObject } from './config-path';

/** The part of the Web Storage API used here (localStorage in the page, a Map in tests). */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** Storage key of the panel's configuration. */
export const STORAGE_KEY = 'idle-gaze-sandbox:panel';
const STORAGE_FORMAT = 'idle-gaze-panel';
const STORAGE_VERSION = 1;

/** What was found in storage: nothing, a valid configuration, or an entry that was ignored (and why). */
export type StoredConfig =
  | { status: 'none' }
  | { status: 'ok'; config: SimConfig }
  | { status: 'invalid'; issues: ConfigIssue[] };

/**
 * Saves the panel's configuration as its difference from the defaults, wrapped with a format
 * name and version. Storage errors (quota, private mode) are swallowed: persistence is a
 * convenience and must never break an edit. Returns whether it was written.
 */
export function saveStoredConfig(store: KeyValueStore, cfg: SimConfig, defaults: SimConfig): boolean {
  try {
    store.setItem(STORAGE_KEY, JSON.stringify({ format: STORAGE_FORMAT, version: STORAGE_VERSION, diff: diffConfig(defaults, cfg) }));
    return true;
  } catch {
    return false;
  }
}

/** Forgets the stored configuration. */
export function clearStoredConfig(store: KeyValueStore): void {
  try {
    store.removeItem(STORAGE_KEY);
  } catch {
    // ignore: see saveStoredConfig
  }
}

/**
 * Loads and validates the stored configuration. A tampered or outdated entry is reported as
 * `invalid` with issues naming what is wrong; the caller shows a notice and keeps the defaults.
 */
export function loadStoredConfig(store: KeyValueStore, defaults: SimConfig, options: ConfigCheckOptions = {}): StoredConfig {
  let raw: string | null;
  try {
    raw = store.getItem(STORAGE_KEY);
  } catch {
    return { status: 'none' };
  }
  if (raw === null) return { status: 'none' };
  const bad = (message: string): StoredConfig => ({ status: 'invalid', issues: [{ path: '(storage)', value: raw, message: `stored panel state: ${message}` }] });
  let data: unknown;
  try {
    data = JSON.parse(raw);
  } catch {
    return bad('not valid JSON');
  }
  if (!isPlainObject(data) || data.format !== STORAGE_FORMAT) return bad(`expected an object with format "${STORAGE_FORMAT}"`);
  if (data.version !== STORAGE_VERSION) return bad(`version ${JSON.stringify(data.version)}; expected ${STORAGE_VERSION}`);
  if (!isPlainObject(data.diff)) return bad('field diff: expected an object');
  const r = checkConfig(mergeConfig(defaults, data.diff), options);
  if (!r.ok) return { status: 'invalid', issues: r.issues.map((i) => ({ ...i, message: `stored panel state: ${i.message}` })) };
  return { status: 'ok', config: r.value };
}
