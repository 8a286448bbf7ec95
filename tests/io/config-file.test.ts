import { describe, expect, it } from 'vitest';
import { configWith, defaultConfig } from '../../src/sim/config/defaults';
import { configFileText, parseConfigText } from '../../src/io/config-file';
import { fixtureTrace } from './trace-fixture';

describe('configuration files', () => {
  it('round trip: an exported configuration imports to the same configuration', () => {
    const cfg = configWith({ seed: 7, scene: 'busstop', walking: { table: { cars: { look: 0 } } }, crowd: { subjects: 3 } });
    const r = parseConfigText(configFileText(cfg), { scenes: ['busstop', 'street'] });
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value).toEqual(cfg);
  });

  it('round trip of the defaults is exact, including null crowd.subjects', () => {
    const r = parseConfigText(configFileText(defaultConfig()));
    expect(r.ok && r.value).toEqual(defaultConfig());
  });

  it('malformed JSON names the root and says JSON is broken', () => {
    const r = parseConfigText('{"seed": 1,');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0]!.message).toMatch(/^\(root\): not valid JSON .*expected a JSON object/);
  });

  it('non-object JSON is refused', () => {
    const r = parseConfigText('[1,2]');
    expect(!r.ok && r.issues[0]!.message).toMatch(/got an array; expected a JSON object/);
  });

  it('a trace given as configuration is recognised', () => {
    const r = parseConfigText(JSON.stringify(fixtureTrace()));
    expect(!r.ok && r.issues[0]!.message).toMatch(/this file is a trace/);
  });

  it('a schema problem names field, value and expectation', () => {
    const cfg = defaultConfig() as unknown as { walking: { table: { shops: { look: unknown } } } };
    cfg.walking.table.shops.look = 'high';
    const r = parseConfigText(JSON.stringify(cfg));
    expect(!r.ok && r.issues[0]!.message).toMatch(/^walking\.table\.shops\.look: got "high"; .*expected number/);
  });

  it('a partial configuration is refused (missing fields named)', () => {
    const r = parseConfigText(JSON.stringify({ version: 1, seed: 2 }));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues.map((i) => i.path)).toContain('perception');
  });
});
