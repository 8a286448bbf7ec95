import { describe, expect, it } from 'vitest';
import { calibratedConfig } from '../../../src/report/calibrated-defaults';
import { mergeConfig } from '../../../src/sim/config/defaults';
import type { SimConfig } from '../../../src/sim/config/config-schema';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { runAndRecord } from '../../../src/trace/run-and-record';

/** Profiles of the subjects present at the start of a short bus-stop run (the scene's 9 subjects). */
function initialProfiles(seed: number, assignment: 'stratified' | 'independent') {
  const cfg = mergeConfig(calibratedConfig('busstop'), { seed, profiles: { assignment }, trace: { sampleHz: 10, tracks: true } }) as SimConfig;
  const tr = runAndRecord(new Simulation(cfg, getScene('busstop')), 1);
  return tr.people.filter((p) => p.subject && p.bornS === 0).map((p) => p.profile);
}

describe('profiles.assignment in a simulation (the behaviour passes each subject\'s stream key to drawProfile)', () => {
  it('stratified (default): the bus stop\'s 9 subjects hold 4 or 5 short-glancers and 4 or 5 extroverts, on every seed', () => {
    for (let seed = 1; seed <= 6; seed++) {
      const ps = initialProfiles(seed, 'stratified');
      expect(ps).toHaveLength(9);
      const short = ps.filter((p) => p?.glanceStyle === 'short').length;
      const extro = ps.filter((p) => p?.personality === 'extrovert').length;
      expect([4, 5], `seed ${seed}: ${short} short-glancers`).toContain(short);
      expect([4, 5], `seed ${seed}: ${extro} extroverts`).toContain(extro);
    }
  });

  it('independent: the counts vary with the seed (binomial), so the test above can fail', () => {
    const counts = new Set<number>();
    for (let seed = 1; seed <= 6; seed++) counts.add(initialProfiles(seed, 'independent').filter((p) => p?.glanceStyle === 'short').length);
    expect([...counts].some((c) => c < 4 || c > 5)).toBe(true);
  });
});
