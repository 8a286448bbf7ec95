import { describe, expect, it } from 'vitest';
import { choiceProfiles, drawProfile, preferenceBiases, profileIndex } from '../../../src/sim/decision/profile';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { Kind } from '../../../src/sim/world/entity-kind';

describe('subject profiles: personality, glance style, preferences', () => {
  it('personality and glance style are drawn with the configured shares (binomial bound)', () => {
    const p = configWith({ profiles: { extrovertShare: 0.3, shortGlancerShare: 0.7 } }).profiles;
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
