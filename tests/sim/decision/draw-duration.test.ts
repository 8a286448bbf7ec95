import { describe, expect, it } from 'vitest';
import { drawDuration, SkewedRng, triangularMode } from '../../../src/sim/decision/draw-duration';
import { RngStreams } from '../../../src/sim/random/rng-streams';

/** n draws of drawDuration with a fixed seed. */
function draws(n: number, minS: number, maxS: number, avgS: number, dist: 'uniform' | 'triangular', skew = 1, seed = 11): number[] {
  const rng = new RngStreams(seed).stream('test:duration');
  const sk = new SkewedRng();
  const out: number[] = [];
  for (let i = 0; i < n; i++) out.push(drawDuration(rng, minS, maxS, avgS, dist, skew, sk));
  return out;
}
const mean = (v: number[]) => v.reduce((a, b) => a + b, 0) / v.length;

describe('gaze duration draws (paper: uniform between Minimum and Maximum Duration)', () => {
  const n = 20000;
  it('uniform(min, max): always within [min, max], mean (min + max) / 2 within 4 standard errors', () => {
    const [lo, hi] = [0.24, 1.24]; // Table 2, same gender
    const v = draws(n, lo, hi, 0.64, 'uniform');
    expect(Math.min(...v)).toBeGreaterThanOrEqual(lo);
      expect(Math.max(...v)).toBeLessThanOrEqual(hi);
    // Variance of uniform(lo, hi) is (hi - lo)^2 / 12.
    const se = (hi - lo) / Math.sqrt(12 * n);
    expect(Math.abs(mean(v) - (lo + hi) / 2)).toBeLessThan(4 * se);
  });
  it('triangular with mode 3 avg - min - max: within [min, max], mean = avg (Table 2 shops: 0.14, 0.74, 1.34)', () => {
    const [lo, avg, hi] = [0.14, 0.74, 1.34];
    const v = draws(n, lo, hi, avg, 'triangular');
    expect(Math.min(...v)).toBeGreaterThanOrEqual(lo);
      expect(Math.max(...v)).toBeLessThanOrEqual(hi);
    const c = triangularMode(lo, hi, avg);
    // Variance of triangular(a, c, b) is (a^2 + b^2 + c^2 - ab - ac - bc) / 18.
    const variance = (lo * lo + hi * hi + c * c - lo * hi - lo * c - hi * c) / 18;
    expect(Math.abs(mean(v) - avg)).toBeLessThan(4 * Math.sqrt(variance / n));
  });
  it('triangular: a skewed average (Table 2 cars: min 0.1, avg 0.93, max 1.8) keeps its mean', () => {
    const [lo, avg, hi] = [0.1, 0.93, 1.8];
    const c = triangularMode(lo, hi, avg);
    expect(c).toBeCloseTo(0.89, 12);
    const v = draws(n, lo, hi, avg, 'triangular');
    const variance = (lo * lo + hi * hi + c * c - lo * hi - lo * c - hi * c) / 18;
    expect(Math.abs(mean(v) - avg)).toBeLessThan(4 * Math.sqrt(variance / n));
  });
  it('the mode is clamped into [min, max] when the average is too far off-centre', () => {
    expect(triangularMode(1, 2, 1.1)).toBe(1);
    expect(triangularMode(1, 2, 1.9)).toBe(2);
  });
  it('glance-style skew u^k keeps draws within [min, max] and moves the mean to min + (max - min) / (k + 1)', () => {
    const [lo, hi] = [1, 5];
    for (const k of [1.6, 0.6]) {
      const v = draws(n, lo, hi, 3, 'uniform', k);
      expect(Math.min(...v)).toBeGreaterThanOrEqual(lo);
        expect(Math.max(...v)).toBeLessThanOrEqual(hi);
      // E[u^k] = 1 / (k + 1), Var[u^k] = 1 / (2k + 1) - 1 / (k + 1)^2 for u ~ uniform(0, 1).
      const m = 1 / (k + 1);
      const sd = (hi - lo) * Math.sqrt(1 / (2 * k + 1) - m * m);
      expect(Math.abs(mean(v) - (lo + (hi - lo) * m))).toBeLessThan((4 * sd) / Math.sqrt(n));
    }
  });
  it('min = max gives exactly that duration', () => {
    expect(draws(10, 2, 2, 2, 'triangular')).toEqual(Array(10).fill(2));
    expect(draws(10, 2, 2, 2, 'uniform', 1.6)).toEqual(Array(10).fill(2));
  });
});
