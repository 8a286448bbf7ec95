import { Flag, type World } from '../world/world';
import type { NeighbourBuffer, NeighbourIndex } from './neighbour-index';
import { UniformGrid, type UniformGridOptions } from './uniform-grid';

/** Options of a {@link LayeredGrid}. */
export interface LayeredGridOptions extends UniformGridOptions {
  /**
   * Edge of a cell of the static layer's candidate lists, metres (default 8). Every cell keeps the
   * statics that can lie within the query radius of a point in it, so smaller cells test fewer
   * candidates but keep more list entries (about pi (r + cell)^2 / cell^2 per static: at the
   * 25 m perception range, 43 with 8 m cells, 143 with 4 m; the tiled street at 10,000 people
   * holds 0.6 M entries, 2.4 MB, with 8 m and 2 M with 4 m, for no measurable speed difference).
   */
  staticCellM?: number;
  /**
   * Upper bound on the candidate-list entries, as a multiple of the static entities (default 160);
   * the list cell grows (doubles) until the lists fit, so memory stays O(statics).
   */
  maxListEntriesPerStatic?: number;
  /** Fewest static slots for which a static layer is worth building (default 64). */
  minStatics?: number;
}

// Flags copied into module constants (an imported binding read in a hot loop is slow under tsx).
const ACTIVE = Flag.active;
const MOVING = Flag.moving;
/** Indexed iff (flags & SKIP_MASK) === ACTIVE: live and not unperceivable. */
const SKIP_MASK = Flag.active | Flag.unperceivable;
/** After this many changes found in the frozen statics, the grid stops freezing (everything moves). */
const MAX_INVALIDATIONS = 3;
/** Queries in a row with one other radius after which the candidate lists are rebuilt for it. */
const SWITCH_AFTER = 256;
/**
 * Radius key of "no lists built / no radius pending" (metres): finite, so that the state scanner's
 * no-NaN rule holds, and far from any radius a query uses (lists are only used while listOk).
 */
const UNSET_RADIUS = -1e30;

/**
 * A neighbour index in two layers, for worlds whose first slots hold static objects (the crowd
 * creates the scene's shops, lamps, facades... first, slots [0, staticEnd), without Flag.moving,
 * and never moves nor removes them; about half the street's entities).
 *
 * - The static layer is the longest prefix of slots without Flag.moving (whose perceivable live
 *   entries have finite positions), frozen at a rebuild: a copy of their flags, uids and
 *   positions, and, built at the first query for a radius, per cell of a coarse grid the
 *   ascending list of the statics that can lie within that radius of a point of the cell. A
 *   query scans one list with the exact distance test: already in slot order, no sort. Queries
 *   with another radius (or a non-finite point) use a {@link UniformGrid} of the statics instead.
 * - The moving layer is a {@link UniformGrid} of the slots after the prefix, rebuilt each step.
 *
 * Every static slot is below every moving one, so the answer is the static part followed by
 * the moving part: exactly what {@link BruteForceIndex} returns (same slots, ascending, same
 * floating-point test). Each rebuild checks that the frozen slots kept their flags, uids and
 * positions (a linear pass, far cheaper than re-indexing them); if any changed, the layer is
 * dropped and frozen again, and after MAX_INVALIDATIONS changes the grid stops freezing, so it
 * stays exact (just not faster) for worlds whose non-moving entities do move. Flags are re-read
 * at query time as in UniformGrid.
 */
export class LayeredGrid implements NeighbourIndex {
  /** The moving layer: slots [staticEnd, count). */
  readonly moving: UniformGrid;
  /** The static layer as a plain grid (queries with a radius the lists are not built for). */
  readonly statics: UniformGrid;
  /** Frozen static prefix: slots [0, staticEnd); 0 when there is no static layer. */
  staticEnd = 0;
  /** Number of times the frozen statics were found changed. */
  invalidations = 0;

  private readonly staticCellM: number;
  private readonly maxListPerStatic: number;
  private readonly minStatics: number;

