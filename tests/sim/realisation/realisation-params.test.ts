import { NEVER_S } from '../../../src/sim/realisation/realisation-state';
import { describe, expect, it } from 'vitest';
import { configWith, defaultConfig } from '../../../src/sim/config/defaults';
import { ConfigError } from '../../../src/sim/config/validate-config';
import { DEG } from '../../../src/sim/math/det-math';
import { realisationParams } from '../../../src/sim/realisation/realisation-params';

describe('realisationParams and the realisation config section', () => {
  it('converts degrees to radians and the blink rate to a mean interval', () => {
    const p = realisationParams(defaultConfig());
    expect(p.eyeYawRange).toBeCloseTo(35 * DEG, 15);
    expect(p.headPeak).toBeCloseTo(100 * DEG, 15);
    expect(p.torsoPeak).toBeCloseTo(12 * DEG, 15);
    expect(p.blinkShiftThreshold).toBeCloseTo(33 * DEG, 15);
    expect(p.spontaneousMeanS).toBeCloseTo(60 / 16, 15);
    expect(Array.from(p.speedScale)).toEqual([0.5, 0.8, 1]);
    expect(realisationParams(configWith({ realisation: { blinks: { spontaneousPerMin: 0 } } })).spontaneousMeanS).toBe(NEVER_S);
  });

  it('rejects a speed-class mix of all zeros and a closeFraction of 1, naming the field', () => {
    expect(() => configWith({ realisation: { speedClassMix: { walking: { slow: 0, neutral: 0, fast: 0 } } } })).toThrow(/realisation\.speedClassMix\.walking/);
    expect(() => configWith({ realisation: { blinks: { closeFraction: 1 } } })).toThrow(ConfigError);
    expect(() => configWith({ realisation: { blinks: { closeFraction: 1 } } })).toThrow(/realisation\.blinks\.closeFraction/);
    expect(() => configWith({ realisation: { head: { alignment: 1.5 } } })).toThrow(/realisation\.head\.alignment/);
  });
});
