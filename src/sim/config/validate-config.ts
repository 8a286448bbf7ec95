import { simConfigSchema, type SimConfig } from './config-schema';

/** One problem found in a configuration: where (a JSON path such as `walking.table.cars.look`), the value, and what was expected. */
export interface ConfigIssue {
  path: string;
  message: string;
  value: unknown;
}

export type ValidationResult<T> = { ok: true; value: T } | { ok: false; issues: ConfigIssue[] };

/** Formats a path array as `a.b[2].c`. */
export function formatPath(path: readonly PropertyKey[]): string {
  let s = '';
  for (const p of path) {
    if (typeof p === 'number') s += `[${p}]`;
    else s += s === '' ? String(p) : `.${String(p)}`;
  }
  return s === '' ? '(root)' : s;
}

/** The value at `path` inside `root`, or undefined (for issue messages). */
export function valueAt(root: unknown, path: readonly PropertyKey[]): unknown {
  let v: unknown = root;
  for (const p of path) {
    if (v === null || typeof v !== 'object') return undefined;
    v = (v as Record<PropertyKey, unknown>)[p];
  }
  return v;
}

/** A short JSON rendering of a value for an issue message (`missing` for undefined). */
export function showValue(v: unknown): string {
  if (v === undefined) return 'missing';
  try {
    const s = JSON.stringify(v);
    return s.length > 60 ? `${s.slice(0, 57)}...` : s;
  } catch {
    return String(v);
  }
}

/**
 * Validates an unknown value (for example parsed JSON) as a full configuration.
 * Never throws; on failure every issue names the path, the value found and what was expected.
 */
export function validateConfig(input: unknown): ValidationResult<SimConfig> {
  const r = simConfigSchema.safeParse(input);
  if (r.success) return { ok: true, value: r.data };
  const issues = r.error.issues.map((iss) => {
    const value = valueAt(input, iss.path);
    return { path: formatPath(iss.path), value, message: `${formatPath(iss.path)}: got ${showValue(value)}; ${iss.message}` };
  });
  return { ok: false, issues };
}

/** Like validateConfig but throws an Error whose message lists every issue. */
export function parseConfig(input: unknown): SimConfig {
  const r = validateConfig(input);
  if (!r.ok) throw new ConfigError(r.issues);
  return r.value;
}

export class ConfigError extends Error {
  constructor(readonly issues: ConfigIssue[]) {
    super(`Invalid configuration:\n${issues.map((i) => `  - ${i.message}`).join('\n')}`);
    this.name = 'ConfigError';
  }
}
