import { z } from 'zod';
import { observedTablesSchema } from '../observe/observed-tables';
import { simConfigSchema } from '../sim/config/config-schema';
import { traceSchema } from './trace-format';

/**
 * The published JSON Schemas (draft 2020-12), generated from the zod schemas so that they cannot
 * drift: data/schema/config.schema.json, trace.schema.json and observations.schema.json (the
 * observed-tables format of data/paper and `npm run observe --json`). Refinements that JSON
 * Schema cannot express (min <= max, increasing times, consistent shares) are checked by the zod
 * validators only.
 */
export function jsonSchemas(): { 'config.schema.json': unknown; 'trace.schema.json': unknown; 'observations.schema.json': unknown } {
  const config = { $id: 'https://idle-gaze-sandbox.local/schema/config.schema.json', title: 'Idle gaze sandbox configuration', ...z.toJSONSchema(simConfigSchema, { target: 'draft-2020-12' }) };
  const trace = { $id: 'https://idle-gaze-sandbox.local/schema/trace.schema.json', title: 'Idle gaze sandbox trace (idle-gaze-trace v1)', ...z.toJSONSchema(traceSchema, { target: 'draft-2020-12' }) };
  const observations = { $id: 'https://idle-gaze-sandbox.local/schema/observations.schema.json', title: 'Idle gaze sandbox observed tables (idle-gaze-observations v1)', ...z.toJSONSchema(observedTablesSchema, { target: 'draft-2020-12' }) };
  return { 'config.schema.json': config, 'trace.schema.json': trace, 'observations.schema.json': observations };
}

/** The text of each schema file as committed: pretty JSON with a final newline. */
export function jsonSchemaFiles(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, schema] of Object.entries(jsonSchemas())) out[name] = `${JSON.stringify(schema, null, 2)}\n`;
  return out;
}