  // Frozen copies of the static prefix, indexed by slot.
  private sFlags = new Uint8Array(0);
  private sUid = new Int32Array(0);
  private sX = new Float64Array(0);
  private sY = new Float64Array(0);
  /** Indexed (live, perceivable) statics in the prefix. */
  private indexedStatics = 0;

  // Candidate lists of the static layer, for radius listRadius (valid iff listOk).
  private listBuilt = false;
  private listOk = false;
  private listRadius = UNSET_RADIUS;
  private pendingRadius = UNSET_RADIUS;
  private pendingRun = 0;
  /** List cell edge, metres, 1 / it, lower corner and size of the list grid. */
  listCellM = 1;
  private listInv = 1;
  private listMinX = 0;
  private listMinY = 0;
  private listCols = 0;
  private listRows = 0;
  /** listStart[c] .. listStart[c + 1]: the entries of cell c (row-major) in listItems. */
  private listStart = new Int32Array(1);
  /** Static slots, ascending within each cell. */
  private listItems = new Int32Array(0);

  constructor(options: LayeredGridOptions = {}) {
    this.moving = new UniformGrid(options);
    this.statics = new UniformGrid(options);
    const cell = options.staticCellM ?? 8;
    if (!(cell > 0) || !Number.isFinite(cell)) {
      throw new RangeError(`LayeredGrid staticCellM = ${String(cell)}; expected a finite number of metres above 0`);
    }
    const per = options.maxListEntriesPerStatic ?? 160;
    if (!(per >= 1) || !Number.isFinite(per)) {
      throw new RangeError(`LayeredGrid maxListEntriesPerStatic = ${String(per)}; expected a finite number >= 1`);
    }
    const min = options.minStatics ?? 64;
    if (!(min >= 1) || !Number.isInteger(min)) {
      throw new RangeError(`LayeredGrid minStatics = ${String(min)}; expected a whole number >= 1`);
    }
    this.staticCellM = cell;
    this.maxListPerStatic = per;
    this.minStatics = min;
  }

  /** Number of candidate-list entries held (0 when no lists are built): memory, 4 bytes each. */
  get listEntries(): number {
    return this.listOk ? this.listStart[this.listCols * this.listRows]! : 0;
  }

  rebuild(world: World): void {
    if (this.staticEnd > 0 && !this.staticsUnchanged(world)) {
      this.dropStatics();
      this.invalidations++;
    }
    if (this.staticEnd === 0 && this.invalidations < MAX_INVALIDATIONS) this.freeze(world);
    this.moving.rebuildRange(world, this.staticEnd, world.count);
  }

  query(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    out.clear();
    if (this.staticEnd > 0) this.queryStatics(world, x, y, radiusM, self, out);
    this.moving.queryAppend(world, x, y, radiusM, self, out);
  }

  // ---------------------------------------------------------------- static layer

  /** Whether every frozen slot kept its flags and uid, and every indexed one its position. */
  private staticsUnchanged(world: World): boolean {
    const k = this.staticEnd;
    if (world.count < k) return false;
    const { flags, uid, posX, posY } = world;
    const sF = this.sFlags;
    const sU = this.sUid;
    const sX = this.sX;
    const sY = this.sY;
    for (let i = 0; i < k; i++) {
      const f = flags[i]!;
      if (f !== sF[i] || uid[i] !== sU[i]) return false;
      // Indexed entries have finite positions (freeze), so !== is exact here.
      if ((f & SKIP_MASK) === ACTIVE && (posX[i] !== sX[i] || posY[i] !== sY[i])) return false;
    }
    return true;
  }

  private dropStatics(): void {
    this.staticEnd = 0;
    this.indexedStatics = 0;
    this.listBuilt = false;
    this.listOk = false;
    this.listRadius = UNSET_RADIUS;
    this.pendingRun = 0;
  }

