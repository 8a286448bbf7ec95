import type { Rng } from '../random/rng-streams';

/** How a run's decision draws (look decision, gaze durations) are sampled: see StratifiedDraws. */
export type DecisionSampling = 'stratified' | 'independent';

/** Draws per block of one key: each block of STRATA_BLOCK draws of a key covers every 1/STRATA_BLOCK stratum of [0, 1) once. */
export const STRATA_BLOCK = 8;

/** Largest double below 1: the cap of a draw, so (perm + v) / B stays in [0, 1) whatever the rounding. */
const BELOW_ONE = 1 - 2 ** -53;

/**
 * Stratified ("shuffle bag") uniform draws per key, for the run's decision draws. The j-th draw of
 * a key within its current block of B = STRATA_BLOCK is u = (perm[j] + v) / B, with perm a fresh
 * seeded permutation of 0..B-1 per block and v a fresh uniform per draw. Every single draw is
 * exactly uniform on [0, 1) (a uniformly random stratum, then uniform within it), but each
 * complete block of a key hits each stratum once, so a run's realised frequencies (u < p) and
 * mean durations (a monotone function of u) follow the configured ones far more closely than
 * independent draws do: the variance of a count or a sum over n draws falls from O(n) to about
 * that of the last, incomplete block. This is stratified sampling (Latin-hypercube style in one
 * dimension), the idea of the games' "shuffle bag".
 *
 * Keys are small integers chosen by the caller (a decision-table type for the look, a type or a
 * fallback direction for the duration). All keys share one source stream, a run-level stream
 * (not a subject's), consumed in the deterministic order of the calls. Allocation-free after
 * construction.
 */
export class StratifiedDraws {
  /** perm[key * B + j]: stratum of the j-th draw in the key's current block. */
  private readonly perm: Uint8Array;
  /** Draws already taken from each key's current block (B = block exhausted, refilled on the next draw). */
  private readonly pos: Int32Array;

  constructor(private readonly source: Rng, readonly keys: number) {
    this.perm = new Uint8Array(keys * STRATA_BLOCK);
    this.pos = new Int32Array(keys).fill(STRATA_BLOCK);
  }

  /** The next stratified uniform in [0, 1) of `key` (0 <= key < keys). */
  draw(key: number): number {
    const B = STRATA_BLOCK;
    const base = key * B;
    let j = this.pos[key]!;
    if (j >= B) {
      // A fresh block: Fisher-Yates shuffle of 0..B-1 from the source stream.
      const perm = this.perm;
      for (let i = 0; i < B; i++) perm[base + i] = i;
      for (let i = B - 1; i > 0; i--) {
        const k = Math.floor(this.source.next() * (i + 1));
        const t = perm[base + i]!;
        perm[base + i] = perm[base + k]!;
        perm[base + k] = t;
      }
      j = 0;
    }
    this.pos[key] = j + 1;
    const u = (this.perm[base + j]! + this.source.next()) / B;
    return u < 1 ? u : BELOW_ONE;
  }
}

/**
 * An Rng view of one key of a StratifiedDraws, for code that takes an Rng (drawDuration). With
 * `draws` null it is the plain `shadow` generator (independent sampling). With `draws` set it
 * still advances `shadow` once per draw and discards the value, so the subject's own stream is
 * consumed exactly as with independent sampling and its other draws (the weighted pick, the
 * fallback direction, watchfulness) are the same in both modes. Reused, never allocated per draw.
 */
export class StratifiedRng implements Rng {
  draws: StratifiedDraws | null = null;
  shadow: Rng | null = null;
  key = 0;
  next(): number {
    const v = this.shadow!.next();
    return this.draws === null ? v : this.draws.draw(this.key);
  }
}
