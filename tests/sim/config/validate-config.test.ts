import { describe, expect, it } from 'vitest';
import { defaultConfig, configWith, mergeConfig } from '../../../src/sim/config/defaults';
import { validateConfig, ConfigError, parseConfig } from '../../../src/sim/config/validate-config';
import type { SimConfig } from '../../../src/sim/config/config-schema';

/** Validates the defaults with one field changed and returns the issues (empty when accepted). */
function issuesWith(mutate: (c: SimConfig & Record<string, unknown>) => void) {
  const c = defaultConfig() as SimConfig & Record<string, unknown>;
  mutate(c);
  const r = validateConfig(c);
  return r.ok ? [] : r.issues;
}

describe('configuration validation', () => {
  it('accepts the defaults in data/defaults.json', () => {
    expect(validateConfig(defaultConfig()).ok).toBe(true);
  });

  it('refuses a probability above 1, naming its path and value', () => {
    const issues = issuesWith((c) => { c.walking.table.cars.look = 1.5; });
    expect(issues).toHaveLength(1);
    expect(issues[0]!.path).toBe('walking.table.cars.look');
    expect(issues[0]!.message).toContain('got 1.5');
    expect(issues[0]!.message).toMatch(/1/);
  });

  it('refuses an unknown profiles.assignment, naming the field and the choices', () => {
    const issues = issuesWith((c) => { (c.profiles as Record<string, unknown>).assignment = 'balanced'; });
    expect(issues.map((i) => i.path)).toEqual(['profiles.assignment']);
    expect(issues[0]!.message).toContain('profiles.assignment');
    expect(issues[0]!.message).toContain('"balanced"');
    expect(issues[0]!.message).toContain('stratified');
  });

  it('refuses an unknown waiting.sampling / walking.sampling, naming the field and the choices', () => {
    for (const sit of ['waiting', 'walking'] as const) {
      const issues = issuesWith((c) => { (c[sit] as Record<string, unknown>).sampling = 'latin'; });
      expect(issues.map((i) => i.path)).toEqual([`${sit}.sampling`]);
      expect(issues[0]!.message).toContain(`${sit}.sampling`);
      expect(issues[0]!.message).toContain('"latin"');
      expect(issues[0]!.message).toContain('independent');
    }
  });

  it('defaults to stratified decision sampling in both situations', () => {
    const c = defaultConfig();
    expect([c.waiting.sampling, c.walking.sampling]).toEqual(['stratified', 'stratified']);
  });

  it('refuses a negative probability', () => {
    const issues = issuesWith((c) => { c.waiting.table.social.person.choice = -0.1; });
    expect(issues.map((i) => i.path)).toEqual(['waiting.table.social.person.choice']);
  });

  it('refuses a minimum above its maximum', () => {
    const issues = issuesWith((c) => { c.walking.table.shops.minS = 2; });
    const paths = issues.map((i) => i.path);
    expect(paths).toContain('walking.table.shops.minS');
    expect(issues.find((i) => i.path === 'walking.table.shops.minS')!.message).toContain('expected minS <= maxS');
  });

  it('refuses a negative radius', () => {
    const issues = issuesWith((c) => { c.perception.zones.intimateM = -1; });
    expect(issues[0]!.path).toBe('perception.zones.intimateM');
    expect(issues[0]!.message).toContain('got -1');
  });

  it('refuses zone radii that do not increase', () => {
    const issues = issuesWith((c) => { c.perception.zones.socialM = 1.0; });
    expect(issues.map((i) => i.path)).toContain('perception.zones.socialM');
  });

  it('refuses angles above 360 degrees', () => {
    const issues = issuesWith((c) => { c.perception.blindCones.publicDeg = 400; });
    expect(issues[0]!.path).toBe('perception.blindCones.publicDeg');
    expect(issues[0]!.message).toContain('got 400');
  });

  it('refuses all choice weights zero', () => {
    const issues = issuesWith((c) => {
      for (const k of ['sameGender', 'oppositeGender', 'shops', 'cars', 'other'] as const) c.walking.table[k].choice = 0;
    });
    expect(issues.map((i) => i.path)).toEqual(['walking.table']);
    expect(issues[0]!.message).toContain('all choice probabilities are zero');
  });

  it('refuses all fallback weights zero', () => {
    const issues = issuesWith((c) => { c.walking.fallback.weights = { ground: 0, ahead: 0, left: 0, right: 0, otherSide: 0 }; });
    expect(issues.map((i) => i.path)).toEqual(['walking.fallback.weights']);
  });

  it('refuses wrong types, naming the path and what was found', () => {
    const issues = issuesWith((c) => { (c.memory as Record<string, unknown>).spanS = 'ten'; });
    expect(issues[0]!.path).toBe('memory.spanS');
    expect(issues[0]!.message).toContain('"ten"');
  });

  it('refuses missing fields', () => {
    const issues = issuesWith((c) => { delete (c.perception as Record<string, unknown>).view; });
    expect(issues[0]!.path).toBe('perception.view');
    expect(issues[0]!.message).toContain('missing');
  });

  it('refuses unknown fields', () => {
    const issues = issuesWith((c) => { (c.perception as Record<string, unknown>).telepathy = true; });
    expect(issues.length).toBeGreaterThan(0);
    expect(issues[0]!.message).toContain('telepathy');
  });

  it('refuses a non-object', () => {
    const r = validateConfig('not a config');
    expect(r.ok).toBe(false);
  });

  it('parseConfig throws a ConfigError listing every issue', () => {
    const bad = mergeConfig(defaultConfig(), { walking: { table: { cars: { look: 2 } } }, perception: { zones: { rangeM: -3 } } });
    expect(() => parseConfig(bad)).toThrow(ConfigError);
    try {
      parseConfig(bad);
    } catch (e) {
      expect([...new Set((e as ConfigError).issues.map((i) => i.path))].sort()).toEqual(['perception.zones.rangeM', 'walking.table.cars.look']);
    }
  });

  it('configWith overlays a partial patch on the defaults without touching them', () => {
    const c = configWith({ seed: 42, walking: { table: { cars: { look: 0.3 } } } });
    expect(c.seed).toBe(42);
    expect(c.walking.table.cars.look).toBe(0.3);
    expect(c.walking.table.cars.minS).toBe(defaultConfig().walking.table.cars.minS);
    expect(defaultConfig().walking.table.cars.look).toBe(0.8);
  });

  it('mergeConfig ignores prototype-polluting keys', () => {
    const patch = JSON.parse('{"__proto__": {"polluted": true}, "seed": 3}');
    const c = mergeConfig(defaultConfig(), patch) as SimConfig & { polluted?: boolean };
    expect(c.seed).toBe(3);
    expect(({} as { polluted?: boolean }).polluted).toBeUndefined();
  });
});
