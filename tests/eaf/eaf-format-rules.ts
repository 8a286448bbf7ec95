import { attr, attrEntries, childElements, parseXml, textContent, type XmlElement } from '../../src/io/xml-reader';

/**
 * The tests' own check of an EAF 3.0 file against ELAN's format, independent of src/eaf's reader:
 * the content model of ELAN's schema (EAFv3.0.xsd: which elements, in which order, how many,
 * which attributes, required or not, of which type), its identity constraints (xsd:ID values
 * unique in the file, every IDREF and key reference resolved), and the rules ELAN's format
 * documentation adds ("EAF Annotation Format", The Language Archive): time slots in time order,
 * annotations of a tier not overlapping and ending after they start, symbolic-association tiers
 * referring one to one to their parent's annotations, values of a tier with a controlled
 * vocabulary taken from it. Returns every problem found (empty: the file follows the format).
 */

type Count = '1' | '?' | '*' | '+';
interface ElementRule {
  /** Children in schema order; a choice group is a list of names of which exactly one occurs. */
  children: ([string, Count] | { choice: string[] })[];
  text?: boolean;
  attrs: Record<string, { required?: boolean; type?: 'ID' | 'IDREF' | 'unsignedInt' | 'long' | 'boolean' | 'dateTime' | 'anyURI' | 'NCName'; values?: string[] }>;
}

const ANNOTATION_ATTRS: ElementRule['attrs'] = { ANNOTATION_ID: { required: true, type: 'ID' }, EXT_REF: {}, LANG_REF: { type: 'IDREF' }, CVE_REF: {} };
const STEREOTYPES = ['Time_Subdivision', 'Symbolic_Subdivision', 'Symbolic_Association', 'Included_In'];

const RULES: Record<string, ElementRule> = {
  ANNOTATION_DOCUMENT: {
    children: [['LICENSE', '*'], ['HEADER', '1'], ['TIME_ORDER', '1'], ['TIER', '*'], ['LINGUISTIC_TYPE', '*'], ['LOCALE', '*'], ['LANGUAGE', '*'], ['CONSTRAINT', '*'], ['CONTROLLED_VOCABULARY', '*'], ['LEXICON_REF', '*'], ['REF_LINK_SET', '*'], ['EXTERNAL_REF', '*']],
    attrs: { DATE: { required: true, type: 'dateTime' }, AUTHOR: { required: true }, VERSION: { required: true }, FORMAT: {}, 'xmlns:xsi': {}, 'xsi:noNamespaceSchemaLocation': { type: 'anyURI' } },
  },
  LICENSE: { children: [], text: true, attrs: { LICENSE_URL: { type: 'anyURI' } } },
  HEADER: { children: [['MEDIA_DESCRIPTOR', '*'], ['LINKED_FILE_DESCRIPTOR', '*'], ['PROPERTY', '*']], attrs: { MEDIA_FILE: {}, TIME_UNITS: { values: ['milliseconds', 'NTSC-frames', 'PAL-frames'] } } },
  MEDIA_DESCRIPTOR: { children: [], attrs: { MEDIA_URL: { required: true, type: 'anyURI' }, RELATIVE_MEDIA_URL: { type: 'anyURI' }, MIME_TYPE: { required: true }, TIME_ORIGIN: { type: 'long' }, EXTRACTED_FROM: { type: 'anyURI' } } },
  LINKED_FILE_DESCRIPTOR: { children: [], attrs: { LINK_URL: { required: true, type: 'anyURI' }, RELATIVE_LINK_URL: { type: 'anyURI' }, MIME_TYPE: { required: true }, TIME_ORIGIN: { type: 'long' }, ASSOCIATED_WITH: { type: 'anyURI' } } },
  PROPERTY: { children: [], text: true, attrs: { NAME: {} } },
  TIME_ORDER: { children: [['TIME_SLOT', '*']], attrs: {} },
  TIME_SLOT: { children: [], attrs: { TIME_SLOT_ID: { required: true, type: 'ID' }, TIME_VALUE: { type: 'unsignedInt' } } },
  TIER: { children: [['ANNOTATION', '*']], attrs: { TIER_ID: { required: true }, PARTICIPANT: {}, ANNOTATOR: {}, LINGUISTIC_TYPE_REF: { required: true }, DEFAULT_LOCALE: {}, PARENT_REF: {}, EXT_REF: {}, LANG_REF: { type: 'IDREF' } } },
  ANNOTATION: { children: [{ choice: ['ALIGNABLE_ANNOTATION', 'REF_ANNOTATION'] }], attrs: {} },
  ALIGNABLE_ANNOTATION: { children: [['ANNOTATION_VALUE', '1']], attrs: { ...ANNOTATION_ATTRS, TIME_SLOT_REF1: { required: true, type: 'IDREF' }, TIME_SLOT_REF2: { required: true, type: 'IDREF' }, SVG_REF: {} } },
  REF_ANNOTATION: { children: [['ANNOTATION_VALUE', '1']], attrs: { ...ANNOTATION_ATTRS, ANNOTATION_REF: { required: true, type: 'IDREF' }, PREVIOUS_ANNOTATION: { type: 'IDREF' } } },
  ANNOTATION_VALUE: { children: [], text: true, attrs: {} },
  LINGUISTIC_TYPE: { children: [], attrs: { LINGUISTIC_TYPE_ID: { required: true }, TIME_ALIGNABLE: { type: 'boolean' }, CONSTRAINTS: { type: 'IDREF' }, GRAPHIC_REFERENCES: { type: 'boolean' }, CONTROLLED_VOCABULARY_REF: {}, EXT_REF: {}, LEXICON_REF: {} } },
  LOCALE: { children: [], attrs: { LANGUAGE_CODE: { required: true }, COUNTRY_CODE: {}, VARIANT: {} } },
  LANGUAGE: { children: [], attrs: { LANG_ID: { required: true, type: 'ID' }, LANG_DEF: { type: 'anyURI' }, LANG_LABEL: {} } },
  CONSTRAINT: { children: [], attrs: { STEREOTYPE: { required: true, type: 'ID', values: STEREOTYPES }, DESCRIPTION: {} } },
  CONTROLLED_VOCABULARY: { children: [['DESCRIPTION', '*'], ['CV_ENTRY_ML', '*']], attrs: { CV_ID: { required: true }, EXT_REF: {} } },
  DESCRIPTION: { children: [], text: true, attrs: { LANG_REF: { required: true, type: 'IDREF' } } },
  CV_ENTRY_ML: { children: [['CVE_VALUE', '+']], attrs: { CVE_ID: { required: true }, EXT_REF: {} } },
  CVE_VALUE: { children: [], text: true, attrs: { LANG_REF: { required: true, type: 'IDREF' }, DESCRIPTION: {} } },
};

