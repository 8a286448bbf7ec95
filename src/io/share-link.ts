import type { SimConfig } from '../sim/config/config-schema';
import { mergeConfig } from '../sim/config/defaults';
import type { ValidationResult } from '../sim/config/validate-config';
import { decodeBase64Url, encodeBase64Url } from './base64url';
import { checkConfig, type ConfigCheckOptions } from './config-check';
import { diffConfig } from './config-diff';
import { isPlainObject } from './config-path';

/** Name of the URL fragment parameter holding a shared configuration: `#config=<base64url>`. */
export const SHARE_PARAM = 'config';
/** Longest encoded configuration accepted from a URL (characters); a full diff is far below. */
export const MAX_SHARE_CHARS = 64 * 1024;

/**
 * The URL fragment that shares a configuration: `config=` and the base64url of the compact
 * JSON of its difference from the defaults (empty object for the defaults themselves).
 */
export function encodeShareFragment(cfg: SimConfig, defaults: SimConfig): string {
  return `${SHARE_PARAM}=${encodeBase64Url(JSON.stringify(diffConfig(defaults, cfg)))}`;
}

/** Result of reading a URL fragment: no shared configuration in it, or one that is valid, or a clear error. */
export type ShareDecode = { kind: 'none' } | ({ kind: 'config' } & ValidationResult<SimConfig>);

/**
 * Reads a shared configuration from a URL fragment (`#config=...`, other `&`-separated
 * parameters are ignored). The diff is overlaid on the defaults and validated; a tampered or
 * truncated link gives issues that say what is wrong, never a partial configuration.
 */
export function decodeShareFragment(hash: string, defaults: SimConfig, options: ConfigCheckOptions = {}): ShareDecode {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  let encoded: string | null = null;
  for (const part of h.split('&')) {
    if (part.startsWith(`${SHARE_PARAM}=`)) encoded = part.slice(SHARE_PARAM.length + 1);
  }
  if (encoded === null) return { kind: 'none' };
  const bad = (message: string): ShareDecode => ({ kind: 'config', ok: false, issues: [{ path: '(link)', value: encoded, message: `shared link: ${message}` }] });
  if (encoded.length > MAX_SHARE_CHARS) return bad(`the configuration is ${encoded.length} characters long; expected at most ${MAX_SHARE_CHARS}`);
  let text: string;
  try {
    text = decodeBase64Url(encoded);
  } catch (e) {
    return bad(`the configuration ${e instanceof Error ? e.message : String(e)}; expected base64url of JSON`);
  }
  let diff: unknown;
  try {
    diff = JSON.parse(text);
  } catch (e) {
    return bad(`the configuration is not valid JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  if (!isPlainObject(diff)) return bad(`the configuration is ${JSON.stringify(diff)}; expected a JSON object`);
  const r = checkConfig(mergeConfig(defaults, diff), options);
  if (!r.ok) return { kind: 'config', ok: false, issues: r.issues.map((i) => ({ ...i, message: `shared link: ${i.message}` })) };
  return { kind: 'config', ...r };
}
