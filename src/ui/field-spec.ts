import { simConfigSchema } from '../sim/config/config-schema';
import type { FieldDoc } from './config-docs';

/** How a configuration leaf is edited in the panel. */
export type FieldInput = 'number' | 'integer' | 'nullable-integer' | 'boolean' | 'enum' | 'fixed';

/** One editable leaf of the configuration: path, input kind, bounds from the schema, docs. */
export interface FieldSpec {
  path: string;
  label: string;
  input: FieldInput;
  /** Allowed values of an enum. */
  options?: readonly string[];
  /** Bounds from the schema (for the input's min/max attributes; validation is the schema's). */
  min?: number;
  max?: number;
  doc: FieldDoc | undefined;
}

type ZodLike = { def?: { type?: string; innerType?: unknown; valueType?: unknown; shape?: unknown; values?: unknown[] }; shape?: Record<string, unknown>; options?: readonly string[]; minValue?: number | null; maxValue?: number | null; isInt?: boolean };

/** The zod schema node at a dotted path of the configuration schema (nullable unwrapped), or undefined. */
export function schemaAt(path: string): { node: ZodLike; nullable: boolean } | undefined {
  let s = simConfigSchema as unknown as ZodLike;
  let nullable = false;
  for (const p of path.split('.')) {
    if (s.def?.type === 'record') s = s.def.valueType as ZodLike;
    else if (s.shape && p in s.shape) s = s.shape[p] as ZodLike;
    else return undefined;
    nullable = false;
    while (s.def && (s.def.type === 'nullable' || s.def.type === 'optional')) {
      nullable = true;
      s = s.def.innerType as ZodLike;
    }
  }
  return { node: s, nullable };
}

const LABELS: Record<string, string> = {
  updateHz: 'update frequency', sampleHz: 'sample rate', stepHz: 'step rate', peakSpeedDegS: 'peak speed', accelDegS2: 'peak acceleration',
  spontaneousPerMin: 'spontaneous blinks', approachSpeedMps: 'approach speed', yawRangeDeg: 'yaw range', scale: 'density (scale)',
};

/** A readable label from a field name: `personLookScale` -> `person look scale`, unit suffixes dropped (the unit is shown apart). */
export function labelOf(key: string): string {
  const known = LABELS[key];
  if (known) return known;
  const stripped = key.replace(/(DegS2|DegS|Deg|Mps|Hz|M|S)$/, (m: string, _u: string, i: number) => (i > 0 ? '' : m));
  return stripped.replace(/([a-z0-9])([A-Z])/g, '$1 $2').toLowerCase();
}

/**
 * The field spec of a leaf, from the schema (input kind, enum options, bounds) and its docs.
 * `scenes` lists the scene names for the `scene` field (a string in the schema).
 */
export function fieldSpec(path: string, value: unknown, doc: FieldDoc | undefined, scenes: readonly string[]): FieldSpec {
  const key = path.slice(path.lastIndexOf('.') + 1);
  const base = { path, label: labelOf(key), doc };
  if (path === 'scene') return { ...base, input: 'enum', options: scenes.length > 0 ? scenes : [String(value)] };
  const at = schemaAt(path);
  const node = at?.node;
  const type = node?.def?.type;
  if (type === 'boolean') return { ...base, input: 'boolean' };
  if (type === 'enum') return { ...base, input: 'enum', options: node!.options ?? [] };
  if (type === 'literal') return { ...base, input: 'fixed' };
  if (type === 'number') {
    const spec: FieldSpec = { ...base, input: node!.isInt ? (at!.nullable ? 'nullable-integer' : 'integer') : 'number' };
    if (typeof node!.minValue === 'number' && Number.isFinite(node!.minValue)) spec.min = node!.minValue;
    if (typeof node!.maxValue === 'number' && Number.isFinite(node!.maxValue)) spec.max = node!.maxValue;
    return spec;
  }
  if (typeof value === 'boolean') return { ...base, input: 'boolean' };
  if (typeof value === 'number') return { ...base, input: 'number' };
  return { ...base, input: 'fixed' };
}

/** Result of reading what the user typed into a field. */
export type ParsedInput = { ok: true; value: unknown } | { ok: false; message: string };

/**
 * Parses raw field input: numbers must be finite decimals (comma accepted as decimal point),
 * integers whole, an empty nullable integer means null (the scene's default), booleans come
 * as 'true'/'false', enum values must be one of the options. Range checks are the schema's.
 */
export function parseFieldInput(spec: FieldSpec, raw: string): ParsedInput {
  const s = raw.trim();
  switch (spec.input) {
    case 'boolean':
      if (s === 'true' || s === 'false') return { ok: true, value: s === 'true' };
      return { ok: false, message: `${spec.path}: got ${JSON.stringify(raw)}; expected true or false` };
    case 'enum':
      if (spec.options?.includes(s)) return { ok: true, value: s };
      return { ok: false, message: `${spec.path}: got ${JSON.stringify(raw)}; expected one of ${spec.options?.join(', ')}` };
    case 'fixed':
      return { ok: false, message: `${spec.path}: this field cannot be changed` };
    case 'nullable-integer':
    case 'integer':
    case 'number': {
      if (spec.input === 'nullable-integer' && s === '') return { ok: true, value: null };
      const norm = s.replace(',', '.');
      if (norm === '' || !/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(norm)) {
        return { ok: false, message: `${spec.path}: got ${JSON.stringify(raw)}; expected a number${spec.input === 'nullable-integer' ? ' (or empty for the scene default)' : ''}` };
      }
      const v = Number(norm);
      if (!Number.isFinite(v)) return { ok: false, message: `${spec.path}: got ${JSON.stringify(raw)}; expected a finite number` };
      if (spec.input !== 'number' && !Number.isInteger(v)) return { ok: false, message: `${spec.path}: got ${v}; expected a whole number` };
      return { ok: true, value: v };
    }
  }
}

/** How a value is shown in a field (null as empty). */
export function formatFieldValue(v: unknown): string {
  if (v === null || v === undefined) return '';
  return String(v);
}