const NCNAME = /^[A-Za-z_][-A-Za-z0-9._]*$/;
const DATE_TIME = /^-?\d{4,}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?(Z|[+-]\d{2}:\d{2})?$/;

function typeOk(type: NonNullable<ElementRule['attrs'][string]['type']>, v: string): boolean {
  switch (type) {
    case 'ID':
    case 'IDREF':
    case 'NCName':
      return NCNAME.test(v);
    case 'unsignedInt':
      return /^\d+$/.test(v) && Number(v) <= 4294967295;
    case 'long':
      return /^-?\d+$/.test(v);
    case 'boolean':
      return ['true', 'false', '1', '0'].includes(v);
    case 'dateTime':
      return DATE_TIME.test(v);
    case 'anyURI':
      return !/\s/.test(v.trim()) || v === '';
  }
}

/** Checks an element and its subtree against the content model; pushes problems, collects IDs and IDREFs. */
function checkElement(el: XmlElement, path: string, problems: string[], ids: Map<string, string>, idrefs: { path: string; name: string; value: string }[]): void {
  const rule = RULES[el.name];
  if (!rule) {
    problems.push(`${path}: element <${el.name}> is not part of EAF 3.0`);
    return;
  }
  for (const [name, value] of attrEntries(el)) {
    const spec = rule.attrs[name];
    if (!spec) {
      problems.push(`${path}: attribute ${name} is not allowed on <${el.name}>`);
      continue;
    }
    if (spec.type && !typeOk(spec.type, value)) problems.push(`${path}: ${name}="${value}" is not a valid xsd:${spec.type}`);
    if (spec.values && !spec.values.includes(value)) problems.push(`${path}: ${name}="${value}"; expected one of ${spec.values.join(', ')}`);
    if (spec.type === 'ID') {
      if (ids.has(value)) problems.push(`${path}: ID "${value}" is used twice (also at ${ids.get(value)}); xsd:ID values are unique in a document`);
      ids.set(value, path);
    }
    if (spec.type === 'IDREF') idrefs.push({ path, name, value });
  }
  for (const [name, spec] of Object.entries(rule.attrs)) if (spec.required && attr(el, name) === undefined) problems.push(`${path}: <${el.name}> lacks the required attribute ${name}`);
  if (!rule.text && textContent(el).trim() !== '') problems.push(`${path}: <${el.name}> holds text; expected elements only`);
  const kids = childElements(el);
  let k = 0;
  for (const part of rule.children) {
    if ('choice' in part) {
      if (k < kids.length && part.choice.includes(kids[k]!.name)) k++;
      else problems.push(`${path}: expected one of ${part.choice.join(', ')} at child ${k + 1}`);
      continue;
    }
    const [name, count] = part;
    let n = 0;
    while (k < kids.length && kids[k]!.name === name) {
      k++;
      n++;
    }
    if ((count === '1' || count === '+') && n === 0) problems.push(`${path}: <${el.name}> lacks <${name}>`);
    if ((count === '1' || count === '?') && n > 1) problems.push(`${path}: <${el.name}> has ${n} <${name}>; expected at most one`);
  }
  if (k < kids.length) problems.push(`${path}: <${kids[k]!.name}> is out of the schema's order (or not allowed) in <${el.name}>`);
  const seen = new Map<string, number>();
  for (const c of kids) {
    const i = (seen.get(c.name) ?? 0) + 1;
    seen.set(c.name, i);
    checkElement(c, `${path}/${c.name}[${i}]`, problems, ids, idrefs);
  }
}

