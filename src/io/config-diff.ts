import { isPlainObject } from './config-path';

/**
 * The part of a configuration that differs from a base (normally the defaults): only the
 * changed leaves, nested as in the configuration. Used for compact share links and storage,
 * so that a saved state still applies after the defaults gain new fields.
 */
export function diffConfig(base: unknown, cfg: unknown): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  if (!isPlainObject(cfg)) return out;
  for (const k of Object.keys(cfg)) {
    const b = isPlainObject(base) ? base[k] : undefined;
    const v = cfg[k];
    if (isPlainObject(v) && isPlainObject(b)) {
      const sub = diffConfig(b, v);
      if (Object.keys(sub).length > 0) out[k] = sub;
    } else if (JSON.stringify(v) !== JSON.stringify(b)) {
      out[k] = JSON.parse(JSON.stringify(v)) as unknown;
    }
  }
  return out;
}

/** Removes annotation keys (`$comment`, `$schema`, any key starting with `$`) at every level, on a copy. */
export function stripAnnotations(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(stripAnnotations);
  if (!isPlainObject(v)) return v;
  const out: Record<string, unknown> = {};
  for (const k of Object.keys(v)) if (!k.startsWith('$')) out[k] = stripAnnotations(v[k]);
  return out;
}
