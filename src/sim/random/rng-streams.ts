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
  stream(name: string): TycheiStream {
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

  /** Writes the state (a, b, c, d) into `words[o..o+4)`, where a SlotTychei goes on from it. */
  saveTo(words: Int32Array, o: number): void {
    words[o] = this.a;
    words[o + 1] = this.b;
    words[o + 2] = this.c;
    words[o + 3] = this.d;
  }
}

/**
 * The tychei output after the state in `words[o..o+4)` (a, b, c, d), which it advances:
 * TycheiStream's int32 on an array instead of fields (the fields are faster for the many streams
 * that live in objects; this form lets a state live in shared memory, see SlotTychei).
 */
function tycheiInt32(w: Int32Array, o: number): number {
  let a = w[o]!;
  let b = w[o + 1]!;
  let c = w[o + 2]!;
  let d = w[o + 3]!;
  b = (b << 25) ^ (b >>> 7) ^ c;
  c = (c - d) | 0;
  d = (d << 24) ^ (d >>> 8) ^ a;
  a = (a - b) | 0;
  b = (b << 20) ^ (b >>> 12) ^ c;
  c = (c - d) | 0;
  d = (d << 16) ^ (c >>> 16) ^ a;
  a = (a - b) | 0;
  w[o] = a;
  w[o + 1] = b;
  w[o + 2] = c;
  w[o + 3] = d;
  return a;
}

/** Where SlotTychei finds its words: read at every draw, so that the holder may replace the array (growing it). */
export interface TycheiWords {
  readonly words: Int32Array;
}

/**
 * A tychei stream whose state is the four int32 words at `4 * slot` of `holder.words`, so that
 * the stream can be drawn by whichever thread holds the (shared) array: the same draws as the
 * TycheiStream whose state was saved there (TycheiStream.saveTo), to the bit.
 */
export class SlotTychei implements Rng {
  constructor(private readonly holder: TycheiWords, private readonly slot: number) {}

  next(): number {
    const w = this.holder.words;
    const o = this.slot * 4;
    let result: number;
    do {
      const top = tycheiInt32(w, o) >>> 11;
      const bot = (tycheiInt32(w, o) >>> 0) / 0x100000000;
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
