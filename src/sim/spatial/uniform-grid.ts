import { Flag, type World } from '../world/world';
import type { NeighbourBuffer, NeighbourIndex } from './neighbour-index';
import { sortSlotRange } from './sort-slots';

/** Options of a {@link UniformGrid}. */
export interface UniformGridOptions {
  /**
   * Edge of a square cell, metres. Smaller cells test fewer candidates per query but visit more
   * cells; about a third to a whole of the most common query radius works well (default 4 m:
   * the perception range of 25 m visits 13 x 13 cells, the 7.6 m public zone 4 x 4 to 5 x 5).
   */
  cellSizeM?: number;
  /**
   * Upper bound on the number of cells, as a multiple of the entities indexed (default 4). When
   * the entities spread so far apart that more cells would be needed (huge coordinates, outliers),
   * the cell size grows for that rebuild instead, so memory stays O(n) whatever the coordinates.
   */
  maxCellsPerEntity?: number;
}

// Flags copied into module constants: an imported binding read in a hot loop is much slower
// under node's module loaders (tsx, vitest) than a local constant.
const ACTIVE = Flag.active;
/** Indexed iff (flags & SKIP_MASK) === ACTIVE: live and not unperceivable. */
const SKIP_MASK = Flag.active | Flag.unperceivable;

/** Replaces `out.ids` by a larger array holding at least `need` slots, keeping the first `keep`; returns it. */
function growIds(out: NeighbourBuffer, need: number, keep: number): Int32Array {
  const b = new Int32Array(Math.max(need, out.ids.length * 2));
  b.set(out.ids.subarray(0, keep));
  out.ids = b;
  return b;
}

/** Results longer than this are sorted through the bit set (shorter ones by insertion: cheaper). */
const BITSET_MIN = 12;
/** Most words of the bit set scanned per slot sorted before the merge sort is used instead. */
const BITSET_WORDS_PER_ITEM = 16;

/** Fewest cells the grid may always use, whatever the number of entities. */
const MIN_CELL_BUDGET = 1024;

/**
 * A uniform grid over flat typed arrays, rebuilt from the world's positions once per step: the
 * usual winner for many moving agents. A counting sort puts the indexed slots in cell order
 * (row-major, so a row of neighbouring cells is one contiguous run of `cellItems`) and, within a
 * cell, in ascending slot order; positions are copied beside them for locality.
 *
 * Bounds are the box of the indexed entities at each rebuild, so there are no fixed bounds to
 * leave; query points outside it clamp to the border cells (clamping is monotonic, so no
 * neighbour is missed). Entities with a non-finite position go to a small side list that every
 * query tests exactly as the reference does.
 *
 * `query` returns exactly what {@link BruteForceIndex} returns for the same world: live,
 * perceivable slots other than `self` with `dx*dx + dy*dy <= r*r` (the same floating-point
 * expression), in ascending slot order. Contract: call `rebuild` after the entities moved and
 * before querying (Simulation does so each step); flags are re-read at query time, so an entity
 * removed after the rebuild is not returned, but one added or moved after it is only seen from
 * the next rebuild.
 *
 * Buffers grow only when the world or the number of cells grows; otherwise a rebuild and a query
 * allocate nothing.
 */
export class UniformGrid implements NeighbourIndex {
  /** Configured cell edge, metres. */
  readonly cellSizeM: number;
  private readonly maxCellsPerEntity: number;

  /** Cell edge used by the last rebuild, metres (>= cellSizeM; larger only for huge extents). */
  cellM = 1;
  /** 1 / cellM. */
  invCellM = 1;
  /** Lower corner of the grid (the indexed entities' minimum x and y at the last rebuild), metres. */
  minX = 0;
  minY = 0;
  /** Number of cell columns (along x) and rows (along y). */
  cols = 1;
  rows = 1;
  /** Number of indexed entities (in cells; the side list not included). */
  itemCount = 0;

