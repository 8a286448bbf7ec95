import type { SimConfig } from '../sim/config/config-schema';
import type { ConfigIssue, ValidationResult } from '../sim/config/validate-config';
import { checkConfig, type ConfigCheckOptions } from './config-check';
import { isPlainObject } from './config-path';

/** Note written at the top of exported configuration files (ignored on import, like any `$` key). */
export const CONFIG_FILE_COMMENT = 'Idle Gaze Sandbox configuration, version 1 (schema: src/sim/config/config-schema.ts; defaults: data/defaults.json)';

/**
 * Parses the text of a configuration file (as exported by the panel or written by hand): JSON,
 * a full configuration (every field; see data/defaults.json). Annotation keys such as
 * `$comment` and `$schema` are ignored at the top level. Never throws; a malformed file
 * gives one issue at `(root)` saying where the JSON breaks, a schema problem gives one issue
 * per field naming the path, the value and what was expected.
 */
export function parseConfigText(text: string, options: ConfigCheckOptions = {}): ValidationResult<SimConfig> {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    return fail('(root)', text.slice(0, 40), `(root): not valid JSON (${msg}); expected a JSON object holding a configuration`);
  }
  if (!isPlainObject(data)) return fail('(root)', data, `(root): got ${Array.isArray(data) ? 'an array' : JSON.stringify(data)}; expected a JSON object holding a configuration`);
  if (data.format === 'idle-gaze-trace') return fail('format', data.format, 'format: got "idle-gaze-trace"; this file is a trace, expected a configuration (use Import trace to replay it)');
  const cfg: Record<string, unknown> = {};
  for (const k of Object.keys(data)) if (!k.startsWith('$')) cfg[k] = data[k];
  return checkConfig(cfg, options);
}

/** The text of an exported configuration file: pretty JSON with a `$comment` first. */
export function configFileText(cfg: SimConfig): string {
  return `${JSON.stringify({ $comment: CONFIG_FILE_COMMENT, ...cfg }, null, 2)}\n`;
}

function fail(path: string, value: unknown, message: string): { ok: false; issues: ConfigIssue[] } {
  return { ok: false, issues: [{ path, value, message }] };
}
