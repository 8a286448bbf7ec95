import fc from 'fast-check';
import { z } from 'zod';
import { simConfigSchema, type SimConfig } from '../../src/sim/config/config-schema';
import { cloneJson, defaultConfig } from '../../src/sim/config/defaults';

/**
 * fast-check arbitraries of configurations, built from data/defaults.json and the ranges that
 * the zod schema itself publishes (z.toJSONSchema), so the generator follows the schema as it
 * changes. Every numeric leaf is perturbed inside its range (kept, scaled, drawn uniformly, or
 * put on a bound), enums and booleans are drawn from their values, and the cross-field rules
 * the JSON Schema cannot express (min <= avg <= max, increasing zone radii, central <= peripheral
 * view, not every weight zero) are then restored by sorting. A few leaves that only cost CPU are
 * narrowed so that a property run stays bounded (see CPU_BOUNDS).
 */

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };
interface JsonSchemaNode {
  type?: string | string[];
  minimum?: number;
  maximum?: number;
  exclusiveMinimum?: number;
  exclusiveMaximum?: number;
  enum?: Json[];
  const?: Json;
  anyOf?: JsonSchemaNode[];
  properties?: Record<string, JsonSchemaNode>;
  additionalProperties?: JsonSchemaNode | boolean;
}

/** A numeric leaf of the configuration with the bounds the schema gives it. */
export interface NumericLeaf {
  path: string[];
  min: number;
  max: number;
  minExclusive: boolean;
  maxExclusive: boolean;
  integer: boolean;
  nullable: boolean;
}

/** A leaf with a fixed set of values (enum, boolean, literal). */
export interface ChoiceLeaf {
  path: string[];
  values: Json[];
}

const JSON_SCHEMA = z.toJSONSchema(simConfigSchema, { unrepresentable: 'any' }) as unknown as JsonSchemaNode;

function nodeFor(node: JsonSchemaNode, key: string): JsonSchemaNode {
  const p = node.properties?.[key];
  if (p) return p;
  if (node.additionalProperties && typeof node.additionalProperties === 'object') return node.additionalProperties;
  throw new Error(`schema has no node for ${key}`);
}

/** Lists the numeric and choice leaves of the default configuration with their schema bounds. */
export function configLeaves(): { numeric: NumericLeaf[]; choice: ChoiceLeaf[] } {
  const numeric: NumericLeaf[] = [];
  const choice: ChoiceLeaf[] = [];
  const walk = (value: Json, node: JsonSchemaNode, path: string[]): void => {
    let n = node;
    let nullable = false;
    if (n.anyOf) {
      nullable = n.anyOf.some((a) => a.type === 'null');
      n = n.anyOf.find((a) => a.type !== 'null') ?? n;
    }
    if (n.const !== undefined) return;
    const isNumericNode = n.type === 'number' || n.type === 'integer';
    if (isNumericNode && (typeof value === 'number' || value === null)) {
      const minExclusive = n.exclusiveMinimum !== undefined;
      const maxExclusive = n.exclusiveMaximum !== undefined;
      numeric.push({
        path,
        min: n.exclusiveMinimum ?? n.minimum ?? -1e9,
        max: n.exclusiveMaximum ?? n.maximum ?? 1e9,
        minExclusive,
        maxExclusive,
        integer: n.type === 'integer',
        nullable,
      });
      return;
    }
    if (n.enum) {
      choice.push({ path, values: n.enum });
      return;
    }
    if (n.type === 'boolean') {
      choice.push({ path, values: [false, true] });
      return;
    }
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
      for (const k of Object.keys(value)) walk(value[k]!, nodeFor(n, k), [...path, k]);
    }
  };
  walk(defaultConfig() as unknown as Json, JSON_SCHEMA, []);
  return { numeric, choice };
}

/** Reads the value at a path. */
export function getAt(root: unknown, path: readonly string[]): unknown {
  let v: unknown = root;
  for (const k of path) v = (v as Record<string, unknown>)[k];
  return v;
}

/** Writes the value at a path (the parent must exist). */
export function setAt(root: unknown, path: readonly string[], value: unknown): void {
  let v = root as Record<string, unknown>;
  for (let i = 0; i < path.length - 1; i++) v = v[path[i]!] as Record<string, unknown>;
  v[path[path.length - 1]!] = value;
}

/** Deletes the value at a path. */
export function deleteAt(root: unknown, path: readonly string[]): void {
  let v = root as Record<string, unknown>;
  for (let i = 0; i < path.length - 1; i++) v = v[path[i]!] as Record<string, unknown>;
  delete v[path[path.length - 1]!];
}

/**
 * Narrower ranges for leaves that only scale CPU time (or the scene's crowd), still inside the
 * schema's ranges, so one property run (a simulated minute) stays around a second.
 */
export const CPU_BOUNDS: Record<string, { min: number; max: number; integer?: boolean }> = {
  stepHz: { min: 10, max: 60, integer: true },
  'crowd.scale': { min: 0.05, max: 1 },
  'crowd.subjects': { min: 1, max: 4, integer: true },
  'trace.sampleHz': { min: 0, max: 30 },
};

/** A value just below an exclusive maximum. */
function justBelow(x: number): number {
  return x === 0 ? -1e-6 : x - Math.abs(x) * 1e-9;
}

/** Smallest step above a bound, to exercise exclusive minima. */
function justAbove(x: number): number {
  return x === 0 ? 1e-6 : x + Math.abs(x) * 1e-9;
}

