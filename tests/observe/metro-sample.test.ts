import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readEaf } from '../../src/eaf/eaf-reader';
import { observationsFromEaf } from '../../src/observe/eaf-observations';

/**
 * The metro platform's sample observations (data/observations/metro-sample.eaf, written by hand,
 * not real data): three subjects, P1 seated with a phone (observed 0-90 s), P2 standing by a
 * pillar (5-95 s), P3 with a bag until it boards the train (0-50 s). Every figure below is worked
 * out by hand from the annotations.
 */
describe('the metro sample observations (hand-written EAF)', () => {
  const { observed: o } = observationsFromEaf([{ name: 'metro-sample.eaf', doc: readEaf(readFileSync(join(__dirname, '..', '..', 'data', 'observations', 'metro-sample.eaf'), 'utf8')) }]);
  const cell = (k: string) => o.table1!.cells.find((c) => `${c.zone}-${c.type}` === k)!;

  it('Table 1: time on target, time present, share and mean duration per cell', () => {
    expect([o.name, o.situation, o.subjects, o.observedS]).toEqual(['metro-sample', 'waiting', 3, 230]); // 90 + 90 + 50 s
    // intimate-object: P1 looks at its phone 0-12, 17-30, 40-75 and 78-90 s (the last ends with P1's observation: no
    // full duration), P3 at its bag 12-15 s: 75 s of 90 + 50 s present; full gazes 12, 13, 35 and 3 s.
    expect(cell('intimate-object')).toMatchObject({ lookedS: 75, exposureS: 140, gazes: 5, durationsCounted: 4, meanDurationS: 15.75 });
    expect(cell('intimate-object').share).toBeCloseTo(75 / 140, 12);
    // social-person: P1 14-17, P2 11-13 and 41-43, P3 26-28 s (9 s); present P1 10-40, P2 5-60, P3 25-45 s (105 s).
    expect(cell('social-person')).toMatchObject({ lookedS: 9, exposureS: 105, gazes: 4, meanDurationS: 2.25 });
    // extra-object, the train: P1 30-36, P2 30-38, P3 30-45 s (29 s) of 25 + 25 + 20 s present.
    expect(cell('extra-object')).toMatchObject({ lookedS: 29, exposureS: 70, gazes: 3 });
    expect(cell('extra-object').meanDurationS).toBeCloseTo(29 / 3, 12);
    expect(cell('public-object')).toMatchObject({ lookedS: 6, exposureS: 90, gazes: 3, meanDurationS: 2 });
    expect(cell('public-person')).toMatchObject({ lookedS: 2, exposureS: 45, gazes: 1, meanDurationS: 2 });
    expect(cell('social-object')).toMatchObject({ lookedS: 4, exposureS: 90, gazes: 1, meanDurationS: 4 });
    expect(cell('extra-person')).toMatchObject({ lookedS: 7, exposureS: 50, gazes: 2, meanDurationS: 3.5 });
    expect(cell('personal-person')).toMatchObject({ exposureS: 0, share: null });
  });

  it('gaze shifts, blinks and Study 1 per subject', () => {
    // P1: 8 (its first gaze starts with its observation); P2: 15 (its first at 6 s, after its observation began at 5 s);
    // P3: 6 (the first starts with its observation; 4-9 s down-right then a person is a shift). 29 in 230 s.
    expect(o.gazeShifts).toBe(29);
    expect(o.gazeShiftsPerSubjectS).toBeCloseTo(29 / 230, 12);
    // Eyelids annotated for P1 (4 closures in 90 s) and P3 (2 in 50 s).
    expect([o.blinks, o.blinkObservedS]).toEqual([6, 140]);
    expect(o.blinksPerMinute).toBeCloseTo(6 * 60 / 140, 12);
    const s = Object.fromEntries(o.study1!.subjects.map((x) => [x.id, x]));
    // P1: 7 gazes at targets, full durations 12, 3, 13, 6, 4, 35 s (the last phone gaze is cut); 4 distinct targets in 1.5 min.
    expect(s.P1).toMatchObject({ gazes: 7, distinctTargets: 4 });
    expect(s.P1!.meanDurationS).toBeCloseTo(73 / 6, 12);
    expect(s.P1!.distinctPerMin).toBeCloseTo(4 / 1.5, 12);
    // P2: 7 gazes at targets (2, 2, 2, 8, 2, 2, 2 s), no gaze-target-id tier: distinct targets unknown.
    expect(s.P2).toMatchObject({ gazes: 7, distinctTargets: null, distinctPerMin: null });
    expect(s.P2!.meanDurationS).toBeCloseTo(20 / 7, 12);
    // P3: 5 gazes (4, 3, 3, 2, 15 s) at 5 distinct targets in 50 s.
    expect(s.P3).toMatchObject({ gazes: 5, meanDurationS: 5.4, distinctTargets: 5 });
    expect(s.P3!.distinctPerMin).toBeCloseTo(6, 12);
  });
});
