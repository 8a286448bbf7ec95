import type { Rng } from '../random/rng-streams';

/**
 * A normal draw with mean `mean` and standard deviation `sd`, clipped to [lo, hi]. Uses the
 * Irwin-Hall sum of 12 uniforms minus 6 (mean 0, variance 1, support +-6 sd): only + and -, so
 * every engine computes the same bits (Box-Muller would need log and cos). Twelve draws per call.
 */
export function clippedNormal(rng: Rng, mean: number, sd: number, lo: number, hi: number): number {
  let s = -6;
  for (let i = 0; i < 12; i++) s += rng.next();
  const v = mean + sd * s;
  return v < lo ? lo : v > hi ? hi : v;
}