function numericArb(leaf: NumericLeaf, def: number | null): fc.Arbitrary<number | null> {
  const key = leaf.path.join('.');
  const b = CPU_BOUNDS[key];
  let lo = b ? b.min : leaf.minExclusive ? justAbove(leaf.min) : leaf.min;
  let hi = b ? b.max : leaf.maxExclusive ? justBelow(leaf.max) : leaf.max;
  const integer = b?.integer ?? leaf.integer;
  if (integer) {
    lo = Math.ceil(lo);
    hi = Math.floor(hi);
    const d = def === null ? lo : Math.min(hi, Math.max(lo, def));
    return fc.oneof(
      { weight: 3, arbitrary: fc.constant(d) },
      { weight: 3, arbitrary: fc.integer({ min: lo, max: hi }) },
      { weight: 1, arbitrary: fc.constantFrom(lo, hi) },
    );
  }
  const d = def === null ? lo : Math.min(hi, Math.max(lo, def));
  const scaled = fc
    .double({ min: 0.25, max: 4, noNaN: true, noDefaultInfinity: true })
    .map((f) => Math.min(hi, Math.max(lo, d === 0 ? f - 0.25 : d * f)));
  return fc.oneof(
    { weight: 3, arbitrary: fc.constant(d) },
    { weight: 4, arbitrary: scaled },
    { weight: 2, arbitrary: fc.double({ min: lo, max: hi, noNaN: true, noDefaultInfinity: true }) },
    { weight: 1, arbitrary: fc.constantFrom(lo, hi) },
  );
}

function sortKeys(o: Record<string, number>, keys: string[]): void {
  const vals = keys.map((k) => o[k]!).sort((a, b) => a - b);
  keys.forEach((k, i) => (o[k] = vals[i]!));
}

/** Restores the cross-field rules of the schema on a perturbed configuration (in place). */
export function repairCrossFieldRules(c: SimConfig): SimConfig {
  const visit = (o: unknown): void => {
    if (o === null || typeof o !== 'object') return;
    const r = o as Record<string, number>;
    // Every min<X>/max<X> pair (minS/maxS, minDurationS/maxDurationS, ...): min <= avg <= max.
    for (const k of Object.keys(r)) {
      if (!k.startsWith('min')) continue;
      const mx = `max${k.slice(3)}`;
      const av = `avg${k.slice(3)}`;
      if (typeof r[k] !== 'number' || typeof r[mx] !== 'number') continue;
      sortKeys(r, typeof r[av] === 'number' ? [k, av, mx] : [k, mx]);
    }
    for (const k of Object.keys(r)) visit(r[k]);
  };
  visit(c);
  // Zone radii strictly increasing.
  const z = c.perception.zones as unknown as Record<string, number>;
  const zk = ['intimateM', 'personalM', 'socialM', 'publicM', 'rangeM'];
  sortKeys(z, zk);
  for (let i = 1; i < zk.length; i++) {
    if (z[zk[i]!]! <= z[zk[i - 1]!]!) z[zk[i]!] = z[zk[i - 1]!]! * 1.01 + 0.01;
  }
  if (z.rangeM! > 10000) {
    // Re-spread from the top if the nudges ran past the schema's maximum.
    for (let i = zk.length - 1; i >= 0; i--) z[zk[i]!] = Math.min(z[zk[i]!]!, 10000 - (zk.length - 1 - i) * 0.01);
  }
  const v = c.perception.view;
  if (v.centralDeg > v.peripheralDeg) [v.centralDeg, v.peripheralDeg] = [v.peripheralDeg, v.centralDeg];
  const bl = c.realisation.blinks;
  if (bl.minDurationS > bl.maxDurationS) [bl.minDurationS, bl.maxDurationS] = [bl.maxDurationS, bl.minDurationS];
  for (const s of [c.waiting, c.walking]) {
    const w = s.fallback.weights;
    if (w.ground + w.ahead + w.left + w.right + w.otherSide <= 0) w.ground = 0.5;
  }
  const mix = c.realisation.speedClassMix;
  for (const m of [mix.waiting, mix.walking]) if (m.slow + m.neutral + m.fast <= 0) m.neutral = 0.5;
  const wt = c.walking.table;
  if (wt.sameGender.choice + wt.oppositeGender.choice + wt.shops.choice + wt.cars.choice + wt.other.choice <= 0) wt.shops.choice = 0.5;
  const at = c.waiting.table;
  let total = 0;
  for (const zn of ['intimate', 'personal', 'social', 'public', 'extra'] as const) total += at[zn].object.choice + at[zn].person.choice;
  if (total <= 0) at.social.person.choice = 0.5;
  return c;
}

/** Options of configArbitrary. */
export interface ConfigArbOptions {
  scenes: string[];
  /** Leaves (dotted paths) kept at a fixed value, for example `behaviour` = `model`. */
  fixed?: Record<string, Json>;
}

/** Arbitrary of configurations the schema accepts, perturbing every leaf of the defaults. */
export function configArbitrary(options: ConfigArbOptions): fc.Arbitrary<SimConfig> {
  const { numeric, choice } = configLeaves();
  const base = defaultConfig();
  const fixed = options.fixed ?? {};
  const numArbs = numeric.map((l) => numericArb(l, getAt(base, l.path) as number | null));
  const choiceArbs = choice.map((l) => fc.constantFrom(...l.values));
  const sceneArb = fc.constantFrom(...options.scenes);
  return fc.tuple(fc.tuple(...numArbs), fc.tuple(...choiceArbs), sceneArb).map(([nums, choices, scene]) => {
    const c = cloneJson(base);
    numeric.forEach((l, i) => setAt(c, l.path, nums[i]));
    choice.forEach((l, i) => setAt(c, l.path, choices[i]));
    c.scene = scene;
    for (const k of Object.keys(fixed)) setAt(c, k.split('.'), fixed[k]);
    return repairCrossFieldRules(c);
  });
}
