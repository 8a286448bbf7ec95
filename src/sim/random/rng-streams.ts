import seedrandom from 'seedrandom';

/** A seeded uniform generator: `next()` returns a double in [0, 1). */
export interface Rng {
  next(): number;
}

/**
 * Independent seeded streams from one simulation seed. Each stream is its own `tychei`
 * generator (seedrandom's fast, small-state algorithm; never its `global` option), keyed by a
 * name such as `agent:42:decide`, so adding an agent or a stream does not change the draws of
 * any other. Deterministic across node and browsers.
 */
export class RngStreams {
  constructor(readonly seed: number | string) {}

  /** A new generator for the named stream; the same name always gives the same sequence. */
  stream(name: string): Rng {
    const prng = seedrandom.tychei(`${this.seed}|${name}`);
    return { next: () => prng.double() };
  }
}

/** Uniform in [lo, hi). */
export function uniform(rng: Rng, lo: number, hi: number): number {
  return lo + (hi - lo) * rng.next();
}

/** Index drawn with probability proportional to weights[i] (weights >= 0, n of them); -1 if all are 0. */
export function pickWeighted(rng: Rng, weights: ArrayLike<number>, n: number = weights.length): number {
  let total = 0;
  for (let i = 0; i < n; i++) total += weights[i]!;
  if (!(total > 0)) return -1;
  let r = rng.next() * total;
  for (let i = 0; i < n; i++) {
    r -= weights[i]!;
    if (r < 0) return i;
  }
  for (let i = n - 1; i >= 0; i--) if (weights[i]! > 0) return i;
  return -1;
}

/**
 * Triangular distribution on [lo, hi] with the given mode, by inverse CDF (uses sqrt only).
 * Used to draw durations whose mean matches an observed average: mode = 3*avg - lo - hi.
 */
export function triangular(rng: Rng, lo: number, mode: number, hi: number): number {
  if (hi <= lo) return lo;
  const u = rng.next();
  const f = (mode - lo) / (hi - lo);
  if (u < f) return lo + Math.sqrt(u * (hi - lo) * (mode - lo));
  return hi - Math.sqrt((1 - u) * (hi - lo) * (hi - mode));
}
