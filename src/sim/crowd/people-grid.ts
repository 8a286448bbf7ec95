import type { NeighbourBuffer } from '../spatial/neighbour-index';
import { Flag, type World } from '../world/world';

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
/** Indexed iff (flags & MASK) === WANT: live, a person, not unperceivable (as ctx.index holds people). */
const MASK = Flag.active | Flag.person | Flag.unperceivable;
const WANT = Flag.active | Flag.person;

/**
 * The crowd's own neighbour grid of PEOPLE only, for steering (avoidance and separation within the
 * scene's sense radius, a few metres). The simulation's index holds every perceivable entity (a
 * street's shop windows and pickets outnumber its people), so a steering query there visits and
 * sorts many objects that steering skips; this grid holds only the people, over fixed bounds (the
 * whole tile plan), rebuilt by a counting sort from a range of slots (the dynamic ones: static
 * objects never become people), so its cost is linear in the slots scanned plus the cells.
 *
 * `query` returns exactly the people ctx.index would return for the same positions and radius:
 * live, perceivable person slots other than `self` with `dx*dx + dy*dy <= r*r` (the same
 * floating-point expression, on the positions copied at `rebuild`), in ascending slot order.
 * Like the index, flags are re-read at query time, so a person removed after the rebuild is not
 * returned. Points outside the bounds clamp to the border cells (monotonic, so nothing is missed);
 * non-finite positions go to a side list every query tests. Allocates nothing once the buffers
 * have grown to the crowd's size.
 */
export class PeopleGrid {
  /** Cell edge, metres. */
  readonly cellM: number;
  private readonly inv: number;
  /** Lower corner of the bounds, metres (world coordinates). */
  readonly minX: number;
  readonly minY: number;
  readonly cols: number;
  readonly rows: number;
  itemCount = 0;
  private readonly cellStart: Int32Array;
  private items = new Int32Array(0);
  private itemX = new Float64Array(0);
  private itemY = new Float64Array(0);
  private slotCell = new Int32Array(0);
  private odd = new Int32Array(16);
  private oddCount = 0;
  /** Query point and radius (scratch). */
  private readonly q = new Float64Array(3);
  /** Radius of `queryAround`, metres. */
  readonly aroundM: number;

  /**
   * Bounds (world metres) the people normally stay in, the cell edge (metres; about the query
   * radius works well) and the radius of `queryAround` (metres).
   */
  constructor(minX: number, minY: number, maxX: number, maxY: number, cellM: number, aroundM: number) {
    this.aroundM = aroundM;
    if (!(cellM > 0) || !Number.isFinite(cellM)) throw new RangeError(`PeopleGrid cellM = ${String(cellM)}; expected a finite number of metres above 0`);
    if (!(maxX >= minX && maxY >= minY)) throw new RangeError(`PeopleGrid bounds [${minX}, ${maxX}] x [${minY}, ${maxY}]; expected min <= max`);
    this.cellM = cellM;
    this.inv = 1 / cellM;
    this.minX = minX;
    this.minY = minY;
    this.cols = Math.floor((maxX - minX) / cellM) + 1;
    this.rows = Math.floor((maxY - minY) / cellM) + 1;
    const cells = this.cols * this.rows;
    this.cellStart = new Int32Array(cells + 1);
  }

  /** Rebuilds from the people among slots [from, world.count) at their current positions. */
  rebuild(world: World, from: number): void {
    const n = world.count;
    const { flags, posX, posY } = world;
    if (this.slotCell.length < world.capacity) this.slotCell = new Int32Array(world.capacity);
    if (this.items.length < n - from) {
      const cap = Math.max(n - from, this.items.length * 2, 64);
      this.items = new Int32Array(cap); this.itemX = new Float64Array(cap); this.itemY = new Float64Array(cap);
    }
    const slotCell = this.slotCell, cellStart = this.cellStart;
    const cols = this.cols, lastCol = cols - 1, lastRow = this.rows - 1, inv = this.inv, minX = this.minX, minY = this.minY;
    const cells = cols * this.rows;
    // Counting sort with one array: counts into cellStart[c], a running sum turns them into the
    // end of each cell's run, and a descending scatter moves each end back to the run's start
    // (items of a cell stay in ascending slot order).
    cellStart.fill(0);
    this.oddCount = 0;
    for (let i = from; i < n; i++) {
      slotCell[i] = -1;
      if ((flags[i]! & MASK) !== WANT) continue;
      const x = posX[i]!, y = posY[i]!;
      if (x - x !== 0 || y - y !== 0) { this.pushOdd(i); continue; }
      let cx = Math.floor((x - minX) * inv), cy = Math.floor((y - minY) * inv);
      if (!(cx >= 0)) cx = 0; else if (cx > lastCol) cx = lastCol;
      if (!(cy >= 0)) cy = 0; else if (cy > lastRow) cy = lastRow;
      const c = cy * cols + cx;
      slotCell[i] = c;
      cellStart[c]!++;
    }
    let acc = 0;
    for (let c = 0; c < cells; c++) { acc += cellStart[c]!; cellStart[c] = acc; }
    cellStart[cells] = acc;
    this.itemCount = acc;
    const items = this.items, ix = this.itemX, iy = this.itemY;
    for (let i = n - 1; i >= from; i--) {
      const c = slotCell[i]!;
      if (c < 0) continue;
      const k = --cellStart[c]!;
      items[k] = i; ix[k] = posX[i]!; iy[k] = posY[i]!;
    }
  }

