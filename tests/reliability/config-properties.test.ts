import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { defaultConfig, cloneJson } from '../../src/sim/config/defaults';
import { ConfigError, validateConfig } from '../../src/sim/config/validate-config';
import type { GazeEvent } from '../../src/sim/events/gaze-event';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { parseConfigText } from '../../src/io/config-file';
import { configArbitrary, configLeaves, deleteAt, getAt, setAt, type NumericLeaf } from './config-arbitrary';
import { assertSimFinite, durationProblems, gazeNumbersProblems, perceivableProblems } from './sim-checks';

/**
 * Property tests of the configuration (issue 9): every configuration the schema accepts runs a
 * simulated minute on the street and at the bus stop without NaN or Infinity anywhere in the
 * state, every gaze lasts within its table row or fallback range, and every chosen target was
 * perceivable when it was chosen; every value the schema rejects is refused with a message that
 * names its path. Fixed seed; runs bounded so that the file stays within ~20 s of CPU.
 */
fc.configureGlobal({ seed: 20261214, numRuns: 100, endOnFailure: true });

const SCENES = ['street', 'busstop'];
/** Gazes seen over all model runs: the properties must not hold vacuously. */
const seen = { gazes: 0, chosen: 0, runs: 0 };
const MINUTE_S = 60;

/** Runs `cfg` for `seconds` and returns every problem found (empty = the property holds). */
function runChecked(cfg: SimConfig, seconds: number, checkModel: boolean, scope: 'world' | 'all' = 'world'): string[] {
  const problems: string[] = [];
  let sim: Simulation;
  try {
    sim = new Simulation(cfg, getScene(cfg.scene));
  } catch (e) {
    return [`the simulation refused an accepted configuration: ${e instanceof Error ? e.message : String(e)}`];
  }
  const dt = 1 / cfg.stepHz;
  sim.on((e) => {
    if (problems.length > 10) return;
    if (e.type === 'gaze-start') {
      seen.gazes++;
      if (e.gaze.targetId !== null) seen.chosen++;
      problems.push(...gazeNumbersProblems(e.gaze));
      if (checkModel && e.gaze.reason !== 'fallback') problems.push(...perceivableProblems(sim, e.gaze));
    } else if (e.type === 'gaze-end') {
      problems.push(...gazeNumbersProblems(e.gaze));
      if (checkModel) problems.push(...durationProblems(e.gaze as GazeEvent, sim.config, dt));
    }
  });
  const steps = Math.round(seconds * cfg.stepHz);
  try {
    for (let i = 1; i <= steps && problems.length === 0; i++) {
      sim.step();
      if (i % cfg.stepHz === 0) assertSimFinite(sim, scope);
    }
    sim.finish();
    assertSimFinite(sim, scope);
  } catch (e) {
    problems.push(`at t=${sim.time} s: ${e instanceof Error ? (e.stack ?? e.message).split('\n').slice(0, 6).join('\n') : String(e)}`);
  }
  return problems;
}

/**
 * fc.assert with a short failure message: the property's own error (which names the
 * configuration's relevant parts and every problem) plus the seed and path to replay it, instead
 * of the whole counterexample (a full configuration is several kB).
 */
function assertShort<T>(prop: fc.IProperty<T>, params: fc.Parameters<T>): void {
  const r = fc.check(prop, params);
  if (r.failed) {
    const msg = r.errorInstance instanceof Error ? r.errorInstance.message : String(r.errorInstance);
    throw new Error(`property failed after ${r.numRuns} runs (seed ${r.seed}, path "${r.counterexamplePath}"):\n${msg}`);
  }
}

function describeCfg(c: SimConfig): string {
  return `scene ${c.scene}, seed ${c.seed}, stepHz ${c.stepHz}, crowd ${JSON.stringify(c.crowd)}, zones ${JSON.stringify(c.perception.zones)}, view ${JSON.stringify(c.perception.view)}, blind ${JSON.stringify(c.perception.blindCones)}`;
}

