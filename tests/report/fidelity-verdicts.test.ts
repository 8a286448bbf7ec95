import { describe, expect, it } from 'vitest';
import { fidelityVerdicts } from '../../src/report/fidelity-verdicts';
import { cells, waitingReport, walkingReport } from './report-fixtures';

describe('fidelityVerdicts: one run against issue 7\'s targets, with the figures that decide each', () => {
  it('bus stop: a share 6 pp off fails its target and names the cell; cells under 30 s present are not held to it', () => {
    const v = fidelityVerdicts(waitingReport(2, cells({ 'social.person': { share: 0.53 }, 'public.person': { exposureS: 29, share: 0.43 } }), true));
    expect(v.map((x) => [x.target, x.ok])).toEqual([['Table 1 shares within 5 pp', false], ['Table 1 mean durations within 15%', true], ["Study 1's observations hold", true]]);
    // Ten cells with a share (100 s present each), the public person one at 29 s: nine compared, one off.
    expect(v[0]!.detail).toBe('8/9 cells, worst 6.0 pp; off: social.person 53.0% vs 47%');
  });

  it('bus stop: a mean duration 20% long fails and names the cell with its count of gazes', () => {
    const v = fidelityVerdicts(waitingReport(3, cells({ 'extra.person': { meanS: 3.6 } }), null));
    expect(v[1]).toMatchObject({ ok: false, detail: expect.stringMatching(/worst 20\.0%; off: extra\.person 3\.60 s vs 3 s \(n 10\)$/) });
    expect(v[2]).toEqual({ target: "Study 1's observations hold", ok: false, detail: 'not computable (a glance style absent)' });
  });

  it('street: the distance, the mean durations (ground 13% long) and the min-max', () => {
    expect(fidelityVerdicts(walkingReport(1, 0.012, 1.5)).every((x) => x.ok)).toBe(true);
    const v = fidelityVerdicts(walkingReport(2, 0.035, 1.7, 2));
    expect(v.map((x) => x.ok)).toEqual([false, false, false]);
    expect(v[0]!.detail).toBe('TVD 0.0350');
    expect(v[1]!.detail).toMatch(/; off: ground 1\.700 s vs 1\.5 s$/);
    expect(v[2]!.detail).toBe('ground: 2');
  });
});
