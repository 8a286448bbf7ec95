import { simConfigSchema, type SimConfig } from '../sim/config/config-schema';
import { formatPath, validateConfig, type ConfigIssue, type ValidationResult } from '../sim/config/validate-config';
import { getAt, isPlainObject } from './config-path';

/** What a configuration is checked against beyond its schema: the scenes that exist. */
export interface ConfigCheckOptions {
  /** Known scene names (data/scenes/*.json); when given, an unknown scene is an issue. */
  scenes?: readonly string[];
}

function show(v: unknown): string {
  if (v === undefined) return 'missing';
  let s: string;
  try {
    s = JSON.stringify(v) ?? String(v);
  } catch {
    s = String(v);
  }
  return s.length > 60 ? `${s.slice(0, 57)}...` : s;
}

/**
 * Validates a candidate configuration for the panel, imports, links and storage: the schema
 * (src/sim/config/config-schema.ts, via validateConfig) plus the scene names that exist. An
 * unknown key is reported at its own path (`memory.foo: unknown field; expected one of ...`).
 * Never throws; every issue names the path, the value and what was expected.
 */
export function checkConfig(input: unknown, options: ConfigCheckOptions = {}): ValidationResult<SimConfig> {
  const base = validateConfig(input);
  const issues: ConfigIssue[] = [];
  if (!base.ok) {
    const parsed = simConfigSchema.safeParse(input);
    const zIssues = parsed.success ? [] : parsed.error.issues;
    for (let i = 0; i < base.issues.length; i++) {
      const zi = zIssues[i];
      if (zi && zi.code === 'unrecognized_keys') {
        const parent = getAt(input, zi.path.map(String).join('.'));
        const expected = expectedKeysAt(zi.path.map(String));
        for (const key of zi.keys) {
          const path = formatPath([...zi.path, key]);
          const value = isPlainObject(parent) ? parent[key] : undefined;
          issues.push({ path, value, message: `${path}: got ${show(value)}; unknown field${expected ? `, expected only ${expected}` : ''}` });
        }
      } else {
        issues.push(base.issues[i]!);
      }
    }
  }
  if (options.scenes && isPlainObject(input) && typeof input.scene === 'string' && !options.scenes.includes(input.scene)) {
    issues.push({ path: 'scene', value: input.scene, message: `scene: got ${show(input.scene)}; unknown scene, expected one of ${options.scenes.join(', ')}` });
  }
  if (issues.length > 0 || !base.ok) return { ok: false, issues };
  return base;
}

/** The field names the schema allows at an object path, for messages ("a, b or c"); '' if not an object. */
function expectedKeysAt(path: readonly string[]): string {
  let s: unknown = simConfigSchema;
  for (const p of path) {
    const shape = (s as { shape?: Record<string, unknown> }).shape;
    if (!shape || !(p in shape)) return '';
    s = unwrap(shape[p]);
  }
  const shape = (s as { shape?: Record<string, unknown> }).shape;
  if (shape) return Object.keys(shape).join(', ');
  const rec = s as { def?: { type?: string; keyType?: { options?: readonly string[] } } };
  if (rec.def?.type === 'record' && rec.def.keyType?.options) return rec.def.keyType.options.join(', ');
  return '';
}

function unwrap(s: unknown): unknown {
  let cur = s as { def?: { type?: string; innerType?: unknown } };
  while (cur?.def && (cur.def.type === 'nullable' || cur.def.type === 'optional') && cur.def.innerType) cur = cur.def.innerType as typeof cur;
  return cur;
}

/** One line per issue, for a message box. */
export function describeIssues(issues: readonly ConfigIssue[], max = 8): string {
  const lines = issues.slice(0, max).map((i) => i.message);
  if (issues.length > max) lines.push(`... and ${issues.length - max} more`);
  return lines.join('\n');
}