  /** Freezes the longest prefix of non-moving slots (perceivable live ones at finite positions), if long enough. */
  private freeze(world: World): void {
    const { flags, uid, posX, posY } = world;
    const n = world.count;
    let k = 0;
    let indexed = 0;
    for (; k < n; k++) {
      const f = flags[k]!;
      if ((f & MOVING) !== 0) break;
      if ((f & SKIP_MASK) === ACTIVE) {
        const x = posX[k]!;
        const y = posY[k]!;
        if (x - x !== 0 || y - y !== 0) break;
        indexed++;
      }
    }
    if (k < this.minStatics) return;
    if (this.sFlags.length < k) {
      const cap = Math.max(k, this.sFlags.length * 2);
      this.sFlags = new Uint8Array(cap);
      this.sUid = new Int32Array(cap);
      this.sX = new Float64Array(cap);
      this.sY = new Float64Array(cap);
    }
    this.sFlags.set(flags.subarray(0, k));
    this.sUid.set(uid.subarray(0, k));
    this.sX.set(posX.subarray(0, k));
    this.sY.set(posY.subarray(0, k));
    this.staticEnd = k;
    this.indexedStatics = indexed;
    this.statics.rebuildRange(world, 0, k);
    this.listBuilt = false;
    this.listOk = false;
    this.listRadius = UNSET_RADIUS;
    this.pendingRun = 0;
  }

  /** Appends the static slots within `radiusM` of (x, y), ascending. */
  private queryStatics(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    if (radiusM !== this.listRadius) {
      if (radiusM === this.pendingRadius) this.pendingRun++;
      else {
        this.pendingRadius = radiusM;
        this.pendingRun = 1;
      }
      if (!this.listBuilt || this.pendingRun >= SWITCH_AFTER) this.buildLists(radiusM);
    } else {
      this.pendingRun = 0;
    }
    if (!this.listOk || radiusM !== this.listRadius || x - x !== 0 || y - y !== 0) {
      this.statics.queryAppend(world, x, y, radiusM, self, out);
      return;
    }
    const cx = Math.floor((x - this.listMinX) * this.listInv);
    const cy = Math.floor((y - this.listMinY) * this.listInv);
    // Outside the list grid (the statics' box grown by the reach): no static is in range.
    if (!(cx >= 0 && cx < this.listCols && cy >= 0 && cy < this.listRows)) return;
    const c = cy * this.listCols + cx;
    const begin = this.listStart[c]!;
    const end = this.listStart[c + 1]!;
    const first = out.count;
    if (out.ids.length < first + (end - begin)) {
      const b = new Int32Array(Math.max(first + (end - begin), out.ids.length * 2));
      b.set(out.ids.subarray(0, first));
      out.ids = b;
    }
    const ids = out.ids;
    const items = this.listItems;
    const sX = this.sX;
    const sY = this.sY;
    const r2 = radiusM * radiusM;
    let count = first;
    // Branch-free compaction with the reference's exact test (see UniformGrid.query).
    for (let k = begin; k < end; k++) {
      const s = items[k]!;
      const dx = sX[s]! - x;
      const dy = sY[s]! - y;
      ids[count] = s;
      count += +(dx * dx + dy * dy <= r2);
    }
    // Then drop self and the statics removed or made unperceivable since the rebuild.
    const flags = world.flags;
    let kept = first;
    for (let q = first; q < count; q++) {
      const s = ids[q]!;
      if (s !== self && (flags[s]! & SKIP_MASK) === ACTIVE) ids[kept++] = s;
    }
    out.count = kept;
  }

