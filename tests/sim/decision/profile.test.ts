import { describe, expect, it } from 'vitest';
import { choiceProfiles, drawProfile, preferenceBiases, profileAt, profileIndex, reverseBits32, stratifiedPoint, subjectOrdinal } from '../../../src/sim/decision/profile';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { Kind } from '../../../src/sim/world/entity-kind';

describe('subject profiles: personality, glance style, preferences', () => {
  it('independent assignment: personality and glance style are drawn with the configured shares (binomial bound)', () => {
    const p = configWith({ profiles: { extrovertShare: 0.3, shortGlancerShare: 0.7, assignment: 'independent' } }).profiles;
    const n = 10000;
    let ex = 0;
    let sh = 0;
    for (let k = 0; k < n; k++) {
      const d = drawProfile(new RngStreams(1).stream(`agent:${k}:profile`), p);
      if (d.extrovert) ex++;
      if (d.shortGlancer) sh++;
    }
    const b = (q: number) => 4 * Math.sqrt((q * (1 - q)) / n);
    expect(Math.abs(ex / n - 0.3)).toBeLessThan(b(0.3));
    expect(Math.abs(sh / n - 0.7)).toBeLessThan(b(0.7));
  });
  it('independent assignment, and passers-by under stratified, draw from the two values of their own stream', () => {
    const streams = new RngStreams(3);
    for (const assignment of ['independent', 'stratified'] as const) {
      const p = configWith({ profiles: { assignment } }).profiles;
      for (let k = 0; k < 50; k++) {
        const key = assignment === 'independent' ? `subject#${k}` : `person#${k}`;
        const r = streams.stream(`agent:${key}:profile`);
        const a = r.next(), b = r.next();
        expect(drawProfile(streams.stream(`agent:${key}:profile`), p, key, streams)).toEqual({ extrovert: a < p.extrovertShare, shortGlancer: b < p.shortGlancerShare });
      }
    }
  });

  it('drawProfile consumes exactly two draws of the person\'s stream in either mode (later draws, such as the tick phase, do not move)', () => {
    const streams = new RngStreams(9);
    for (const assignment of ['independent', 'stratified'] as const) {
      const p = configWith({ profiles: { assignment } }).profiles;
      const r = streams.stream('agent:subject#4:profile');
      drawProfile(r, p, 'subject#4', streams);
      const ref = streams.stream('agent:subject#4:profile');
      ref.next(); ref.next();
      expect(r.next()).toBe(ref.next());
    }
  });

  it('subject ordinals come from subject#k stream keys only', () => {
    expect(subjectOrdinal('subject#17')).toBe(17);
    expect(subjectOrdinal('street:subject#3')).toBe(3);
    expect(subjectOrdinal('person#3')).toBe(-1);
    expect(subjectOrdinal('uid:12')).toBe(-1);
    expect(subjectOrdinal(undefined)).toBe(-1);
  });

  it('stratified points: the radical inverse without shift; with any shift, 2^m consecutive ordinals fall into the 2^m intervals of width 2^-m, one each', () => {
    expect(reverseBits32(1)).toBe(2 ** 31);
    expect(reverseBits32(0xffffffff)).toBe(0xffffffff);
    expect([0, 1, 2, 3, 4, 5, 6, 7].map((k) => stratifiedPoint(k, 0, 0))).toEqual([0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875]);
    for (const shift of [0, 0x9e3779b9, 0x12345678, 0xffffffff]) {
      for (const m of [1, 2, 3, 4]) {
        for (let start = 0; start < 40; start++) {
          const bins = new Set<number>();
          for (let k = start; k < start + 2 ** m; k++) {
            const u = stratifiedPoint(k, shift, 0.999);
            expect(u).toBeGreaterThanOrEqual(0);
            expect(u).toBeLessThan(1);
            bins.add(Math.floor(u * 2 ** m));
          }
          expect(bins.size, `shift ${shift} m ${m} start ${start}`).toBe(2 ** m);
        }
      }
    }
  });

  it('profileAt maps the cumulative distribution onto the four cells with independent marginals', () => {
    const p = configWith({ profiles: { extrovertShare: 0.3, shortGlancerShare: 0.6 } }).profiles;
    // Cells: introvert-long 0.28, introvert-short 0.42, extrovert-long 0.12, extrovert-short 0.18.
    expect(profileAt(0.27, p)).toEqual({ extrovert: false, shortGlancer: false });
    expect(profileAt(0.29, p)).toEqual({ extrovert: false, shortGlancer: true });
    expect(profileAt(0.69, p)).toEqual({ extrovert: false, shortGlancer: true });
    expect(profileAt(0.71, p)).toEqual({ extrovert: true, shortGlancer: false });
    expect(profileAt(0.83, p)).toEqual({ extrovert: true, shortGlancer: true });
    expect(profileAt(0.9999999, configWith({ profiles: { extrovertShare: 1, shortGlancerShare: 0 } }).profiles)).toEqual({ extrovert: true, shortGlancer: false });
    expect(profileAt(0, configWith({ profiles: { extrovertShare: 0, shortGlancerShare: 0 } }).profiles)).toEqual({ extrovert: false, shortGlancer: false });
  });

  it('stratified assignment (the default): every 4 consecutive subjects hold each of the 4 equal cells once, whatever the seed', () => {
    const p = configWith({}).profiles;
    expect(p.assignment).toBe('stratified');
    for (let seed = 1; seed <= 30; seed++) {
      const streams = new RngStreams(seed);
      const cells = Array.from({ length: 20 }, (_, k) => {
        const d = drawProfile(streams.stream(`agent:subject#${k}:profile`), p, `subject#${k}`, streams);
        return profileIndex(d.extrovert, d.shortGlancer);
      });
      for (let s = 0; s + 4 <= cells.length; s++) expect(new Set(cells.slice(s, s + 4)).size, `seed ${seed} start ${s}`).toBe(4);
      // 9 subjects (the bus stop): 4 or 5 short-glancers, never the 0-9 of independent draws.
      const short9 = cells.slice(0, 9).filter((c) => c % 2 === 1).length;
      expect(short9 === 4 || short9 === 5).toBe(true);
    }
  });

  it('stratified assignment keeps each subject\'s marginal shares (over seeds, binomial bound) and meets them within one subject per run', () => {
    const p = configWith({ profiles: { extrovertShare: 0.3, shortGlancerShare: 0.7 } }).profiles;
    const seeds = 2000;
    let ex0 = 0, sh0 = 0;
    for (let seed = 1; seed <= seeds; seed++) {
      const streams = new RngStreams(seed);
      let ex = 0, sh = 0;
      for (let k = 0; k < 16; k++) {
        const d = drawProfile(streams.stream(`agent:subject#${k}:profile`), p, `subject#${k}`, streams);
        if (d.extrovert) ex++;
        if (d.shortGlancer) sh++;
        if (k === 0) { ex0 += d.extrovert ? 1 : 0; sh0 += d.shortGlancer ? 1 : 0; }
      }
      // 16 subjects: 4.8 extroverts and 11.2 short-glancers expected; a stratified run is within 1 (+ a rounding margin).
      expect(Math.abs(ex - 4.8), `seed ${seed}`).toBeLessThanOrEqual(1.3);
      expect(Math.abs(sh - 11.2), `seed ${seed}`).toBeLessThanOrEqual(1.3);
    }
    const b = (q: number) => 4 * Math.sqrt((q * (1 - q)) / seeds);
    expect(Math.abs(ex0 / seeds - 0.3)).toBeLessThan(b(0.3));
    expect(Math.abs(sh0 / seeds - 0.7)).toBeLessThan(b(0.7));
  });

  it('each combination takes its personality scales and glance-style numbers from the configuration', () => {
    const cfg = configWith({});
    const ps = choiceProfiles(cfg.profiles);
    const exShort = ps[profileIndex(true, true)]!;
    expect(exShort.personLookScale).toBe(cfg.profiles.personality.extrovert.personLookScale);
    expect(exShort.durationSkew).toBe(cfg.profiles.glanceStyle.short.durationSkew);
    const inLong = ps[profileIndex(false, false)]!;
    expect(inLong.personChoiceScale).toBe(cfg.profiles.personality.introvert.personChoiceScale);
    expect(inLong.choiceSharpness).toBe(cfg.profiles.glanceStyle.long.choiceSharpness);
    expect(inLong.memoryScale).toBe(cfg.profiles.glanceStyle.long.memoryScale);
  });
  it('preferences are a bias per kind', () => {
    const pref = preferenceBiases(configWith({ profiles: { preferences: { shop: 2.5 } } }).profiles);
    expect(pref[Kind.shop]).toBe(2.5);
    expect(pref[Kind.car]).toBe(1);
  });
});