describe('every configuration the schema accepts', () => {
  it('generates only configurations the schema accepts (the generator is honest)', () => {
    fc.assert(
      fc.property(configArbitrary({ scenes: SCENES }), (c) => {
        const r = validateConfig(c);
        if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
      }),
      { numRuns: 300 },
    );
  });

  it('runs a simulated minute on the street and at the bus stop: finite world, durations in bounds, targets perceivable', () => {
    assertShort(
      fc.property(configArbitrary({ scenes: SCENES, fixed: { behaviour: 'model' } }), (c) => {
        const problems = runChecked(c, MINUTE_S, true);
        if (problems.length > 0) throw new Error(`${describeCfg(c)}\n${problems.slice(0, 8).join('\n')}`);
      }),
      { numRuns: 16 },
    );
    // Not vacuous: the runs produced gazes, many of them at chosen targets.
    expect(seen.gazes).toBeGreaterThan(100);
    expect(seen.chosen).toBeGreaterThan(20);
  });

  it('holds no NaN or Infinity anywhere, not even as a sentinel inside a system\'s private arrays', () => {
    assertShort(
      fc.property(configArbitrary({ scenes: SCENES, fixed: { behaviour: 'model' } }), (c) => {
        const problems = runChecked(c, 10, false, 'all');
        if (problems.length > 0) throw new Error(`${describeCfg(c)}\n${problems.slice(0, 8).join('\n')}`);
      }),
      { numRuns: 3 },
    );
  });

  it('runs a simulated minute with the baselines (no gaze, random gaze) without NaN or Infinity', () => {
    assertShort(
      fc.property(configArbitrary({ scenes: SCENES }).filter((c) => c.behaviour !== 'model'), (c) => {
        const problems = runChecked(c, MINUTE_S, false);
        if (problems.length > 0) throw new Error(`${describeCfg(c)}\n${problems.slice(0, 8).join('\n')}`);
      }),
      { numRuns: 4 },
    );
  });
});

/** A value the schema must reject at a numeric leaf, with a label for the message. */
type BadValue = { label: string; value: unknown } | { label: 'missing'; remove: true };

function badNumericValues(leaf: NumericLeaf): fc.Arbitrary<BadValue>[] {
  const span = Math.max(1, Math.abs(leaf.max - leaf.min));
  const out: fc.Arbitrary<BadValue>[] = [
    fc.double({ min: 1e-6, max: span * 10, noNaN: true, noDefaultInfinity: true }).map((d) => ({ label: 'below minimum', value: leaf.min - d })),
    fc.double({ min: 1e-6, max: span * 10, noNaN: true, noDefaultInfinity: true }).map((d) => ({ label: 'above maximum', value: leaf.max + d })),
    fc.constantFrom<BadValue>(
      { label: 'NaN', value: Number.NaN },
      { label: 'Infinity', value: Number.POSITIVE_INFINITY },
      { label: '-Infinity', value: Number.NEGATIVE_INFINITY },
      { label: 'a string', value: '0.5' },
      { label: 'a boolean', value: true },
      { label: 'an object', value: { value: 1 } },
      { label: 'an array', value: [1] },
      { label: 'missing', remove: true },
    ),
  ];
  if (!leaf.nullable) out.push(fc.constant<BadValue>({ label: 'null', value: null }));
  if (leaf.minExclusive) out.push(fc.constant<BadValue>({ label: 'exactly the exclusive minimum', value: leaf.min }));
  if (leaf.integer) out.push(fc.double({ min: 0.01, max: 0.99, noNaN: true }).map((f) => ({ label: 'not an integer', value: Math.min(leaf.max - 1, Math.max(leaf.min, Math.floor((leaf.min + leaf.max) / 2))) + f })));
  return out;
}

