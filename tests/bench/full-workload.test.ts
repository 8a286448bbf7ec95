import { describe, expect, it } from 'vitest';
import { FullWorkload } from '../../src/bench/full-workload';

describe('FullWorkload sized in people', () => {
  it('asks for the subjects whose planned crowd is closest to the people wanted', () => {
    const s = FullWorkload.subjectsForPeople(2000);
    const w = new FullWorkload(s, 1);
    const p = w.people();
    // The street plans passers-by in whole flows per tile: within 1% of the size asked for.
    expect(Math.abs(p.people - 2000)).toBeLessThanOrEqual(20);
    expect(p.subjects).toBe(s);
    expect(s).toBeLessThan(2000);
  });

  it('grows with the people asked for and rejects a non-whole number', () => {
    expect(FullWorkload.subjectsForPeople(10000)).toBeGreaterThan(FullWorkload.subjectsForPeople(1000));
    expect(FullWorkload.subjectsForPeople(0)).toBe(0);
    expect(() => FullWorkload.subjectsForPeople(1.5)).toThrow(/people = 1.5; expected a whole number/);
  });
});
