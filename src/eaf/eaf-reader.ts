import { attr, childElements, parseXml, textContent, XmlError, type XmlElement } from '../io/xml-reader';
import type { EafAnnotation, EafDocument, EafLinguisticType, EafMedia, EafTier, EafTimeSlot, EafVocabulary } from './eaf-document';

/** A file that is not an EAF document this reader accepts; the message names the element, the id and what was expected. */
export class EafError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'EafError';
  }
}

/** Milliseconds per time unit of HEADER's TIME_UNITS (ELAN writes milliseconds; frames are EAF's other units). */
const UNIT_MS: Record<string, number> = { milliseconds: 1, 'PAL-frames': 40, 'NTSC-frames': 1001 / 30 };

/** Whether a FORMAT (or VERSION) is one this reader reads: 2.7 to 3.x (ELAN 4.1 onward, pympi, ...). */
function supportedFormat(f: string): boolean {
  const m = /^(\d+)\.(\d+)/.exec(f);
  if (!m) return false;
  const major = Number(m[1]);
  const minor = Number(m[2]);
  return (major === 2 && minor >= 7) || major === 3;
}

const req = (el: XmlElement, name: string, where: string): string => {
  const v = attr(el, name);
  if (v === undefined) throw new EafError(`${where}: <${el.name}> has no ${name}; expected one (EAF schema)`);
  return v;
};

/**
 * Reads the text of an EAF file as ELAN and the common libraries (pympi, ...) write it: formats
 * 2.7 to 3.0, controlled vocabularies in either layout (2.7's CV_ENTRY, 2.8's CV_ENTRY_ML with
 * CVE_VALUE), times in milliseconds (or PAL/NTSC frames, converted). Elements it does not need
 * (LICENSE, LOCALE, LEXICON_REF, REF_LINK_SET, EXTERNAL_REF, ...) are skipped. Throws EafError
 * (or XmlError for text that is not XML) naming what is wrong; an annotation that refers to a time
 * slot or an annotation the file does not define is refused with its tier and id.
 */
