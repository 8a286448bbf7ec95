import docsJson from '../../data/config-docs.json';

/** Where a default value comes from (data/README.md): the paper, a named outside source, or our assumption. */
export type DocSource = 'paper' | 'outside' | 'assumption';

/** Documentation of one configuration leaf: unit, source and a one-line note (data/config-docs.json). */
export interface FieldDoc {
  unit: string;
  source: DocSource;
  note: string;
}

const SOURCES: readonly DocSource[] = ['paper', 'outside', 'assumption'];

/** Checks and returns the docs map of a config-docs file; throws naming the first bad entry. */
export function parseConfigDocs(json: unknown): Record<string, FieldDoc> {
  const fields = (json as { fields?: unknown })?.fields;
  if (fields === null || typeof fields !== 'object') throw new Error('config-docs: expected an object with "fields"');
  const out: Record<string, FieldDoc> = {};
  for (const [path, d] of Object.entries(fields as Record<string, unknown>)) {
    const doc = d as Partial<FieldDoc>;
    if (typeof doc?.unit !== 'string' || typeof doc.note !== 'string' || !SOURCES.includes(doc.source as DocSource)) {
      throw new Error(`config-docs: ${path}: expected { unit: string, source: paper|outside|assumption, note: string }`);
    }
    out[path] = { unit: doc.unit, source: doc.source as DocSource, note: doc.note };
  }
  return out;
}

/** The docs of every configuration leaf, from data/config-docs.json. */
export const CONFIG_DOCS: Readonly<Record<string, FieldDoc>> = parseConfigDocs(docsJson);

/** Tooltip text of a field: note, unit and source on separate lines. */
export function tooltipOf(path: string, doc: FieldDoc | undefined): string {
  if (!doc) return `${path} (undocumented)`;
  const unit = doc.unit === 'none' ? '' : `Unit: ${doc.unit}\n`;
  const src = doc.source === 'paper' ? 'the paper (Cafaro et al.)' : doc.source === 'outside' ? 'an outside source' : 'our assumption';
  return `${doc.note}\n${unit}Default from: ${src}\n(${path})`;
}
