import type { UniformGrid } from '../sim/spatial/uniform-grid';
import { pairClass, PAIR_CLASSES, type PairThresholds } from './pair-classification';

/** Counters per item in the kernel's cell-ordered scratch: PAIR_CLASSES used, the last one a bin for dropped pairs. */
const STRIDE = 16;
const BIN = STRIDE - 1;

/**
 * The fast all-pairs perception kernel of the standard workload: given a rebuilt
 * {@link UniformGrid} and every agent's facing, classifies every ordered pair within the public
 * radius exactly as {@link classifyPair} does, and counts the classes per agent.
 *
 * Why it is fast (about 10 to 20 times fewer cycles than querying the grid per agent):
 * - each unordered pair is distance-tested once (a half stencil: the rest of the agent's own row
 *   of cells, then the full rows above), and classified for both directions, sharing the zone
 *   and the thresholds scaled by d^2;
 * - everything is read in cell order (positions and facings are copied into the grid's item
 *   order, counters are kept per item and scattered back to slots at the end), so neighbours
 *   are near in memory;
 * - no branches that the data decides: in-range candidates are compacted into a buffer with an
 *   arithmetic increment, and the class comes from a table indexed by the zone and by how many
 *   of the (sorted) angle thresholds the pair passes; V8 compiles `+(a < b)` without a branch;
 * - no sqrt and no atan2 (squared distances, signed squared cosines), no allocation.
 */
export class PerceptionKernel {
  private itemCounts = new Int32Array(0);
  private itemFx = new Float64Array(0);
  private itemFy = new Float64Array(0);
  private candidates = new Int32Array(1024);
  /** Class code (or BIN) by zone * 5 + number of angle thresholds passed. */
  private readonly table = new Int32Array(4 * 5);
  /** The four angle thresholds (signed squared cosines), sorted descending. */
  private readonly sortedThresholds: Float64Array;

  constructor(private readonly t: PairThresholds) {
    const thr = [t.central, t.peripheral, t.socialSeen, t.publicSeen].sort((a, b) => b - a);
    this.sortedThresholds = Float64Array.from(thr);
    // Sorted descending, "s >= thr[j] * d2" holds exactly for j >= 4 - q where q is how many hold
    // (d2 >= 0 keeps the products sorted). So the class depends only on (zone, q): ask the
    // reference classifier at d2 = 1 with s on the interval's edge, thr[4 - q] (q = 0: below all).
    // Equal thresholds leave some q impossible; their entries are never read.
    for (let zone = 0; zone < 4; zone++) {
      for (let q = 0; q <= 4; q++) {
        const s = q === 0 ? thr[3]! - 1 : thr[4 - q]!;
        const code = pairClass(t, zone, s, 1);
        this.table[zone * 5 + q] = code < 0 ? BIN : code;
      }
    }
  }