  /**
   * Builds the candidate lists for `radiusM`: per list cell, the indexed statics whose distance to
   * the cell's rectangle is at most the reach (the radius plus a margin far above any rounding of
   * the cell arithmetic), ascending. Leaves listOk false if the radius is not finite or the extent
   * overflows; grows the cell until the entries fit the budget.
   */
  private buildLists(radiusM: number): void {
    this.listBuilt = true;
    this.listRadius = radiusM;
    this.pendingRun = 0;
    this.listOk = false;
    const r = Math.abs(radiusM);
    if (!Number.isFinite(r) || this.indexedStatics === 0) return;
    const k = this.staticEnd;
    const sF = this.sFlags;
    const sX = this.sX;
    const sY = this.sY;
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let i = 0; i < k; i++) {
      if ((sF[i]! & SKIP_MASK) !== ACTIVE) continue;
      const x = sX[i]!;
      const y = sY[i]!;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
    const scale = Math.max(Math.abs(minX), Math.abs(maxX), Math.abs(minY), Math.abs(maxY));
    const budget = Math.ceil(this.indexedStatics * this.maxListPerStatic) + 4096;
    let cell = this.staticCellM;
    for (;;) {
      const margin = 1e-7 * (r + scale + cell) + 1e-9;
      const reach = r + margin;
      const gx = minX - reach;
      const gy = minY - reach;
      const cols = Math.floor((maxX + reach - gx) / cell) + 1;
      const rows = Math.floor((maxY + reach - gy) / cell) + 1;
      if (!Number.isFinite(gx) || !Number.isFinite(gy) || !Number.isFinite(cols * rows)) return;
      if (cols * rows > budget) {
        cell *= 2;
        continue;
      }
      const cells = cols * rows;
      const start = new Int32Array(cells + 1);
      // Pass 1: entries per cell (into start[c + 1]); stop early past the budget.
      let total = 0;
      for (let i = 0; i < k && total <= budget; i++) {
        if ((sF[i]! & SKIP_MASK) !== ACTIVE) continue;
        total += this.visitCells(sX[i]!, sY[i]!, reach, cell, gx, gy, cols, rows, start, null, 0);
      }
      if (total > budget) {
        cell *= 2;
        continue;
      }
      for (let c = 0; c < cells; c++) start[c + 1]! += start[c]!;
      // Pass 2: fill in ascending slot order, a cursor per cell.
      const items = new Int32Array(Math.max(1, total));
      const cursor = start.slice(0, cells);
      for (let i = 0; i < k; i++) {
        if ((sF[i]! & SKIP_MASK) !== ACTIVE) continue;
        this.visitCells(sX[i]!, sY[i]!, reach, cell, gx, gy, cols, rows, cursor, items, i);
      }
      this.listCellM = cell;
      this.listInv = 1 / cell;
      this.listMinX = gx;
      this.listMinY = gy;
      this.listCols = cols;
      this.listRows = rows;
      this.listStart = start;
      this.listItems = items;
      this.listOk = true;
      return;
    }
  }

  /**
   * For a static at (x, y): every list cell whose rectangle lies within `reach` of it. Without
   * `items`, counts them into at[c + 1] and returns how many; with it, writes `slot` at at[c]++.
   */
  private visitCells(x: number, y: number, reach: number, cell: number, gx: number, gy: number, cols: number, rows: number, at: Int32Array, items: Int32Array | null, slot: number): number {
    let c0 = Math.floor((x - reach - gx) / cell);
    let c1 = Math.floor((x + reach - gx) / cell);
    let r0 = Math.floor((y - reach - gy) / cell);
    let r1 = Math.floor((y + reach - gy) / cell);
    if (c0 < 0) c0 = 0;
    if (r0 < 0) r0 = 0;
    if (c1 > cols - 1) c1 = cols - 1;
    if (r1 > rows - 1) r1 = rows - 1;
    const reach2 = reach * reach;
    let n = 0;
    for (let row = r0; row <= r1; row++) {
      const y0 = gy + row * cell;
      const ey = y < y0 ? y0 - y : y > y0 + cell ? y - (y0 + cell) : 0;
      for (let col = c0; col <= c1; col++) {
        const x0 = gx + col * cell;
        const ex = x < x0 ? x0 - x : x > x0 + cell ? x - (x0 + cell) : 0;
        if (ex * ex + ey * ey > reach2) continue;
        const c = row * cols + col;
        if (items === null) at[c + 1]!++;
        else items[at[c]!++] = slot;
        n++;
      }
    }
    return n;
  }
}
