import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readEaf } from '../../src/eaf/eaf-reader';
import { observationsFromEaf, ObservationError } from '../../src/observe/eaf-observations';

const fixture = (name: string) => readFileSync(join(__dirname, '..', 'fixtures', 'eaf', name), 'utf8');
const observe = (name: string, text: string, situation?: 'waiting' | 'walking') => observationsFromEaf([{ name, doc: readEaf(text) }], { situation });
const cell = (o: ReturnType<typeof observe>['observed'], key: string) => o.table1!.cells.find((c) => `${c.zone}-${c.type}` === key)!;

describe('observed tables from hand-made EAF files (figures worked out by hand)', () => {
  it('waiting (ELAN 3.0, two subjects): Table 1, shifts, blinks, Study 1', () => {
    const { observed: o, ignoredTiers } = observe('waiting-elan-3.0.eaf', fixture('waiting-elan-3.0.eaf'));
    expect(o.situation).toBe('waiting'); // from the values (social-person, ahead, left, ...): the file has no situation property
    // Subject A observed 0-60 s, B 10-40 s: 90 subject-seconds.
    expect([o.subjects, o.observedS]).toEqual([2, 90]);
    // social-person: A looked 2-6 s and 12-15 s (7 s); present on two tiers, 0-20 s and 10-30 s (40 s): 17.5%, mean (4 + 3) / 2.
    expect(cell(o, 'social-person')).toMatchObject({ lookedS: 7, exposureS: 40, share: 0.175, meanDurationS: 3.5, gazes: 2, durationsCounted: 2 });
    // public-object: A looked 30-32 s and 38-40 s (4 s) of 25-40 s present (15 s).
    expect(cell(o, 'public-object')).toMatchObject({ lookedS: 4, exposureS: 15, gazes: 2, meanDurationS: 2 });
    expect(cell(o, 'public-object').share).toBeCloseTo(4 / 15, 12);
    // intimate-object: B looked 10-25 s and 27-40 s (28 s) of 10-40 s (30 s); the second gaze ends with B's observation: left out of the mean.
    expect(cell(o, 'intimate-object')).toMatchObject({ lookedS: 28, exposureS: 30, gazes: 2, durationsCounted: 1, meanDurationS: 15 });
    expect(cell(o, 'extra-person')).toMatchObject({ lookedS: 0, exposureS: 0, share: null, meanDurationS: null });
    // Shifts. A: social-person 2 s, ground 6 s (contiguous but another value), social-person 12 s, public-object 30 s,
    // ahead 32 s, public-object 38 s (after a gap): 6. B: its first gaze starts with its observation (not seen), left 25 s,
    // intimate-object 27 s: 2. 8 shifts in 90 s.
    expect(o.gazeShifts).toBe(8);
    expect(o.gazeShiftsPerSubjectS).toBeCloseTo(8 / 90, 12);
    // Eyelids annotated for A only: 3 closures in 60 s.
    expect([o.blinks, o.blinkObservedS, o.blinksPerMinute]).toEqual([3, 60, 3]);
    // Study 1: A's 4 gazes at targets last 4, 3, 2, 2 s, at person-1, person-2 and sign-1 (3 distinct, 3 a minute);
    // B's full gaze at a target lasts 15 s; B has no gaze-target-id tier, so its distinct targets are unknown.
    expect(o.study1!.subjects).toEqual([
      { id: 'A', observedS: 60, gazes: 4, meanDurationS: 2.75, distinctTargets: 3, distinctPerMin: 3 },
      { id: 'B', observedS: 30, gazes: 2, meanDurationS: 15, distinctTargets: null, distinctPerMin: null },
    ]);
    expect(ignoredTiers).toEqual(['waiting-elan-3.0.eaf: notes (default-lt)']);
  });

  it('walking (pympi 2.8, one subject): Table 2 with the camera left out, shifts, blinks', () => {
    const { observed: o } = observe('walking-pympi-2.8.eaf', fixture('walking-pympi-2.8.eaf'));
    expect(o.situation).toBe('walking'); // from the property idle-gaze:situation
    const t2 = o.table2!;
    // Gaze time without the camera: ground 1.5 + 1.5 + 0.8, shops 0.7, same gender 0.6, cars 1, other side 1,
    // unknown 2 + 1, opposite gender 0.7: 10.8 s.
    expect(t2.totalS).toBeCloseTo(10.8, 12);
    expect(t2.shares.ground).toBeCloseTo(3.8 / 10.8, 12);
    expect(t2.shares.unknown).toBeCloseTo(3 / 10.8, 12);
    expect(t2.shares.sameGender).toBeCloseTo(0.6 / 10.8, 12);
    expect(t2.meanDurationS.ground).toBeCloseTo(3.8 / 3, 12);
    // The last unknown gaze (19-20 s) ends with the observation: only the 2 s one counts for durations.
    expect(t2.rows.find((r) => r.row === 'unknown')).toMatchObject({ gazes: 2, durationsCounted: 1, meanDurationS: 2, minDurationS: 2, maxDurationS: 2 });
    expect(t2.rows.find((r) => r.row === 'camera')).toMatchObject({ timeOnTargetS: 0.7, share: null, gazes: 1 });
    // Shifts: the first gaze starts with the observation, the camera gaze is left out: 9 of 11 gazes, in 20 s.
    expect(o.gazeShifts).toBe(9);
    expect(o.gazeShiftsPerSubjectS).toBeCloseTo(0.45, 12);
    expect(o.blinksPerMinute).toBeCloseTo(6, 12);
    expect(o.study1).toBeNull();
  });

  it('ELAN 2.7, the situation told by the values: shops 0.75 s and opposite gender 1.75 s', () => {
    const { observed: o, ignoredTiers } = observe('walking-elan-2.7.eaf', fixture('walking-elan-2.7.eaf'));
    expect(o.situation).toBe('walking');
    expect(o.table2!.shares.shops).toBeCloseTo(0.3, 12);
    expect(o.table2!.shares.oppositeGender).toBeCloseTo(0.7, 12);
    expect([o.gazeShifts, o.observedS]).toEqual([2, 8]);
    expect(o.blinks).toBeNull();
    expect(ignoredTiers).toEqual(['walking-elan-2.7.eaf: default (default-lt)']);
  });

  it('pools several files: subjects named by file and id', () => {
    const w = fixture('walking-pympi-2.8.eaf');
    const o = observationsFromEaf([{ name: 'a.eaf', doc: readEaf(w) }, { name: 'b.eaf', doc: readEaf(w) }]).observed;
    expect([o.subjects, o.observedS, o.gazeShifts]).toEqual([2, 40, 18]);
    expect(o.table2!.shares.ground).toBeCloseTo(3.8 / 10.8, 12);
  });
});