  /** cellStart[c] is the first index in `cellItems` of cell c (row-major, c = row * cols + col); cellStart[cells] = itemCount. */
  cellStart = new Int32Array(MIN_CELL_BUDGET + 1);
  /** Number of entities in each cell. */
  cellCount = new Int32Array(MIN_CELL_BUDGET);
  /** Slots in cell order, ascending within each cell. */
  cellItems = new Int32Array(0);
  /** Positions of `cellItems[k]`, metres (copies, for locality). */
  itemX = new Float64Array(0);
  itemY = new Float64Array(0);
  /** Cell of each slot at the last rebuild, -1 if not indexed. */
  slotCell = new Int32Array(0);

  /** Indexed slots whose position is not finite: tested by every query (rare; usually empty). */
  private oddSlots = new Int32Array(16);
  private oddCount = 0;
  /** Scratch for the merge sort of large results. */
  private scratch = new Int32Array(0);
  /** Bit set over slots for {@link sortByBits} (all zero between queries); sized at rebuild to the world's capacity. */
  private bits = new Int32Array(0);

  constructor(options: UniformGridOptions = {}) {
    const cell = options.cellSizeM ?? 4;
    if (!(cell > 0) || !Number.isFinite(cell)) {
      throw new RangeError(`UniformGrid cellSizeM = ${String(cell)}; expected a finite number of metres above 0`);
    }
    const per = options.maxCellsPerEntity ?? 4;
    if (!(per >= 1) || !Number.isFinite(per)) {
      throw new RangeError(`UniformGrid maxCellsPerEntity = ${String(per)}; expected a finite number >= 1`);
    }
    this.cellSizeM = cell;
    this.maxCellsPerEntity = per;
  }

  /** Number of cells of the last rebuild. */
  get cellTotal(): number {
    return this.cols * this.rows;
  }

  rebuild(world: World): void {
    this.rebuildRange(world, 0, world.count);
  }