  /** Clears `out`, then fills it with the people within `radiusM` of (x, y) except `self`, ascending. */
  query(world: World, x: number, y: number, radiusM: number, self: number, out: NeighbourBuffer): void {
    const q = this.q;
    q[0] = x; q[1] = y; q[2] = radiusM;
    this.scan(world, self, out);
  }

  /**
   * As `query` around the person in `self` (at its current position) with the radius given at
   * construction: the steering call, which passes no numbers (V8 boxes numbers passed to calls).
   */
  queryAround(world: World, self: number, out: NeighbourBuffer): void {
    const q = this.q;
    q[0] = world.posX[self]!; q[1] = world.posY[self]!; q[2] = this.aroundM;
    this.scan(world, self, out);
  }

  /** The query for the point and radius in q[0], q[1], q[2]. */
  private scan(world: World, self: number, out: NeighbourBuffer): void {
    out.clear();
    const flags = world.flags;
    const x = this.q[0]!, y = this.q[1]!, radiusM = this.q[2]!;
    const r2 = radiusM * radiusM;
    if (this.itemCount > 0 && r2 >= 0) {
      const pad = (Math.abs(x) + Math.abs(y) + radiusM) * 1e-9;
      const reach = Math.abs(radiusM) + pad, inv = this.inv, cols = this.cols;
      let c0 = Math.floor((x - reach - this.minX) * inv), c1 = Math.floor((x + reach - this.minX) * inv);
      let r0 = Math.floor((y - reach - this.minY) * inv), r1 = Math.floor((y + reach - this.minY) * inv);
      // Both ends clamped into the grid: people outside the bounds sit in the border cells, so a
      // query box beyond the border must still scan them (clamping is monotonic: nobody is missed).
      const lastCol = cols - 1, lastRow = this.rows - 1;
      c0 = c0 >= 0 ? (c0 <= lastCol ? c0 : lastCol) : 0;
      c1 = c1 >= 0 ? (c1 <= lastCol ? c1 : lastCol) : 0;
      r0 = r0 >= 0 ? (r0 <= lastRow ? r0 : lastRow) : 0;
      r1 = r1 >= 0 ? (r1 <= lastRow ? r1 : lastRow) : 0;
      if (x - x !== 0 || y - y !== 0 || reach - reach !== 0) { c0 = 0; c1 = lastCol; r0 = 0; r1 = lastRow; }
      const start = this.cellStart, items = this.items, ix = this.itemX, iy = this.itemY;
      for (let row = r0; row <= r1; row++) {
        // A row of neighbouring cells is one contiguous run of items.
        const base = row * cols, end = start[base + c1 + 1]!;
        for (let k = start[base + c0]!; k < end; k++) {
          const dx = ix[k]! - x, dy = iy[k]! - y;
          if (dx * dx + dy * dy <= r2) {
            const s = items[k]!;
            if (s !== self && (flags[s]! & MASK) === WANT) out.push(s);
          }
        }
      }
    }
    for (let j = 0; j < this.oddCount; j++) {
      const s = this.odd[j]!;
      if (s === self || (flags[s]! & MASK) !== WANT) continue;
      const dx = world.posX[s]! - x, dy = world.posY[s]! - y;
      if (dx * dx + dy * dy <= r2) out.push(s);
    }
    // Ascending slot order (results are short: insertion sort).
    const ids = out.ids;
    for (let i = 1; i < out.count; i++) {
      const v = ids[i]!;
      let j = i - 1;
      while (j >= 0 && ids[j]! > v) { ids[j + 1] = ids[j]!; j--; }
      ids[j + 1] = v;
    }
  }

  private pushOdd(slot: number): void {
    if (this.oddCount === this.odd.length) { const b = new Int32Array(this.odd.length * 2); b.set(this.odd); this.odd = b; }
    this.odd[this.oddCount++] = slot;
  }
}

