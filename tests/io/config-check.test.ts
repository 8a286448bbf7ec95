import { describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import { checkConfig } from '../../src/io/config-check';
import { setAt } from '../../src/io/config-path';

const SCENES = ['busstop', 'street'];

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- tests write wrong types on purpose
type Loose = Record<string, any>;

/** Checks a default configuration with one change; returns the issues (expects a rejection). */
function rejected(change: (c: Loose) => void) {
  const c = defaultConfig() as unknown as Loose;
  change(c);
  const r = checkConfig(c, { scenes: SCENES });
  expect(r.ok).toBe(false);
  return r.ok ? [] : r.issues;
}

describe('checkConfig: every kind of bad value is rejected with a message naming its path', () => {
  it('accepts the defaults', () => {
    expect(checkConfig(defaultConfig(), { scenes: SCENES }).ok).toBe(true);
  });

  it('a probability above 1', () => {
    const issues = rejected((c) => (c.walking.table.cars.look = 1.2));
    expect(issues[0]!.path).toBe('walking.table.cars.look');
    expect(issues[0]!.message).toMatch(/^walking\.table\.cars\.look: got 1\.2; .*1/);
  });

  it('a negative share', () => {
    const issues = rejected((c) => (c.profiles.extrovertShare = -0.1));
    expect(issues[0]!.path).toBe('profiles.extrovertShare');
  });

  it('a minimum above its maximum', () => {
    const issues = rejected((c) => (c.waiting.table.social.person.minS = 40));
    expect(issues.map((i) => i.path)).toContain('waiting.table.social.person.minS');
    expect(issues.find((i) => i.path.endsWith('minS'))!.message).toMatch(/expected minS <= maxS/);
  });

  it('a negative radius', () => {
    const issues = rejected((c) => (c.perception.zones.socialM = -3));
    expect(issues.map((i) => i.path)).toContain('perception.zones.socialM');
  });

  it('an angle above 360', () => {
    const issues = rejected((c) => (c.perception.blindCones.publicDeg = 361));
    expect(issues[0]!.path).toBe('perception.blindCones.publicDeg');
    expect(issues[0]!.message).toMatch(/360/);
  });

  it('wrong types: a string for a number, a number for a boolean, a float seed', () => {
    expect(rejected((c) => (c.memory.spanS = '10'))[0]!.message).toMatch(/^memory\.spanS: got "10"; .*number/);
    expect(rejected((c) => (c.watchfulness.enabled = 1))[0]!.path).toBe('watchfulness.enabled');
    expect(rejected((c) => (c.seed = 1.5))[0]!.path).toBe('seed');
  });

  it('missing fields', () => {
    const issues = rejected((c) => delete c.walking.table.shops.maxS);
    expect(issues[0]!.path).toBe('walking.table.shops.maxS');
    expect(issues[0]!.message).toMatch(/got missing/);
    expect(rejected((c) => delete c.perception)[0]!.path).toBe('perception');
  });

  it('unknown keys, nested and at the root, named at their own path with the allowed ones', () => {
    const nested = rejected((c) => (c.memory.spanSeconds = 3));
    expect(nested).toHaveLength(1);
    expect(nested[0]!.path).toBe('memory.spanSeconds');
    expect(nested[0]!.message).toMatch(/unknown field, expected only spanS, capacity, ownObjectsExempt/);
    expect(rejected((c) => (c.colour = 'red'))[0]!.path).toBe('colour');
    expect(rejected((c) => (c.profiles.preferences.dragon = 2))[0]!.message).toMatch(/profiles\.preferences\.dragon: got 2; unknown field, expected only person, shop/);
  });

  it('all choice weights zero (walking and waiting tables), all fallback weights zero', () => {
    const walking = rejected((c) => {
      for (const k of Object.keys(c.walking.table)) c.walking.table[k].choice = 0;
    });
    expect(walking[0]!.path).toBe('walking.table');
    expect(walking[0]!.message).toMatch(/all choice probabilities are zero/);
    const waiting = rejected((c) => {
      for (const z of Object.keys(c.waiting.table)) for (const t of ['object', 'person']) c.waiting.table[z][t].choice = 0;
    });
    expect(waiting[0]!.path).toBe('waiting.table');
    const fb = rejected((c) => (c.waiting.fallback.weights = { ground: 0, ahead: 0, left: 0, right: 0, otherSide: 0 }));
    expect(fb[0]!.path).toBe('waiting.fallback.weights');
  });

  it('an unknown scene name, and a malformed one', () => {
    const unknown = rejected((c) => (c.scene = 'harbour'));
    expect(unknown[0]!.path).toBe('scene');
    expect(unknown[0]!.message).toBe('scene: got "harbour"; unknown scene, expected one of busstop, street');
    expect(rejected((c) => (c.scene = 'Bus Stop!'))[0]!.path).toBe('scene');
  });

  it('an unknown behaviour, a zone radius out of order, a non-object', () => {
    expect(rejected((c) => (c.behaviour = 'zombie'))[0]!.message).toMatch(/model/);
    expect(rejected((c) => (c.perception.zones.personalM = 0.3))[0]!.path).toBe('perception.zones.personalM');
    const r = checkConfig(42);
    expect(r.ok).toBe(false);
  });

  it('setAt writes a copy and never pollutes prototypes', () => {
    const c = defaultConfig();
    const d = setAt(c, 'walking.table.cars.look', 0);
    expect(d.walking.table.cars.look).toBe(0);
    expect(c.walking.table.cars.look).toBe(0.8);
    expect(() => setAt(c, '__proto__.polluted', 1)).toThrow(/invalid path/);
  });
});
