/**
 * Writes data/schema/{config,trace,observations}.schema.json from the zod schemas.
 * Run: npx tsx src/trace/write-json-schemas.ts (tests/trace/json-schemas.test.ts checks they are up to date).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { jsonSchemaFiles } from './json-schemas';

const dir = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'data', 'schema');
mkdirSync(dir, { recursive: true });
for (const [name, text] of Object.entries(jsonSchemaFiles())) {
  writeFileSync(join(dir, name), text);
  process.stdout.write(`wrote data/schema/${name} (${text.length} bytes)\n`);
}
