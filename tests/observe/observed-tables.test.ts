import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { observationsFromText } from '../../src/observe/observations-file';
import { ObservedTablesError, parseObservedTables } from '../../src/observe/observed-tables';

const paper = (f: string) => JSON.parse(readFileSync(join(__dirname, '..', '..', 'data', 'paper', f), 'utf8'));
const issuesOf = (json: unknown): string[] => {
  try {
    parseObservedTables(json);
    return [];
  } catch (e) {
    return (e as ObservedTablesError).issues;
  }
};

describe('the observed-tables format (data/paper/*.json, observe --json)', () => {
  it("holds every figure the paper printed: Table 1's four columns, Table 2's five, subjects, time and shifts", () => {
    const s1 = parseObservedTables(paper('study1.json'));
    expect(s1.table1!.cells.find((c) => c.zone === 'social' && c.type === 'person')).toMatchObject({ lookedS: 45.17, exposureS: 96.68, share: 0.47, meanDurationS: 22.6 });
    expect([s1.subjects, s1.observedS, s1.gazeShifts]).toEqual([9, 870, 142]);
    const s2 = parseObservedTables(paper('study2.json'));
    expect(s2.table2!.rows.find((r) => r.row === 'cars')).toMatchObject({ timeOnTargetS: 23.25, printedShare: 0.09, meanDurationS: 0.93, minDurationS: 0.1, maxDurationS: 1.8 });
    expect(s2.table2!.shares.ground).toBeCloseTo(64.58 / 240.24, 12); // renormalised without the camera
    expect(s2.gazeShiftsPerSubjectS).toBeCloseTo(216 / 340, 12);
  });

  it('refuses inconsistent figures, naming the field', () => {
    const a = paper('study1.json');
    a.table1.cells[3].share = 0.3; // personal person: 7.3 of 61.16 s is 11.9%
    a.table1.cells.pop();
    expect(issuesOf(a).join('\n')).toMatch(/table1\.cells\[3\]\.share: 0\.3 does not agree with lookedS \/ exposureS = 0\.1194[\s\S]*cell extra\.person is missing/);
    const b = paper('study2.json');
    b.table2.rows[0].share = 0.5;
    b.gazeShiftsPerSubjectS = 1;
    expect(issuesOf(b).join('\n')).toMatch(/table2\.rows\[0\]\.share: 0\.5 is not timeOnTargetS \/ totalS = 0\.0323[\s\S]*gazeShiftsPerSubjectS: 1 is not gazeShifts \/ observedS = 0\.635294/);
    const c = paper('study1.json');
    c.table1 = null;
    expect(issuesOf(c).join('\n')).toMatch(/table1: null; a waiting observation set needs Table 1/);
  });

  it('observationsFromText reads either form and names the file of a wrong one', () => {
    expect(observationsFromText('s.json', readFileSync(join(__dirname, '..', '..', 'data', 'paper', 'study2.json'), 'utf8')).observed.name).toBe('paper-study2');
    expect(() => observationsFromText('t.json', '{"format":"idle-gaze-trace"}')).toThrow(/t\.json: format "idle-gaze-trace"; expected "idle-gaze-observations"/);
    expect(() => observationsFromText('x.txt', 'hello')).toThrow(/x\.txt: neither an ELAN file \(XML\) nor JSON/);
  });
});