  /**
   * Rebuilds the index from the slots [from, to) only (clamped to [0, world.count)): the others are
   * not indexed. Used by LayeredGrid to index the moving entities apart from the static ones.
   */
  rebuildRange(world: World, from: number, to: number): void {
    const n = Math.min(to, world.count);
    const lo = Math.max(0, Math.min(from, n));
    const { flags, posX, posY } = world;
    if (this.slotCell.length < world.capacity) this.slotCell = new Int32Array(world.capacity);
    if (this.bits.length < (world.capacity >>> 5) + 1) this.bits = new Int32Array((world.capacity >>> 5) + 1);
    const slotCell = this.slotCell;
    slotCell.fill(-1, 0, lo);
    slotCell.fill(-1, n, world.count);

    // Pass 1: which slots are indexed, and the box around the finite ones.
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    let finite = 0;
    this.oddCount = 0;
    for (let i = lo; i < n; i++) {
      const f = flags[i]!;
      slotCell[i] = -1;
      if ((f & SKIP_MASK) !== ACTIVE) continue;
      const x = posX[i]!;
      const y = posY[i]!;
      if (x - x !== 0 || y - y !== 0) {
        // NaN or infinite: kept aside and tested by every query.
        this.pushOdd(i);
        continue;
      }
      finite++;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
    if (finite === 0) {
      minX = 0; minY = 0; maxX = 0; maxY = 0;
    }

    // Cell size: the configured one, grown only if the box would need too many cells.
    const budget = Math.max(MIN_CELL_BUDGET, Math.ceil(finite * this.maxCellsPerEntity));
    const w = maxX - minX;
    const hgt = maxY - minY;
    let cell = this.cellSizeM;
    let cols = Math.floor(w / cell) + 1;
    let rows = Math.floor(hgt / cell) + 1;
    if (!(cols * rows <= budget)) {
      // Smallest cell with (w / cell + 1) * (h / cell + 1) <= budget: the positive root of
      // (budget - 1) c^2 - (w + h) c - w h = 0; then nudged up until the floors fit too.
      const b1 = budget - 1;
      cell = Math.max(cell, (w + hgt + Math.sqrt((w + hgt) * (w + hgt) + 4 * b1 * w * hgt)) / (2 * b1));
      for (;;) {
        if (!Number.isFinite(cell)) {
          // Extent beyond the float range: one cell (still exact, just not fast).
          cols = 1;
          rows = 1;
          break;
        }
        cols = Math.floor(w / cell) + 1;
        rows = Math.floor(hgt / cell) + 1;
        if (cols * rows <= budget) break;
        cell *= 1.01;
      }
    }
    this.cellM = cell;
    this.invCellM = 1 / cell;
    this.minX = minX;
    this.minY = minY;
    this.cols = cols;
    this.rows = rows;
    const cells = cols * rows;
    if (this.cellCount.length < cells) {
      const cap = Math.max(cells, this.cellCount.length * 2);
      this.cellCount = new Int32Array(cap);
      this.cellStart = new Int32Array(cap + 1);
    }
    if (this.cellItems.length < finite) {
      const cap = Math.max(finite, this.cellItems.length * 2, 64);
      this.cellItems = new Int32Array(cap);
      this.itemX = new Float64Array(cap);
      this.itemY = new Float64Array(cap);
    }
    const cellCount = this.cellCount;
    const cellStart = this.cellStart;
    cellCount.fill(0, 0, cells);

    // Pass 2: the cell of each indexed slot, and the count per cell.
    const inv = this.invCellM;
    const lastCol = cols - 1;
    const lastRow = rows - 1;
    for (let i = lo; i < n; i++) {
      const f = flags[i]!;
      if ((f & SKIP_MASK) !== ACTIVE) continue;
      const x = posX[i]!;
      const y = posY[i]!;
      if (x - x !== 0 || y - y !== 0) continue;
      let cx = Math.floor((x - minX) * inv);
      let cy = Math.floor((y - minY) * inv);
      // x >= minX, so only rounding at the far edge or a NaN (infinite extent) needs clamping.
      if (!(cx <= lastCol)) cx = lastCol;
      if (!(cy <= lastRow)) cy = lastRow;
      if (!(cx >= 0)) cx = 0;
      if (!(cy >= 0)) cy = 0;
      const c = cy * cols + cx;
      slotCell[i] = c;
      cellCount[c]!++;
    }

    // Prefix sums: cellStart; then the counting sort's placement, in ascending slot order.
    let acc = 0;
    for (let c = 0; c < cells; c++) {
      cellStart[c] = acc;
      acc += cellCount[c]!;
    }
    cellStart[cells] = acc;
    this.itemCount = acc;
    // cellCount is reused as the fill cursor, then restored by construction.
    cellCount.fill(0, 0, cells);
    const items = this.cellItems;
    const ix = this.itemX;
    const iy = this.itemY;
    for (let i = lo; i < n; i++) {
      const c = slotCell[i]!;
      if (c < 0) continue;
      const k = cellStart[c]! + cellCount[c]!++;
      items[k] = i;
      ix[k] = posX[i]!;
      iy[k] = posY[i]!;
    }
  }

  query(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    out.clear();
    this.queryAppend(world, x, y, radiusM, self, out);
  }

  /**
   * Like `query`, but appends to `out` (keeping its first `out.count` entries) and sorts only the
   * appended part: the appended slots are ascending among themselves, not merged with the kept ones.
   */
  queryAppend(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    const first = out.count;
    const r2 = radiusM * radiusM;
    const flags = world.flags;
    if (this.itemCount > 0 && r2 >= 0) {
      // Cell range of the query box, padded by a hair so that rounding at the box edge never
      // loses a neighbour the exact test below accepts; clamped to the grid (monotonic).
      const pad = (Math.abs(x) + Math.abs(y) + radiusM) * 1e-9;
      const reach = Math.abs(radiusM) + pad;
      const inv = this.invCellM;
      const cols = this.cols;
      let c0 = Math.floor((x - reach - this.minX) * inv);
      let c1 = Math.floor((x + reach - this.minX) * inv);
      let r0 = Math.floor((y - reach - this.minY) * inv);
      let r1 = Math.floor((y + reach - this.minY) * inv);
      if (!(c0 >= 0)) c0 = 0;
      if (!(r0 >= 0)) r0 = 0;
      if (!(c1 <= cols - 1)) c1 = cols - 1;
      if (!(r1 <= this.rows - 1)) r1 = this.rows - 1;
      // A query point that is not finite: scan every cell and let the exact test decide, as the
      // reference does (it accepts nothing for NaN, everything finite for infinite x and radius).
      if (x - x !== 0 || y - y !== 0) {
        c0 = 0; c1 = cols - 1; r0 = 0; r1 = this.rows - 1;
      }
      if (c0 <= c1) {
        const start = this.cellStart;
        const items = this.cellItems;
        const ix = this.itemX;
        const iy = this.itemY;
        let ids = out.ids;
        let count = first;
        for (let row = r0; row <= r1; row++) {
          // A row of neighbouring cells is one contiguous run of items.
          const base = row * cols;
          const begin = start[base + c0]!;
          const end = start[base + c1 + 1]!;
          if (ids.length < count + (end - begin)) ids = growIds(out, count + (end - begin), count);
          // Branch-free compaction: write every candidate, advance only past those in range (the
          // in-range test is a coin flip for the branch predictor; `+(a <= b)` compiles to no branch).
          for (let k = begin; k < end; k++) {
            const dx = ix[k]! - x;
            const dy = iy[k]! - y;
            ids[count] = items[k]!;
            count += +(dx * dx + dy * dy <= r2);
          }
        }
        // Then drop self and the entities removed or made unperceivable since the rebuild.
        let kept = first;
        for (let q = first; q < count; q++) {
          const sl = ids[q]!;
          if (sl !== self && (flags[sl]! & SKIP_MASK) === ACTIVE) ids[kept++] = sl;
        }
        out.count = kept;
      }
    }
    if (this.oddCount > 0) {
      const { posX, posY } = world;
      for (let j = 0; j < this.oddCount; j++) {
        const s = this.oddSlots[j]!;
        if (s === self) continue;
        const f = flags[s]!;
        if ((f & SKIP_MASK) !== ACTIVE) continue;
        const dx = posX[s]! - x;
        const dy = posY[s]! - y;
        if (dx * dx + dy * dy <= r2) out.push(s);
      }
    }
    const m = out.count - first;
    if (m > BITSET_MIN) {
      if (!this.sortByBits(out.ids, first, out.count)) {
        if (this.scratch.length < out.count) this.scratch = new Int32Array(Math.max(out.count, this.scratch.length * 2));
        sortSlotRange(out.ids, first, out.count, this.scratch);
      }
    } else if (m > 1) {
      sortSlotRange(out.ids, first, out.count, this.scratch);
    }
  }

  /**
   * Sorts the distinct slots ids[from, to) ascending through a bit set over their range: sets a
   * bit per slot, then reads the words of the range in order, lowest bit first, clearing them
   * (so the set is all zero again afterwards). A query's result holds every slot at most once
   * (each indexed slot is in exactly one cell or in the side list), so this is exact; it costs
   * two linear passes plus a scan of (max - min) / 32 words, against the merge sort's n log n
   * steps with unpredictable branches. Returns false, changing nothing, when the range is too
   * sparse for the scan to pay (more than BITSET_WORDS_PER_ITEM words per slot), or the set is
   * too small for it (only when the world outgrew the last rebuild).
   */
  private sortByBits(ids: Int32Array, from: number, to: number): boolean {
    let min = ids[from]!;
    let max = min;
    for (let i = from + 1; i < to; i++) {
      const v = ids[i]!;
      if (v < min) min = v;
      if (v > max) max = v;
    }
    const w0 = min >>> 5;
    const w1 = max >>> 5;
    const bits = this.bits;
    if (w1 >= bits.length || w1 - w0 > BITSET_WORDS_PER_ITEM * (to - from) + 16) return false;
    for (let i = from; i < to; i++) {
      const v = ids[i]!;
      bits[v >>> 5]! |= 1 << (v & 31);
    }
    let o = from;
    for (let wi = w0; wi <= w1; wi++) {
      let word = bits[wi]!;
      if (word === 0) continue;
      bits[wi] = 0;
      const base = wi << 5;
      while (word !== 0) {
        const low = word & -word;
        ids[o++] = base + 31 - Math.clz32(low);
        word ^= low;
      }
    }
    return true;
  }

  private pushOdd(slot: number): void {
    if (this.oddCount === this.oddSlots.length) {
      const b = new Int32Array(this.oddSlots.length * 2);
      b.set(this.oddSlots);
      this.oddSlots = b;
    }
    this.oddSlots[this.oddCount++] = slot;
  }
}