  /**
   * Classifies every ordered pair within the public radius. `fx`, `fy`: facing unit vectors by
   * slot. The grid must have been rebuilt over the current positions. Overwrites
   * `counts[slot * PAIR_CLASSES + code]` for every slot below counts.length / PAIR_CLASSES and
   * returns the surviving pairs (those not dropped).
   */
  run(grid: UniformGrid, fx: Float64Array, fy: Float64Array, counts: Int32Array): number {
    const n = grid.itemCount;
    if (this.itemFx.length < n) {
      const cap = Math.max(n, this.itemFx.length * 2);
      this.itemFx = new Float64Array(cap);
      this.itemFy = new Float64Array(cap);
      this.itemCounts = new Int32Array(cap * STRIDE);
    }
    const items = grid.cellItems;
    const ifx = this.itemFx;
    const ify = this.itemFy;
    for (let k = 0; k < n; k++) {
      const s = items[k]!;
      ifx[k] = fx[s]!;
      ify[k] = fy[s]!;
    }
    const ic = this.itemCounts;
    ic.fill(0, 0, n * STRIDE);

    const t = this.t;
    const i2 = t.intimate2;
    const p2 = t.personal2;
    const s2 = t.social2;
    const P2 = t.public2;
    const th = this.sortedThresholds;
    const T0 = th[0]!;
    const T1 = th[1]!;
    const T2 = th[2]!;
    const T3 = th[3]!;
    const table = this.table;
    const start = grid.cellStart;
    const ix = grid.itemX;
    const iy = grid.itemY;
    const cols = grid.cols;
    const rows = grid.rows;
    // Cells on each side that cover the public radius from anywhere in a cell, padded by far more
    // than the rounding of the cell computation (so a radius of exactly 2 cells stays 2 cells
    // only if the cell is a hair larger: see PerceptionWorkload's default cell size).
    const radius = Math.sqrt(P2);
    const pad = (Math.abs(grid.minX) + Math.abs(grid.minY) + (cols + rows) * grid.cellM + radius) * 1e-12;
    const reach = Math.ceil((radius + pad) * grid.invCellM);
    // The most candidates one agent can have: everything in its block of cells.
    if (this.candidates.length < n) this.candidates = new Int32Array(Math.max(n, this.candidates.length * 2));
    const buf = this.candidates;

    for (let cy = 0; cy < rows; cy++) {
      const r1 = cy + reach > rows - 1 ? rows - 1 : cy + reach;
      for (let cx = 0; cx < cols; cx++) {
        const c = cy * cols + cx;
        const kEnd = start[c + 1]!;
        const kBegin = start[c]!;
        if (kBegin === kEnd) continue;
        const c0 = cx - reach < 0 ? 0 : cx - reach;
        const c1 = cx + reach > cols - 1 ? cols - 1 : cx + reach;
        const ownEnd = start[cy * cols + c1 + 1]!;
        for (let k = kBegin; k < kEnd; k++) {
          const x = ix[k]!;
          const y = iy[k]!;
          // Half stencil: later items of this row's block, then the rows above.
          let nb = 0;
          for (let m = k + 1; m < ownEnd; m++) {
            const dx = ix[m]! - x;
            const dy = iy[m]! - y;
            buf[nb] = m;
            nb += +(dx * dx + dy * dy <= P2);
          }
          for (let r = cy + 1; r <= r1; r++) {
            const e = start[r * cols + c1 + 1]!;
            for (let m = start[r * cols + c0]!; m < e; m++) {
              const dx = ix[m]! - x;
              const dy = iy[m]! - y;
              buf[nb] = m;
              nb += +(dx * dx + dy * dy <= P2);
            }
          }
          const fxk = ifx[k]!;
          const fyk = ify[k]!;
          const baseK = k * STRIDE;
          for (let q = 0; q < nb; q++) {
            const m = buf[q]!;
            const dx = ix[m]! - x;
            const dy = iy[m]! - y;
            const d2 = dx * dx + dy * dy;
            const zone5 = (+(d2 >= i2) + +(d2 >= p2) + +(d2 >= s2)) * 5;
            const t0 = T0 * d2;
            const t1 = T1 * d2;
            const t2 = T2 * d2;
            const t3 = T3 * d2;
            // k sees m: offset (dx, dy).
            const a = dx * fxk + dy * fyk;
            const sa = a * Math.abs(a);
            ic[baseK + table[zone5 + +(sa >= t0) + +(sa >= t1) + +(sa >= t2) + +(sa >= t3)]!]!++;
            // m sees k: offset (-dx, -dy); -(p + q) is exactly (-dx) * fx + (-dy) * fy.
            const b = -(dx * ifx[m]! + dy * ify[m]!);
            const sb = b * Math.abs(b);
            ic[m * STRIDE + table[zone5 + +(sb >= t0) + +(sb >= t1) + +(sb >= t2) + +(sb >= t3)]!]!++;
          }
        }
      }
    }

    // Scatter the per-item counters back to slots, and total the survivors.
    counts.fill(0);
    const classes = PAIR_CLASSES;
    let pairs = 0;
    for (let k = 0; k < n; k++) {
      const dst = items[k]! * classes;
      const src = k * STRIDE;
      for (let c = 0; c < classes; c++) {
        const v = ic[src + c]!;
        counts[dst + c] = v;
        pairs += v;
      }
    }
    return pairs;
  }
}
