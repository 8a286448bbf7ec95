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
    return new TycheiStream(seedrandom.tychei(`${this.seed}|${name}`, { state: true }).state());
  }
}

/** The state of a tychei generator, as seedrandom's `state()` gives it (four int32 words). */
export interface TycheiState {
  a: number;
  b: number;
  c: number;
  d: number;
}

/**
 * seedrandom's tychei stepped by one class, from the state seedrandom seeded: `next()` is its
 * `double()` to the bit (two 32-bit outputs into 53 bits; tests compare long runs with seedrandom
 * itself). seedrandom gives every generator its own closures, so a call site that meets many
 * streams (every agent has its own) cannot be inlined by V8, and each draw comes back boxed; one
 * class's method can be.
 */
export class TycheiStream implements Rng {
  private a: number;
  private b: number;
  private c: number;
  private d: number;

  constructor(state: TycheiState) {
    this.a = state.a | 0;
    this.b = state.b | 0;
    this.c = state.c | 0;
    this.d = state.d | 0;
  }

  /** One tychei output (seedrandom's XorGen.next): a signed 32-bit integer. */
  private int32(): number {
    let b = this.b;
    let c = this.c;
    let d = this.d;
    let a = this.a;
    b = (b << 25) ^ (b >>> 7) ^ c;
    c = (c - d) | 0;
    d = (d << 24) ^ (d >>> 8) ^ a;
    a = (a - b) | 0;
    this.b = b = (b << 20) ^ (b >>> 12) ^ c;
    this.c = c = (c - d) | 0;
    this.d = (d << 16) ^ (c >>> 16) ^ a;
    return (this.a = (a - b) | 0);
  }

  next(): number {
    let result: number;
    do {
      const top = this.int32() >>> 11;
      const bot = (this.int32() >>> 0) / 0x100000000;
      result = (top + bot) / (1 << 21);
    } while (result === 0);
    return result;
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
