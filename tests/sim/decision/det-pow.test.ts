import { describe, expect, it } from 'vitest';
import { dexp, dlog, dpow } from '../../../src/sim/decision/det-pow';

describe('deterministic power (only + - * /)', () => {
  it('agrees with Math.pow to 1e-12 relative over [0, 1] and the skews used', () => {
    for (const p of [0.1, 0.5, 0.6, 0.7, 1, 1.6, 2, 3.7, 10]) {
      for (let i = 0; i <= 1000; i++) {
        const x = i / 1000;
        const ref = Math.pow(x, p);
        expect(Math.abs(dpow(x, p) - ref)).toBeLessThanOrEqual(1e-12 * Math.max(ref, 1e-300));
      }
    }
  });
  it('log and exp agree with Math over a wide range', () => {
    for (const x of [1e-300, 1e-10, 0.001, 0.3, 1, 2.5, 1e5, 1e200]) expect(dlog(x)).toBeCloseTo(Math.log(x), 10);
    for (const y of [-700, -20, -1, 0, 0.5, 3, 100]) expect(Math.abs(dexp(y) / Math.exp(y) - 1)).toBeLessThan(1e-12);
  });
  it('edge cases: 0^p = 0, 1^p = 1, x^0 = 1', () => {
    expect(dpow(0, 1.6)).toBe(0);
    expect(dpow(1, 0.6)).toBe(1);
    expect(dpow(0.3, 0)).toBe(1);
  });
});
