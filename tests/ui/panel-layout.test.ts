import { describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import { leafPaths } from '../../src/io/config-path';
import { CONFIG_DOCS } from '../../src/ui/config-docs';
import { buildLayout, HIDDEN_PATHS, layoutPaths, type TableLayout } from '../../src/ui/panel-layout';

const SCENES = ['busstop', 'street'];

describe('panel layout generated from the defaults and the docs', () => {
  const layout = buildLayout(defaultConfig(), CONFIG_DOCS, SCENES);

  it('gives every configuration leaf exactly one field (nothing forgotten)', () => {
    const paths = layoutPaths(layout);
    expect(new Set(paths).size).toBe(paths.length);
    expect([...paths].sort()).toEqual(leafPaths(defaultConfig()).filter((p) => !HIDDEN_PATHS.includes(p)).sort());
  });

  it('a field added to the configuration appears in the panel (in "Other" if no section claims it)', () => {
    const cfg = { ...defaultConfig(), brandNew: { knobS: 2 } };
    const l = buildLayout(cfg, CONFIG_DOCS, SCENES);
    expect(layoutPaths(l)).toContain('brandNew.knobS');
    expect(l[l.length - 1]!.id).toBe('other');
  });

  it('the waiting table is 5 zones x object/person, the walking table the five categories, columns Choice..Avg s', () => {
    const tables = layout.flatMap((s) => s.items).filter((i): i is TableLayout => i.kind === 'table');
    const waiting = tables.find((t) => t.path === 'waiting.table')!;
    const walking = tables.find((t) => t.path === 'walking.table')!;
    expect(waiting.rows.map((r) => r.label)).toEqual([
      'intimate / object', 'intimate / person', 'personal / object', 'personal / person', 'social / object',
      'social / person', 'public / object', 'public / person', 'extra / object', 'extra / person',
    ]);
    expect(walking.rows.map((r) => r.label)).toEqual(['sameGender', 'oppositeGender', 'shops', 'cars', 'other']);
    expect(walking.columns.map((c) => c.label)).toEqual(['Choice', 'Look', 'Min s', 'Max s', 'Avg s']);
    for (const r of [...waiting.rows, ...walking.rows]) expect(r.cells.map((c) => c.path.split('.').pop())).toEqual(['choice', 'look', 'minS', 'maxS', 'avgS']);
  });

  it('field kinds come from the schema: enums, booleans, integers, nullable subjects, the scene list', () => {
    const fields = new Map(layout.flatMap((s) => s.items).flatMap((i) => (i.kind === 'group' ? i.fields : i.rows.flatMap((r) => r.cells))).map((f) => [f.path, f]));
    expect(fields.get('behaviour')!.input).toBe('enum');
    expect(fields.get('behaviour')!.options).toEqual(['model', 'none', 'random']);
    expect(fields.get('scene')!.options).toEqual(SCENES);
    expect(fields.get('watchfulness.enabled')!.input).toBe('boolean');
    expect(fields.get('seed')!.input).toBe('integer');
    expect(fields.get('crowd.subjects')!.input).toBe('nullable-integer');
    expect(fields.get('walking.table.cars.look')!.input).toBe('number');
    expect(fields.get('walking.table.cars.look')!.max).toBe(1);
    expect(fields.get('profiles.preferences.shop')!.input).toBe('number');
    expect(fields.get('memory.spanS')!.doc!.unit).toBe('s');
  });
});
