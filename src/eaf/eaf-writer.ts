import { xmlEscape } from '../io/xml-escape';
import { EAF_CONSTRAINTS, type EafDocument } from './eaf-document';

/** ELAN's EAF 3.0 schema location, written in every file. */
export const EAF_SCHEMA_LOCATION = 'http://www.mpi.nl/tools/elan/EAFv3.0.xsd';
/** The one language of the vocabularies' descriptions (ISO 639-3 English, as ELAN writes it). */
export const EAF_LANGUAGE = { id: 'eng', def: 'http://cdb.iso.org/lg/CDB-00138502-001', label: 'English (eng)' } as const;

const a = (name: string, value: string | number | boolean) => ` ${name}="${xmlEscape(String(value))}"`;
const opt = (name: string, value: string | number | null) => (value === null ? '' : a(name, value));

/**
 * An EAF 3.0 document as text pieces (for chunked Blob building and streaming to a file), in the
 * element order of ELAN's schema: HEADER (media descriptors, properties), TIME_ORDER, the TIERs,
 * the LINGUISTIC_TYPEs, one LANGUAGE, the four CONSTRAINTs, the CONTROLLED_VOCABULARYs (a
 * DESCRIPTION and one CV_ENTRY_ML with one CVE_VALUE per entry). Every value is XML-escaped.
 * The document is written as given: src/eaf/trace-to-eaf.ts builds one that follows the schema's
 * rules (unique ids, slots in time order, references that resolve).
 */
export function* eafParts(doc: EafDocument): Generator<string> {
  yield '<?xml version="1.0" encoding="UTF-8"?>\n';
  yield `<ANNOTATION_DOCUMENT${a('AUTHOR', doc.author)}${a('DATE', doc.date)}${a('FORMAT', '3.0')}${a('VERSION', '3.0')}${a('xmlns:xsi', 'http://www.w3.org/2001/XMLSchema-instance')}${a('xsi:noNamespaceSchemaLocation', EAF_SCHEMA_LOCATION)}>\n`;
  yield `    <HEADER${a('MEDIA_FILE', '')}${a('TIME_UNITS', 'milliseconds')}>\n`;
  for (const m of doc.media) yield `        <MEDIA_DESCRIPTOR${a('MEDIA_URL', m.url)}${a('MIME_TYPE', m.mimeType)}${opt('RELATIVE_MEDIA_URL', m.relativeUrl)}${opt('TIME_ORIGIN', m.timeOriginMs)}/>\n`;
  for (const [name, value] of doc.properties) yield `        <PROPERTY${a('NAME', name)}>${xmlEscape(value)}</PROPERTY>\n`;
  yield '    </HEADER>\n';
  if (doc.timeSlots.length === 0) yield '    <TIME_ORDER/>\n';
  else {
    yield '    <TIME_ORDER>\n';
    for (const s of doc.timeSlots) yield `        <TIME_SLOT${a('TIME_SLOT_ID', s.id)}${opt('TIME_VALUE', s.ms)}/>\n`;
    yield '    </TIME_ORDER>\n';
  }
  for (const t of doc.tiers) {
    const head = `    <TIER${a('LINGUISTIC_TYPE_REF', t.linguisticType)}${opt('PARENT_REF', t.parent)}${opt('PARTICIPANT', t.participant)}${opt('ANNOTATOR', t.annotator)}${a('TIER_ID', t.id)}`;
    if (t.annotations.length === 0) {
      yield `${head}/>\n`;
      continue;
    }
    yield `${head}>\n`;
    for (const n of t.annotations) {
      const value = `<ANNOTATION_VALUE>${xmlEscape(n.value)}</ANNOTATION_VALUE>`;
      if (n.kind === 'alignable') {
        yield `        <ANNOTATION>\n            <ALIGNABLE_ANNOTATION${a('ANNOTATION_ID', n.id)}${opt('CVE_REF', n.cveRef)}${a('TIME_SLOT_REF1', n.slot1)}${a('TIME_SLOT_REF2', n.slot2)}>\n                ${value}\n            </ALIGNABLE_ANNOTATION>\n        </ANNOTATION>\n`;
      } else {
        yield `        <ANNOTATION>\n            <REF_ANNOTATION${a('ANNOTATION_ID', n.id)}${opt('CVE_REF', n.cveRef)}${a('ANNOTATION_REF', n.ref)}${opt('PREVIOUS_ANNOTATION', n.previous)}>\n                ${value}\n            </REF_ANNOTATION>\n        </ANNOTATION>\n`;
      }
    }
    yield '    </TIER>\n';
  }
  for (const l of doc.linguisticTypes) {
    yield `    <LINGUISTIC_TYPE${opt('CONSTRAINTS', l.constraints)}${opt('CONTROLLED_VOCABULARY_REF', l.vocabulary)}${a('GRAPHIC_REFERENCES', l.graphicReferences)}${a('LINGUISTIC_TYPE_ID', l.id)}${a('TIME_ALIGNABLE', l.timeAlignable)}/>\n`;
  }
  yield `    <LANGUAGE${a('LANG_DEF', EAF_LANGUAGE.def)}${a('LANG_ID', EAF_LANGUAGE.id)}${a('LANG_LABEL', EAF_LANGUAGE.label)}/>\n`;
  for (const c of EAF_CONSTRAINTS) yield `    <CONSTRAINT${a('DESCRIPTION', c.description)}${a('STEREOTYPE', c.stereotype)}/>\n`;
  for (const v of doc.vocabularies) {
    yield `    <CONTROLLED_VOCABULARY${a('CV_ID', v.id)}>\n`;
    if (v.description !== null) yield `        <DESCRIPTION${a('LANG_REF', EAF_LANGUAGE.id)}>${xmlEscape(v.description)}</DESCRIPTION>\n`;
    for (const e of v.entries) {
      yield `        <CV_ENTRY_ML${a('CVE_ID', e.id)}>\n            <CVE_VALUE${opt('DESCRIPTION', e.description)}${a('LANG_REF', EAF_LANGUAGE.id)}>${xmlEscape(e.value)}</CVE_VALUE>\n        </CV_ENTRY_ML>\n`;
    }
    yield '    </CONTROLLED_VOCABULARY>\n';
  }
  yield '</ANNOTATION_DOCUMENT>\n';
}

/** The whole document as one string (small documents and tests). */
export function eafText(doc: EafDocument): string {
  let s = '';
  for (const p of eafParts(doc)) s += p;
  return s;
}
