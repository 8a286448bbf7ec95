/**
 * Writes the ELAN templates of the annotation scheme, data/annotation/idle-gaze-waiting.etf and
 * idle-gaze-walking.etf. Run: npm run templates (tests/eaf/scheme-template.test.ts checks they are up to date).
 */
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { eafText } from './eaf-writer';
import { schemeTemplate } from './scheme-template';

const dir = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'data', 'annotation');
for (const situation of ['waiting', 'walking'] as const) {
  const text = eafText(schemeTemplate(situation));
  writeFileSync(join(dir, `idle-gaze-${situation}.etf`), text);
  process.stdout.write(`wrote data/annotation/idle-gaze-${situation}.etf (${text.length} bytes)\n`);
}