/** Every way an EAF text breaks the EAF 3.0 format (empty when it follows it). */
export function eafFormatProblems(text: string): string[] {
  const problems: string[] = [];
  const root = parseXml(text).root;
  if (root.name !== 'ANNOTATION_DOCUMENT') return [`root element <${root.name}>; expected <ANNOTATION_DOCUMENT>`];
  const ids = new Map<string, string>();
  const idrefs: { path: string; name: string; value: string }[] = [];
  checkElement(root, '/ANNOTATION_DOCUMENT', problems, ids, idrefs);
  for (const r of idrefs) if (!ids.has(r.value)) problems.push(`${r.path}: ${r.name}="${r.value}" refers to no ID of the document`);

  // Keys and key references of the schema.
  const unique = (what: string, values: string[]) => {
    const s = new Set<string>();
    for (const v of values) {
      if (s.has(v)) problems.push(`${what} "${v}" is defined twice`);
      s.add(v);
    }
    return s;
  };
  const tiers = childElements(root, 'TIER');
  const types = childElements(root, 'LINGUISTIC_TYPE');
  const cvs = childElements(root, 'CONTROLLED_VOCABULARY');
  const tierIds = unique('TIER_ID', tiers.map((t) => attr(t, 'TIER_ID') ?? ''));
  const typeIds = unique('LINGUISTIC_TYPE_ID', types.map((t) => attr(t, 'LINGUISTIC_TYPE_ID') ?? ''));
  const cvIds = unique('CV_ID', cvs.map((c) => attr(c, 'CV_ID') ?? ''));
  const cvValues = new Map<string, Map<string, string>>();
  for (const cv of cvs) {
    const entries = new Map<string, string>();
    const eids = unique(`CVE_ID in ${attr(cv, 'CV_ID')}`, childElements(cv, 'CV_ENTRY_ML').map((e) => attr(e, 'CVE_ID') ?? ''));
    void eids;
    for (const e of childElements(cv, 'CV_ENTRY_ML')) for (const v of childElements(e, 'CVE_VALUE')) entries.set(textContent(v), attr(e, 'CVE_ID') ?? '');
    cvValues.set(attr(cv, 'CV_ID') ?? '', entries);
  }
  for (const t of types) {
    const cv = attr(t, 'CONTROLLED_VOCABULARY_REF');
    if (cv !== undefined && !cvIds.has(cv)) problems.push(`LINGUISTIC_TYPE ${attr(t, 'LINGUISTIC_TYPE_ID')}: CONTROLLED_VOCABULARY_REF "${cv}" is no CV_ID`);
  }
  // Time order: slots with a value in non-decreasing time.
  const slotMs = new Map<string, number | null>();
  let last = -1;
  for (const s of childElements(childElements(root, 'TIME_ORDER')[0] ?? root, 'TIME_SLOT')) {
    const v = attr(s, 'TIME_VALUE');
    const ms = v === undefined ? null : Number(v);
    slotMs.set(attr(s, 'TIME_SLOT_ID') ?? '', ms);
    if (ms !== null) {
      if (ms < last) problems.push(`TIME_SLOT ${attr(s, 'TIME_SLOT_ID')} (${ms} ms) comes after a later slot (${last} ms); expected time order`);
      last = ms;
    }
  }
  const annotationTier = new Map<string, string>();
  for (const t of tiers) for (const a of childElements(t, 'ANNOTATION')) for (const x of childElements(a)) annotationTier.set(attr(x, 'ANNOTATION_ID') ?? '', attr(t, 'TIER_ID') ?? '');
  for (const t of tiers) {
    const id = attr(t, 'TIER_ID') ?? '';
    const typeRef = attr(t, 'LINGUISTIC_TYPE_REF') ?? '';
    if (!typeIds.has(typeRef)) problems.push(`TIER ${id}: LINGUISTIC_TYPE_REF "${typeRef}" is no LINGUISTIC_TYPE_ID`);
    const parent = attr(t, 'PARENT_REF');
    if (parent !== undefined && !tierIds.has(parent)) problems.push(`TIER ${id}: PARENT_REF "${parent}" is no TIER_ID`);
    const type = types.find((x) => attr(x, 'LINGUISTIC_TYPE_ID') === typeRef);
    const stereotype = type ? attr(type, 'CONSTRAINTS') : undefined;
    const cv = type ? attr(type, 'CONTROLLED_VOCABULARY_REF') : undefined;
    const anns = childElements(t, 'ANNOTATION').map((a) => childElements(a)[0]).filter((x): x is XmlElement => x !== undefined);
    if (stereotype === 'Symbolic_Association' || stereotype === 'Symbolic_Subdivision') {
      if (parent === undefined) problems.push(`TIER ${id}: its type is ${stereotype}; expected a PARENT_REF`);
      const refs = new Set<string>();
      for (const a of anns) {
        if (a.name !== 'REF_ANNOTATION') problems.push(`TIER ${id}: ${a.name} on a ${stereotype} tier; expected REF_ANNOTATION`);
        const ref = attr(a, 'ANNOTATION_REF') ?? '';
        if (annotationTier.get(ref) !== parent) problems.push(`TIER ${id}: annotation ${attr(a, 'ANNOTATION_ID')} refers to ${ref}, not an annotation of the parent tier ${parent}`);
        if (stereotype === 'Symbolic_Association' && refs.has(ref)) problems.push(`TIER ${id}: two annotations refer to ${ref}; Symbolic_Association is one to one`);
        refs.add(ref);
      }
    } else {
      const spans: [number, number, string][] = [];
      for (const a of anns) {
        if (a.name !== 'ALIGNABLE_ANNOTATION') {
          problems.push(`TIER ${id}: ${a.name} on an independent time-alignable tier; expected ALIGNABLE_ANNOTATION`);
          continue;
        }
        const s = slotMs.get(attr(a, 'TIME_SLOT_REF1') ?? '');
        const e = slotMs.get(attr(a, 'TIME_SLOT_REF2') ?? '');
        if (s === undefined || e === undefined || s === null || e === null) {
          problems.push(`TIER ${id}: annotation ${attr(a, 'ANNOTATION_ID')} has an unaligned or unknown slot on an independent tier`);
          continue;
        }
        if (!(e > s)) problems.push(`TIER ${id}: annotation ${attr(a, 'ANNOTATION_ID')} ends at ${e} ms, not after its start ${s} ms`);
        spans.push([s, e, attr(a, 'ANNOTATION_ID') ?? '']);
      }
      spans.sort((x, y) => x[0] - y[0]);
      for (let i = 1; i < spans.length; i++) if (spans[i]![0] < spans[i - 1]![1]) problems.push(`TIER ${id}: annotations ${spans[i - 1]![2]} and ${spans[i]![2]} overlap`);
    }
    if (cv !== undefined) {
      const entries = cvValues.get(cv) ?? new Map<string, string>();
      for (const a of anns) {
        const v = textContent(childElements(a, 'ANNOTATION_VALUE')[0] ?? a);
        if (!entries.has(v)) problems.push(`TIER ${id}: value "${v}" of annotation ${attr(a, 'ANNOTATION_ID')} is not in its vocabulary ${cv}`);
        const ref = attr(a, 'CVE_REF');
        if (ref !== undefined && entries.get(v) !== ref) problems.push(`TIER ${id}: annotation ${attr(a, 'ANNOTATION_ID')} has CVE_REF ${ref}, not the entry of "${v}" (${entries.get(v)})`);
      }
    }
  }
  return problems;
}