export function readEaf(text: string): EafDocument {
  let root: XmlElement;
  try {
    root = parseXml(text).root;
  } catch (e) {
    if (e instanceof XmlError) throw new EafError(`not well-formed XML: ${e.message}`);
    throw e;
  }
  if (root.name !== 'ANNOTATION_DOCUMENT') throw new EafError(`the root element is <${root.name}>; expected <ANNOTATION_DOCUMENT> (an ELAN .eaf file)`);
  const format = attr(root, 'FORMAT') ?? attr(root, 'VERSION') ?? '';
  if (!supportedFormat(format)) throw new EafError(`ANNOTATION_DOCUMENT FORMAT "${format}": expected an EAF format from 2.7 to 3.0 (open and save the file in a recent ELAN)`);
  const header = childElements(root, 'HEADER')[0];
  if (!header) throw new EafError('no <HEADER>; expected one (EAF schema)');
  const units = attr(header, 'TIME_UNITS') ?? 'milliseconds';
  const unitMs = UNIT_MS[units];
  if (unitMs === undefined) throw new EafError(`HEADER TIME_UNITS "${units}": expected milliseconds, PAL-frames or NTSC-frames`);
  const media: EafMedia[] = childElements(header, 'MEDIA_DESCRIPTOR').map((m) => {
    const origin = attr(m, 'TIME_ORIGIN');
    return { url: req(m, 'MEDIA_URL', 'HEADER'), mimeType: attr(m, 'MIME_TYPE') ?? '', relativeUrl: attr(m, 'RELATIVE_MEDIA_URL') ?? null, timeOriginMs: origin === undefined ? null : Number(origin) };
  });
  const properties: [string, string][] = childElements(header, 'PROPERTY').map((p) => [attr(p, 'NAME') ?? '', textContent(p)]);

  const order = childElements(root, 'TIME_ORDER')[0];
  if (!order) throw new EafError('no <TIME_ORDER>; expected one (EAF schema)');
  const timeSlots: EafTimeSlot[] = [];
  const slotIds = new Set<string>();
  for (const s of childElements(order, 'TIME_SLOT')) {
    const id = req(s, 'TIME_SLOT_ID', 'TIME_ORDER');
    if (slotIds.has(id)) throw new EafError(`TIME_SLOT ${id} is defined twice; expected unique TIME_SLOT_IDs`);
    slotIds.add(id);
    const raw = attr(s, 'TIME_VALUE');
    if (raw !== undefined && !/^\s*\d+(\.\d+)?\s*$/.test(raw)) throw new EafError(`TIME_SLOT ${id}: TIME_VALUE "${raw}" is not a time; expected a whole number of ${units}`);
    timeSlots.push({ id, ms: raw === undefined ? null : Number(raw) * unitMs });
  }

  const annotationIds = new Set<string>();
  const tiers: EafTier[] = [];
  const tierIds = new Set<string>();
  const refs: { tier: string; id: string; ref: string }[] = [];
  for (const t of childElements(root, 'TIER')) {
    const id = req(t, 'TIER_ID', 'TIER');
    if (tierIds.has(id)) throw new EafError(`tier "${id}" is defined twice; expected unique TIER_IDs`);
    tierIds.add(id);
    const where = `tier "${id}"`;
    const annotations: EafAnnotation[] = [];
    for (const wrap of childElements(t, 'ANNOTATION')) {
      const inner = childElements(wrap)[0];
      if (!inner) throw new EafError(`${where}: an empty <ANNOTATION>; expected ALIGNABLE_ANNOTATION or REF_ANNOTATION`);
      const aid = req(inner, 'ANNOTATION_ID', where);
      if (annotationIds.has(aid)) throw new EafError(`${where}: annotation ${aid} is defined twice; expected unique ANNOTATION_IDs`);
      annotationIds.add(aid);
      const valueEl = childElements(inner, 'ANNOTATION_VALUE')[0];
      const value = valueEl ? textContent(valueEl) : '';
      const cveRef = attr(inner, 'CVE_REF') ?? null;
      if (inner.name === 'ALIGNABLE_ANNOTATION') {
        const slot1 = req(inner, 'TIME_SLOT_REF1', `${where}, annotation ${aid}`);
        const slot2 = req(inner, 'TIME_SLOT_REF2', `${where}, annotation ${aid}`);
        for (const s of [slot1, slot2]) if (!slotIds.has(s)) throw new EafError(`${where}, annotation ${aid}: time slot ${s} is not defined in TIME_ORDER`);
        annotations.push({ kind: 'alignable', id: aid, slot1, slot2, value, cveRef });
      } else if (inner.name === 'REF_ANNOTATION') {
        const ref = req(inner, 'ANNOTATION_REF', `${where}, annotation ${aid}`);
        refs.push({ tier: id, id: aid, ref });
        annotations.push({ kind: 'ref', id: aid, ref, previous: attr(inner, 'PREVIOUS_ANNOTATION') ?? null, value, cveRef });
      } else {
        throw new EafError(`${where}: <${inner.name}> inside <ANNOTATION>; expected ALIGNABLE_ANNOTATION or REF_ANNOTATION`);
      }
    }
    tiers.push({
      id,
      linguisticType: req(t, 'LINGUISTIC_TYPE_REF', where),
      participant: attr(t, 'PARTICIPANT') ?? null,
      annotator: attr(t, 'ANNOTATOR') ?? null,
      parent: attr(t, 'PARENT_REF') ?? null,
      annotations,
    });
  }
  for (const r of refs) if (!annotationIds.has(r.ref)) throw new EafError(`tier "${r.tier}", annotation ${r.id}: ANNOTATION_REF ${r.ref} is not an annotation of the file`);
  for (const t of tiers) if (t.parent !== null && !tierIds.has(t.parent)) throw new EafError(`tier "${t.id}": PARENT_REF "${t.parent}" is not a tier of the file`);

  const bool = (v: string | undefined, dflt: boolean) => (v === undefined ? dflt : v === 'true' || v === '1');
  const linguisticTypes: EafLinguisticType[] = childElements(root, 'LINGUISTIC_TYPE').map((l) => ({
    id: req(l, 'LINGUISTIC_TYPE_ID', 'LINGUISTIC_TYPE'),
    timeAlignable: bool(attr(l, 'TIME_ALIGNABLE'), true),
    constraints: attr(l, 'CONSTRAINTS') ?? null,
    graphicReferences: bool(attr(l, 'GRAPHIC_REFERENCES'), false),
    vocabulary: attr(l, 'CONTROLLED_VOCABULARY_REF') ?? null,
  }));
  const types = new Set(linguisticTypes.map((l) => l.id));
  for (const t of tiers) if (!types.has(t.linguisticType)) throw new EafError(`tier "${t.id}": LINGUISTIC_TYPE_REF "${t.linguisticType}" is not a LINGUISTIC_TYPE of the file`);

  const vocabularies: EafVocabulary[] = childElements(root, 'CONTROLLED_VOCABULARY').map((cv) => {
    const id = req(cv, 'CV_ID', 'CONTROLLED_VOCABULARY');
    const descEl = childElements(cv, 'DESCRIPTION')[0];
    const description = descEl ? textContent(descEl) : (attr(cv, 'DESCRIPTION') ?? null);
    const entries = [
      // EAF 2.7: <CV_ENTRY DESCRIPTION="...">value</CV_ENTRY>
      ...childElements(cv, 'CV_ENTRY').map((e, i) => ({ id: attr(e, 'CVE_ID') ?? `${id}-${i + 1}`, value: textContent(e), description: attr(e, 'DESCRIPTION') ?? null })),
      // EAF 2.8 and 3.0: <CV_ENTRY_ML CVE_ID="..."><CVE_VALUE LANG_REF="..." DESCRIPTION="...">value</CVE_VALUE>...</CV_ENTRY_ML>
      ...childElements(cv, 'CV_ENTRY_ML').flatMap((e) => {
        const eid = req(e, 'CVE_ID', `CONTROLLED_VOCABULARY ${id}`);
        return childElements(e, 'CVE_VALUE').map((v) => ({ id: eid, value: textContent(v), description: attr(v, 'DESCRIPTION') ?? null }));
      }),
    ];
    return { id, description, entries };
  });
  return { format, author: attr(root, 'AUTHOR') ?? '', date: attr(root, 'DATE') ?? '', media, properties, timeSlots, tiers, linguisticTypes, vocabularies };
}
