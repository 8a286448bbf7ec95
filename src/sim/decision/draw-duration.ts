import { triangular, uniform, type Rng } from '../random/rng-streams';
import { clamp } from '../math/det-math';
import { dpow } from './det-pow';

/** How gaze durations are drawn: the paper's uniform(min, max), or triangular on [min, max] with mean avg. */
export type DurationDistribution = 'uniform' | 'triangular';

/**
 * A generator whose draws are u^skew for the wrapped generator's u in [0, 1): the glance style's
 * skew of the CDF variable. skew > 1 pushes draws toward 0 (short glances), skew < 1 toward 1
 * (long gazes); the result stays in [0, 1) so durations stay within [min, max]. Reused, never
 * allocated per draw.
 */
export class SkewedRng implements Rng {
  source: Rng | null = null;
  skew = 1;
  next(): number {
    return dpow(this.source!.next(), this.skew);
  }
}

/** Mode of the triangular distribution on [minS, maxS] whose mean is avgS: 3 avg - min - max, clamped into [min, max]. */
export function triangularMode(minS: number, maxS: number, avgS: number): number {
  return clamp(3 * avgS - minS - maxS, minS, maxS);
}

/**
 * A gaze duration in seconds within [minS, maxS]: uniform(min, max) (paper, Section 4) or
 * triangular with mean avgS (exact when the mode needs no clamping). `skew` is the glance style's
 * durationSkew (1 = none). `skewed` is a reusable adapter. One draw of `rng`.
 */
export function drawDuration(rng: Rng, minS: number, maxS: number, avgS: number, distribution: DurationDistribution, skew: number, skewed: SkewedRng): number {
  skewed.source = rng;
  skewed.skew = skew;
  const v = distribution === 'triangular' ? triangular(skewed, minS, triangularMode(minS, maxS, avgS), maxS) : uniform(skewed, minS, maxS);
  return clamp(v, minS, maxS);
}
