import { describe, expect, it } from 'vitest';
import defaultsJson from '../../data/defaults.json';
import docsJson from '../../data/config-docs.json';
import { leafPaths } from '../../src/io/config-path';
import { CONFIG_DOCS, parseConfigDocs, tooltipOf } from '../../src/ui/config-docs';

describe('data/config-docs.json', () => {
  it('documents EVERY leaf path of data/defaults.json, and nothing else', () => {
    const leaves = leafPaths(defaultsJson);
    const missing = leaves.filter((p) => !(p in CONFIG_DOCS));
    const extra = Object.keys(CONFIG_DOCS).filter((p) => !leaves.includes(p));
    expect(missing).toEqual([]);
    expect(extra).toEqual([]);
  });

  it('every entry has a unit, a source among paper/outside/assumption and a non-empty note', () => {
    for (const [path, d] of Object.entries(CONFIG_DOCS)) {
      expect(d.unit.length, path).toBeGreaterThan(0);
      expect(['paper', 'outside', 'assumption'], path).toContain(d.source);
      expect(d.note.length, path).toBeGreaterThan(10);
    }
  });

  it('the sources follow data/README.md for a few telling fields', () => {
    expect(CONFIG_DOCS['perception.blindCones.socialDeg']!.source).toBe('paper');
    expect(CONFIG_DOCS['perception.zones.personalM']!.source).toBe('outside');
    expect(CONFIG_DOCS['waiting.table.social.person.look']!.source).toBe('paper');
    expect(CONFIG_DOCS['waiting.table.social.person.choice']!.source).toBe('assumption');
    expect(CONFIG_DOCS['walking.table.cars.choice']!.source).toBe('paper');
    expect(CONFIG_DOCS['walking.table.other.choice']!.source).toBe('assumption');
    expect(CONFIG_DOCS['walking.table.cars.look']!.source).toBe('assumption');
    expect(CONFIG_DOCS['memory.spanS']!.unit).toBe('s');
  });

  it('a malformed docs file is refused naming the entry', () => {
    expect(() => parseConfigDocs({ fields: { seed: { unit: 's', source: 'guess', note: 'x' } } })).toThrow(/seed/);
    expect(() => parseConfigDocs(docsJson)).not.toThrow();
  });

  it('the tooltip says note, unit and source', () => {
    const t = tooltipOf('walking.table.shops.minS', CONFIG_DOCS['walking.table.shops.minS']);
    expect(t).toMatch(/Table 2/);
    expect(t).toMatch(/Unit: s/);
    expect(t).toMatch(/Default from: the paper/);
  });
});
