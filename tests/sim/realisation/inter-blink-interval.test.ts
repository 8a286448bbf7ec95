import { NEVER_S } from '../../../src/sim/realisation/realisation-state';
import { describe, expect, it } from 'vitest';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { dlog, drawInterBlinkInterval } from '../../../src/sim/realisation/inter-blink-interval';

describe('dlog', () => {
  it('matches Math.log to 1e-15 relative over many magnitudes', () => {
    for (const x of [1e-300, 1e-12, 0.001, 0.1, 0.5, 0.75, 0.9999, 1, 1.4999, 1.5, 2, 10, 12345.678, 1e300]) {
      expect(Math.abs(dlog(x) - Math.log(x))).toBeLessThanOrEqual(1e-15 * Math.max(1, Math.abs(Math.log(x))));
    }
    expect(dlog(1)).toBe(0);
    expect(dlog(0)).toBe(-Infinity);
    expect(dlog(-1)).toBeNaN();
  });
});

describe('drawInterBlinkInterval', () => {
  it('has the requested mean and never goes below the refractory period', () => {
    const rng = new RngStreams(3).stream('ibi');
    const n = 20000;
    const mean = 3.75, refractory = 0.5; // 16 per minute
    let sum = 0, sumSq = 0, min = Infinity;
    for (let i = 0; i < n; i++) {
      const v = drawInterBlinkInterval(rng, mean, refractory);
      sum += v; sumSq += v * v; min = Math.min(min, v);
    }
    const m = sum / n;
    // Standard deviation of the exponential part is mean - refractory: 4 standard errors.
    expect(Math.abs(m - mean)).toBeLessThan(4 * (mean - refractory) / Math.sqrt(n));
    expect(min).toBeGreaterThanOrEqual(refractory);
    const sd = Math.sqrt(sumSq / n - m * m);
    expect(sd).toBeCloseTo(mean - refractory, 1);
  });

  it('is regular when the mean is not above the refractory period, and never for rate 0', () => {
    const rng = new RngStreams(3).stream('ibi');
    expect(drawInterBlinkInterval(rng, 0.4, 0.5)).toBe(0.4);
    expect(drawInterBlinkInterval(rng, NEVER_S, 0.5)).toBe(NEVER_S);
  });
});
