import { NEVER_S } from './realisation-state';
import type { Rng } from '../../src/sim/random/rng-streams';

const LN2 = 0.6931471805599453;

/**
 * Deterministic natural logarithm for x > 0 from +, -, *, / only (Math.log is not required to give
 * the same bits on every engine): x = m * 2^k with m in [0.75, 1.5), ln m = 2 atanh((m-1)/(m+1))
 * by its odd series (|z| <= 0.2, 12 terms: error far below 1e-15).
 */
export function dlog(x: number): number {
  if (!(x > 0)) return x === 0 ? -Infinity : NaN;
  if (x === Infinity) return Infinity;
  let k = 0;
  let m = x;
  while (m >= 1.5) { m *= 0.5; k++; }
  while (m < 0.75) { m *= 2; k--; }
  const z = (m - 1) / (m + 1);
  const z2 = z * z;
  let term = z;
  let sum = z;
  for (let n = 3; n <= 25; n += 2) {
    term *= z2;
    sum += term / n;
  }
  return k * LN2 + 2 * sum;
}

/**
 * Interval to the next spontaneous blink, seconds: a renewal process whose intervals are a
 * refractory period plus an exponential wait, so that the mean interval is `meanS` (mean rate
 * 60 / meanS per minute) and no two spontaneous blinks come closer than `refractoryS`. Inter-blink
 * intervals are right-skewed in people; the shifted exponential is the simplest such law
 * (our assumption). If `meanS <= refractoryS` the interval is `meanS` exactly; Infinity for rate 0.
 */
export function drawInterBlinkInterval(rng: Rng, meanS: number, refractoryS: number): number {
  if (meanS >= NEVER_S) return NEVER_S;
  if (meanS <= refractoryS) return meanS;
  const u = 1 - rng.next(); // (0, 1]
  return refractoryS - (meanS - refractoryS) * dlog(u);
}