describe('every value the schema rejects', () => {
  const { numeric, choice } = configLeaves();
  const base = defaultConfig();
  const sim = new Simulation(base, getScene(base.scene));
  sim.runFor(1);
  const cfgBefore = JSON.stringify(sim.config);

  /** Applies the bad value, checks validation names the path, and that the simulation refuses it unchanged. */
  function checkRejected(path: string[], bad: BadValue): void {
    const c = cloneJson(base) as unknown;
    if ('remove' in bad) deleteAt(c, path);
    else setAt(c, path, bad.value);
    const where = path.join('.');
    const r = validateConfig(c);
    expect(r.ok, `${where} = ${bad.label} was accepted`).toBe(false);
    if (r.ok) return;
    const issue = r.issues.find((i) => i.path === where);
    expect(issue, `${where} = ${bad.label}: no issue names the path; got ${r.issues.map((i) => i.path).join(', ')}`).toBeDefined();
    expect(issue!.message.startsWith(`${where}: got `)).toBe(true);
    if ('remove' in bad) expect(issue!.message).toContain('missing');
    // The simulation refuses it as a live change and keeps its configuration.
    expect(() => sim.setConfig(c as SimConfig)).toThrow(ConfigError);
    expect(JSON.stringify(sim.config)).toBe(cfgBefore);
    // The file import path (JSON text) names the same path when JSON can carry the value.
    const text = JSON.stringify(c);
    const fr = parseConfigText(text);
    if (typeof getAt(JSON.parse(text), path) === typeof getAt(c, path) || 'remove' in bad) {
      expect(fr.ok).toBe(false);
      if (!fr.ok) expect(fr.issues.map((i) => i.path)).toContain(where);
    }
  }

  it('refuses any numeric leaf out of range or of the wrong type, naming its path', () => {
    const arb = fc.integer({ min: 0, max: numeric.length - 1 }).chain((i) => fc.tuple(fc.constant(numeric[i]!), fc.oneof(...badNumericValues(numeric[i]!))));
    fc.assert(fc.property(arb, ([leaf, bad]) => checkRejected(leaf.path, bad)), { numRuns: 400 });
  });

  it('refuses, for every numeric leaf, a value below its minimum, above its maximum, a string and a missing value', () => {
    for (const leaf of numeric) {
      checkRejected(leaf.path, { label: 'below minimum', value: leaf.min - 1 });
      checkRejected(leaf.path, { label: 'above maximum', value: leaf.max + 1 });
      checkRejected(leaf.path, { label: 'a string', value: 'x' });
      checkRejected(leaf.path, { label: 'missing', remove: true });
    }
    expect(numeric.length).toBeGreaterThan(100);
  });

  it('refuses any enum or boolean leaf with a value outside its set, naming its path', () => {
    const arb = fc.tuple(fc.constantFrom(...choice), fc.oneof(fc.string({ maxLength: 12 }), fc.integer(), fc.constant(null)));
    fc.assert(
      fc.property(arb, ([leaf, v]) => {
        fc.pre(!leaf.values.includes(v as never));
        checkRejected(leaf.path, { label: `value ${JSON.stringify(v)}`, value: v });
      }),
      { numRuns: 100 },
    );
  });

  it('refuses an unknown field, naming it', () => {
    fc.assert(
      fc.property(fc.constantFrom('perception.zones', 'walking.table.cars', 'memory', 'crowd', ''), fc.stringMatching(/^[a-z]{3,10}$/), (parent, key) => {
        const c = cloneJson(base) as unknown as Record<string, unknown>;
        const obj = (parent === '' ? c : getAt(c, parent.split('.'))) as Record<string, unknown>;
        fc.pre(!(key in obj));
        obj[key] = 1;
        const r = validateConfig(c);
        expect(r.ok).toBe(false);
        if (!r.ok) expect(r.issues.map((i) => i.message).join('\n')).toContain(key);
      }),
      { numRuns: 50 },
    );
  });
});
