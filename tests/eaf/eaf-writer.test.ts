import { describe, expect, it } from 'vitest';
import type { EafDocument } from '../../src/eaf/eaf-document';
import { readEaf } from '../../src/eaf/eaf-reader';
import { eafText } from '../../src/eaf/eaf-writer';
import { eafFormatProblems } from './eaf-format-rules';

/** A small document: one tier with a vocabulary, a symbolic child tier, a linked clip. */
function smallDoc(): EafDocument {
  return {
    format: '3.0',
    author: 'test <"&">',
    date: '1970-01-01T00:00:00Z',
    media: [{ url: 'file:///tmp/run%201.webm', mimeType: 'video/webm', relativeUrl: './run%201.webm', timeOriginMs: 250 }],
    properties: [['idle-gaze:situation', 'walking'], ['note', 'a < b & "c"']],
    timeSlots: [{ id: 'ts1', ms: 0 }, { id: 'ts2', ms: 1500 }, { id: 'ts3', ms: 1500 }, { id: 'ts4', ms: 2750 }],
    tiers: [
      { id: 'gaze-target@7', linguisticType: 'gaze-target', participant: '7', annotator: null, parent: null, annotations: [
        { kind: 'alignable', id: 'a1', slot1: 'ts1', slot2: 'ts2', value: 'ground', cveRef: 'cve_gt_ground' },
        { kind: 'alignable', id: 'a2', slot1: 'ts3', slot2: 'ts4', value: 'shops', cveRef: 'cve_gt_shops' },
      ] },
      { id: 'gaze-target-id@7', linguisticType: 'gaze-target-id', participant: '7', annotator: null, parent: 'gaze-target@7', annotations: [
        { kind: 'ref', id: 'a3', ref: 'a1', previous: null, value: 'ground', cveRef: null },
        { kind: 'ref', id: 'a4', ref: 'a2', previous: null, value: '<shop & "3">', cveRef: null },
      ] },
    ],
    linguisticTypes: [
      { id: 'gaze-target', timeAlignable: true, constraints: null, graphicReferences: false, vocabulary: 'gt' },
      { id: 'gaze-target-id', timeAlignable: false, constraints: 'Symbolic_Association', graphicReferences: false, vocabulary: null },
    ],
    vocabularies: [{ id: 'gt', description: 'targets', entries: [{ id: 'cve_gt_ground', value: 'ground', description: 'the ground' }, { id: 'cve_gt_shops', value: 'shops', description: null }] }],
  };
}

describe('eafParts / eafText: EAF 3.0 as ELAN reads it', () => {
  it('writes a document that follows the format and reads back to the same records (markup characters escaped)', () => {
    const doc = smallDoc();
    const text = eafText(doc);
    expect(eafFormatProblems(text)).toEqual([]);
    const back = readEaf(text);
    expect(back.tiers).toEqual(doc.tiers);
    expect(back.timeSlots).toEqual(doc.timeSlots);
    expect(back.media).toEqual(doc.media);
    expect(back.properties).toEqual(doc.properties);
    expect(back.linguisticTypes).toEqual(doc.linguisticTypes);
    expect(back.vocabularies).toEqual(doc.vocabularies);
    expect([back.author, back.format]).toEqual([doc.author, '3.0']);
    // Text never becomes markup: the value with < & " is character data.
    expect(text).toContain('<ANNOTATION_VALUE>&lt;shop &amp; &quot;3&quot;&gt;</ANNOTATION_VALUE>');
  });

  it('writes an empty time order as <TIME_ORDER/> and an empty tier as an empty element', () => {
    const doc = { ...smallDoc(), timeSlots: [], tiers: [{ id: 'observation@1', linguisticType: 'gaze-target', participant: '1', annotator: null, parent: null, annotations: [] }] };
    const text = eafText(doc);
    expect(text).toContain('<TIME_ORDER/>');
    expect(eafFormatProblems(text)).toEqual([]);
  });
});

describe("the tests' EAF 3.0 format check finds each kind of break", () => {
  const good = eafText(smallDoc());
  const cases: [string, string, RegExp][] = [
    ['a LINGUISTIC_TYPE before a TIER (schema order)', good.replace(/( {4}<TIER [\s\S]*?<\/TIER>\n)( {4}<TIER [\s\S]*?<\/TIER>\n)([\s\S]*?)( {4}<LINGUISTIC_TYPE [^\n]*\n)/, '$1$4$2$3'), /out of the schema's order/],
    ['a duplicate xsd:ID', good.replace('ANNOTATION_ID="a2"', 'ANNOTATION_ID="a1"'), /ID "a1" is used twice/],
    ['a reference to no slot', good.replace('TIME_SLOT_REF2="ts4"', 'TIME_SLOT_REF2="ts9"'), /TIME_SLOT_REF2="ts9" refers to no ID/],
    ['a value outside the vocabulary', good.replace('<ANNOTATION_VALUE>shops</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>shop</ANNOTATION_VALUE>'), /value "shop" of annotation a2 is not in its vocabulary gt/],
    ['overlapping annotations', good.replace('CVE_REF="cve_gt_shops" TIME_SLOT_REF1="ts3"', 'CVE_REF="cve_gt_shops" TIME_SLOT_REF1="ts1"'), /annotations a1 and a2 overlap/],
    ['slots out of time order', good.replace('TIME_VALUE="2750"', 'TIME_VALUE="1200"'), /comes after a later slot/],
    ['a missing required attribute', good.replace(/ MIME_TYPE="video\/webm"/, ''), /lacks the required attribute MIME_TYPE/],
    ['an unknown element', good.replace('</HEADER>', '<FOO/></HEADER>'), /<FOO> is not part of EAF 3.0|out of the schema's order/],
    ['a symbolic tier with alignable annotations and no parent', good.replace('<TIER LINGUISTIC_TYPE_REF="gaze-target" PARTICIPANT="7"', '<TIER LINGUISTIC_TYPE_REF="gaze-target-id" PARTICIPANT="7"'), /its type is Symbolic_Association; expected a PARENT_REF[\s\S]*ALIGNABLE_ANNOTATION on a Symbolic_Association tier; expected REF_ANNOTATION/],
    ['a CVE_REF to another entry', good.replace('CVE_REF="cve_gt_shops"', 'CVE_REF="cve_gt_ground"'), /has CVE_REF cve_gt_ground, not the entry of "shops"/],
    ['a bad date', good.replace('DATE="1970-01-01T00:00:00Z"', 'DATE="yesterday"'), /DATE="yesterday" is not a valid xsd:dateTime/],
  ];
  it.each(cases)('%s', (_what, text, message) => {
    expect(text).not.toBe(good);
    const problems = eafFormatProblems(text);
    expect(problems.join('\n')).toMatch(message);
  });
});