describe('EAF that breaks the scheme is refused with the tier, the time and the value', () => {
  const waiting = fixture('waiting-elan-3.0.eaf');
  const walking = fixture('walking-pympi-2.8.eaf');
  /** The waiting file with `from` replaced by `to` inside the first tier whose header contains `tier` (or anywhere). */
  const edit = (text: string, from: string, to: string, tier?: string) => {
    const at = tier === undefined ? 0 : text.indexOf(tier);
    const i = text.indexOf(from, at);
    if (at < 0 || i < 0) throw new Error(`fixture edit: ${from} not found`);
    return text.slice(0, i) + to + text.slice(i + from.length);
  };
  const cases: [string, string, RegExp][] = [
    ['an unknown value', edit(waiting, '<ANNOTATION_VALUE>left</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>socail-person</ANNOTATION_VALUE>'),
      /tier "gaze-target@B", 25\.000-27\.000 s, value "socail-person": not a value of the gaze-target vocabulary for waiting subjects; expected one of intimate-object/],
    ['overlapping annotations on one tier', edit(waiting, 'TIME_SLOT_REF1="ts7" TIME_SLOT_REF2="ts8"', 'TIME_SLOT_REF1="ts7" TIME_SLOT_REF2="ts11"'),
      /tier "gaze-target@A", 12\.000-15\.000 s, value "social-person": overlaps the annotation at 6\.000-15\.000 s \("ground"\)/],
    ['a gaze outside its subject\'s observation', edit(waiting, 'TIME_SLOT_REF2="ts20"', 'TIME_SLOT_REF2="ts18"', 'TIER_ID="observation@B"'),
      /tier "gaze-target@B", 27\.000-40\.000 s, value "intimate-object": outside the subject's observation \(10\.000-35\.000 s\)/],
    ['a gaze at a target not present', edit(waiting, '<ANNOTATION_VALUE>ahead</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>social-person</ANNOTATION_VALUE>'),
      /tier "gaze-target@A", 32\.000-35\.000 s, value "social-person": no potential target "social-person" is annotated as present/],
    ['a tier without PARTICIPANT', edit(waiting, ' PARTICIPANT="B" TIER_ID="gaze-target@B"', ' TIER_ID="gaze-target@B"'),
      /tier "gaze-target@B" \(gaze-target\) has no PARTICIPANT; expected the subject's id/],
    ['an unaligned time slot', edit(waiting, '<TIME_SLOT TIME_SLOT_ID="ts10" TIME_VALUE="12000"/>', '<TIME_SLOT TIME_SLOT_ID="ts10"/>'),
      /tier "gaze-target@A", annotation a\d+ "social-person": time slot ts10 has no time/],
    ['potential targets for some subjects only', edit(waiting, 'LINGUISTIC_TYPE_REF="potential-target" PARTICIPANT="B"', 'LINGUISTIC_TYPE_REF="default-lt" PARTICIPANT="B"'),
      /participant B has no potential-target tier while A has/],
    ['a waiting value on a walking subject', edit(walking, '<ANNOTATION_VALUE>cars</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>social-person</ANNOTATION_VALUE>'),
      /tier "gaze-target@W1", 5\.000-6\.000 s, value "social-person": not a value of the gaze-target vocabulary for walking subjects/],
    ['a zero-length annotation', edit(walking, 'TIME_SLOT_REF1="ts4" TIME_SLOT_REF2="ts5"', 'TIME_SLOT_REF1="ts4" TIME_SLOT_REF2="ts4"'),
      /tier "gaze-target@W1", 1\.500-1\.500 s, value "shops": ends where it starts; expected an interval/],
    ['a subject without observation', edit(walking, 'LINGUISTIC_TYPE_REF="observation" PARTICIPANT="W1"', 'LINGUISTIC_TYPE_REF="observation" PARTICIPANT="W2"'),
      /participant W1 has no observation tier/],
    ['a situation the file cannot tell', edit(walking, '<PROPERTY NAME="idle-gaze:situation">walking</PROPERTY>', '<PROPERTY NAME="idle-gaze:situation">strolling</PROPERTY>'),
      /property idle-gaze:situation is "strolling"; expected waiting or walking/],
  ];
  it.each(cases)('%s', (_what, text, message) => {
    let err: unknown = null;
    try {
      observe('bad.eaf', text);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(ObservationError);
    expect((err as Error).message).toMatch(/^bad\.eaf: |^participant/);
    expect((err as Error).message).toMatch(message);
  });
  it('asks for --situation when neither the property nor the values tell', () => {
    const text = edit(edit(walking, '<PROPERTY NAME="idle-gaze:situation">walking</PROPERTY>', ''), '', '');
    const onlyGround = text.replace(/<ANNOTATION_VALUE>(shops|same-gender|camera|cars|other-side|unknown|opposite-gender)<\/ANNOTATION_VALUE>/g, '<ANNOTATION_VALUE>ground</ANNOTATION_VALUE>');
    expect(() => observe('g.eaf', onlyGround)).toThrow(/cannot tell whether the subjects were waiting or walking .*pass --situation waiting\|walking/);
    expect(observe('g.eaf', onlyGround, 'walking').observed.table2!.shares.ground).toBe(1);
  });
});
