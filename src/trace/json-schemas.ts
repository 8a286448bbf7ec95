import { z } from 'zod';
import { simConfigSchema } from '../sim/config/config-schema';
import { traceSchema } from './trace-format';

/**
 * The published JSON Schemas (draft 2020-12), generated from the zod schemas so that they cannot
 * drift: data/schema/config.schema.json and data/schema/trace.schema.json. Refinements that JSON
 * Schema cannot express (min <= max, increasing times) are checked by the zod validators only.
 */
export function jsonSchemas(): { 'config.schema.json': unknown; 'trace.schema.json': unknown } {
  const config = { $id: 'https://idle-gaze-sandbox.local/schema/config.schema.json', title: 'Idle gaze sandbox configuration', ...z.toJSONSchema(simConfigSchema, { target: 'draft-2020-12' }) };
  const trace = { $id: 'https://idle-gaze-sandbox.local/schema/trace.schema.json', title: 'Idle gaze sandbox trace (idle-gaze-trace v1)', ...z.toJSONSchema(traceSchema, { target: 'draft-2020-12' }) };
  return { 'config.schema.json': config, 'trace.schema.json': trace };
}

/** The text of each schema file as committed: pretty JSON with a final newline. */
export function jsonSchemaFiles(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, schema] of Object.entries(jsonSchemas())) out[name] = `${JSON.stringify(schema, null, 2)}\n`;
  return out;
}
