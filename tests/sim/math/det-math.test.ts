import { describe, expect, it } from 'vitest';
import { datan2, dcos, dsin, dsincos, wrapAngle, dasin, PI, HALF_PI } from '../../../src/sim/math/det-math';

describe('deterministic trigonometry', () => {
  it('sin and cos agree with Math within 1e-12 over many turns', () => {
    for (let a = -20; a <= 20; a += 0.00731) {
      expect(Math.abs(dsin(a) - Math.sin(a))).toBeLessThan(1e-12);
      expect(Math.abs(dcos(a) - Math.cos(a))).toBeLessThan(1e-12);
    }
  });

  it('dsincos gives dcos and dsin to the bit (signed zeros too), wherever it writes', () => {
    const out = new Float64Array(5);
    const angles = [0, -0, HALF_PI, -HALF_PI, PI, -PI, 2 * PI, 1e-300, -1e-300, 123.456, -987.654];
    for (let a = -30; a <= 30; a += 0.0137) angles.push(a);
    for (let k = -8; k <= 8; k++) angles.push(k * HALF_PI, k * HALF_PI + 1e-12, k * HALF_PI - 1e-12);
    for (const a of angles) {
      dsincos(a, out, 2);
      expect(Object.is(out[2], dcos(a)), `cos ${a}`).toBe(true);
      expect(Object.is(out[3], dsin(a)), `sin ${a}`).toBe(true);
    }
    expect([out[0], out[1], out[4]]).toEqual([0, 0, 0]);
  });

  it('atan2 agrees with Math.atan2 within 2e-9 in every quadrant', () => {
    for (let i = 0; i < 5000; i++) {
      const t = i * 0.0125;
      const y = Math.sin(t * 3.1) * (1 + i);
      const x = Math.cos(t * 1.7) * (1 + (i % 7));
      expect(Math.abs(datan2(y, x) - Math.atan2(y, x))).toBeLessThan(2e-9);
    }
    expect(datan2(0, -1)).toBe(PI);
    expect(datan2(0, 0)).toBe(0);
    expect(datan2(1, 0)).toBeCloseTo(PI / 2, 12);
    expect(datan2(-1, 0)).toBeCloseTo(-PI / 2, 12);
  });

  it('asin agrees with Math.asin', () => {
    for (let s = -1; s <= 1; s += 0.01) expect(Math.abs(dasin(s) - Math.asin(s))).toBeLessThan(2e-9);
  });

  it('wrapAngle maps into (-PI, PI]', () => {
    for (let a = -30; a < 30; a += 0.37) {
      const w = wrapAngle(a);
      expect(w).toBeGreaterThan(-PI);
      expect(w).toBeLessThanOrEqual(PI);
      expect(Math.abs(Math.sin(w) - Math.sin(a))).toBeLessThan(1e-9);
      expect(Math.abs(Math.cos(w) - Math.cos(a))).toBeLessThan(1e-9);
    }
  });
});
