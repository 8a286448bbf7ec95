import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { EafError, readEaf } from '../../src/eaf/eaf-reader';

const fixture = (name: string) => readFileSync(join(__dirname, '..', 'fixtures', 'eaf', name), 'utf8');

describe('readEaf: EAF as ELAN and the common libraries write it (2.7 to 3.0)', () => {
  it('reads ELAN 3.0: media, properties, slots, alignable and symbolic tiers, CV_ENTRY_ML vocabularies', () => {
    const d = readEaf(fixture('waiting-elan-3.0.eaf'));
    expect(d.format).toBe('3.0');
    expect(d.media).toEqual([{ url: 'file:///home/annotator/videos/stop-2024-05-02.mp4', mimeType: 'video/mp4', relativeUrl: './stop-2024-05-02.mp4', timeOriginMs: null }]);
    expect(d.properties.find(([k]) => k === 'URN')).toBeTruthy();
    const gaze = d.tiers.find((t) => t.id === 'gaze-target@A')!;
    expect([gaze.linguisticType, gaze.participant, gaze.annotations.length]).toEqual(['gaze-target', 'A', 6]);
    const ids = d.tiers.find((t) => t.id === 'gaze-target-id@A')!;
    expect(ids.parent).toBe('gaze-target@A');
    expect(ids.annotations[0]).toMatchObject({ kind: 'ref', value: 'person-1' });
    expect(d.linguisticTypes.find((l) => l.id === 'gaze-target-id')).toMatchObject({ constraints: 'Symbolic_Association', timeAlignable: false });
    const cv = d.vocabularies.find((v) => v.id === 'potential-target')!;
    expect(cv.entries.map((e) => e.value)).toContain('social-person');
    expect(cv.description).toBe('potential target present');
  });
  it('reads pympi 2.8 (tab indentation, single-quoted declaration, no vocabularies)', () => {
    const d = readEaf(fixture('walking-pympi-2.8.eaf'));
    expect(d.format).toBe('2.8');
    expect(d.tiers.map((t) => t.id)).toEqual(['observation@W1', 'gaze-target@W1', 'eyelids@W1']);
    expect(d.timeSlots.find((s) => s.id === 'ts17')!.ms).toBe(20000);
    expect(d.tiers[0]!.annotations[0]!.value).toBe('');
  });
  it('reads ELAN 2.7: CV_ENTRY vocabularies with their DESCRIPTION attribute, LOCALE, slots out of time order', () => {
    const d = readEaf(fixture('walking-elan-2.7.eaf'));
    expect(d.format).toBe('2.7');
    expect(d.vocabularies[0]).toEqual({ id: 'gaze', description: 'where they look', entries: [
      { id: 'gaze-1', value: 'shops', description: 'a shop' },
      { id: 'gaze-2', value: 'opposite-gender', description: 'a person of the other gender' },
      { id: 'gaze-3', value: 'ground', description: '' },
    ] });
    expect(d.timeSlots.find((s) => s.id === 'ts5')!.ms).toBe(0);
  });
  it('converts frame time units to milliseconds (PAL 25 frames a second)', () => {
    const d = readEaf('<ANNOTATION_DOCUMENT AUTHOR="" DATE="2020-01-01T00:00:00Z" VERSION="2.7"><HEADER TIME_UNITS="PAL-frames"/><TIME_ORDER><TIME_SLOT TIME_SLOT_ID="t1" TIME_VALUE="50"/></TIME_ORDER></ANNOTATION_DOCUMENT>');
    expect(d.timeSlots[0]!.ms).toBe(2000);
  });
  const bad: [string, string, RegExp][] = [
    ['not XML', 'hello', /not well-formed XML: line 1, column 1: text before the root element/],
    ['another root', '<TEI/>', /root element is <TEI>; expected <ANNOTATION_DOCUMENT>/],
    ['an old format', '<ANNOTATION_DOCUMENT FORMAT="2.6" VERSION="2.6"><HEADER/><TIME_ORDER/></ANNOTATION_DOCUMENT>', /FORMAT "2.6": expected an EAF format from 2.7 to 3.0/],
    ['an undefined time slot', '<ANNOTATION_DOCUMENT VERSION="3.0"><HEADER/><TIME_ORDER/><TIER TIER_ID="g" LINGUISTIC_TYPE_REF="lt"><ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2"><ANNOTATION_VALUE>x</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER><LINGUISTIC_TYPE LINGUISTIC_TYPE_ID="lt"/></ANNOTATION_DOCUMENT>', /tier "g", annotation a1: time slot ts1 is not defined in TIME_ORDER/],
    ['a type the file does not define', '<ANNOTATION_DOCUMENT VERSION="3.0"><HEADER/><TIME_ORDER/><TIER TIER_ID="g" LINGUISTIC_TYPE_REF="gaze-target"/></ANNOTATION_DOCUMENT>', /tier "g": LINGUISTIC_TYPE_REF "gaze-target" is not a LINGUISTIC_TYPE of the file/],
    ['a dangling parent', '<ANNOTATION_DOCUMENT VERSION="3.0"><HEADER/><TIME_ORDER/><TIER TIER_ID="g" PARENT_REF="x" LINGUISTIC_TYPE_REF="lt"/><LINGUISTIC_TYPE LINGUISTIC_TYPE_ID="lt"/></ANNOTATION_DOCUMENT>', /tier "g": PARENT_REF "x" is not a tier of the file/],
    ['a non-numeric time', '<ANNOTATION_DOCUMENT VERSION="3.0"><HEADER/><TIME_ORDER><TIME_SLOT TIME_SLOT_ID="t" TIME_VALUE="1s"/></TIME_ORDER></ANNOTATION_DOCUMENT>', /TIME_SLOT t: TIME_VALUE "1s" is not a time/],
  ];
  it.each(bad)('refuses %s, saying what is wrong', (_what, text, message) => {
    expect(() => readEaf(text)).toThrow(EafError);
    expect(() => readEaf(text)).toThrow(message);
  });
});
