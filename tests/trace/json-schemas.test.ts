import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import Ajv2020 from 'ajv/dist/2020';
import { describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import { jsonSchemaFiles, jsonSchemas } from '../../src/trace/json-schemas';
import { syntheticTrace } from './synthetic-trace';

const root = join(__dirname, '..', '..');

describe('published JSON Schemas (data/schema)', () => {
  for (const [name, text] of Object.entries(jsonSchemaFiles())) {
    it(`${name} is up to date with the zod schema (regenerate: npx tsx src/trace/write-json-schemas.ts)`, () => {
      expect(readFileSync(join(root, 'data', 'schema', name), 'utf8')).toBe(text);
    });
  }

  const ajv = new Ajv2020({ allErrors: true, strict: false });
  const schemas = jsonSchemas();
  const validTrace = ajv.compile(schemas['trace.schema.json'] as object);
  const validConfig = ajv.compile(schemas['config.schema.json'] as object);

  it("the observations schema accepts the paper's observed tables and refuses a cell without its share", () => {
    const valid = ajv.compile(schemas['observations.schema.json'] as object);
    for (const f of ['study1.json', 'study2.json']) {
      const o = JSON.parse(readFileSync(join(root, 'data', 'paper', f), 'utf8'));
      expect(valid(o), JSON.stringify(valid.errors)).toBe(true);
    }
    const o = JSON.parse(readFileSync(join(root, 'data', 'paper', 'study1.json'), 'utf8'));
    delete o.table1.cells[0].share;
    expect(valid(o)).toBe(false);
  });

  it('the trace schema accepts a valid trace and the config schema the defaults', () => {
    expect(validTrace(syntheticTrace()), JSON.stringify(validTrace.errors)).toBe(true);
    expect(validConfig(defaultConfig()), JSON.stringify(validConfig.errors)).toBe(true);
  });

  it('the trace schema rejects a gaze with an unknown direction and a missing field', () => {
    const t = JSON.parse(JSON.stringify(syntheticTrace()));
    t.gazes[0].direction = 'up';
    delete t.blinks[0].cause;
    expect(validTrace(t)).toBe(false);
    const paths = (validTrace.errors ?? []).map((e) => e.instancePath);
    expect(paths).toContain('/gazes/0/direction');
    expect(paths).toContain('/blinks/0');
  });
});
