import { dcos, dsin, DEG } from '../math/det-math';
import type { SceneDefinition } from '../scene/scene-schema';

/**
 * The solid objects and collision-only boxes of one tile, in tile coordinates (metres), with a
 * coarse bucket grid so that a person finds the few obstacles near it in constant time. Every tile
 * is an identical copy of the layout, so one table serves all tiles (positions are taken relative
 * to the tile origin). Boxes are oriented (centre, facing cos/sin, half-length along the facing,
 * half-width across); round objects are discs.
 */
export class StaticObstacles {
  count = 0;
  cx: Float64Array;
  cy: Float64Array;
  cos: Float64Array;
  sin: Float64Array;
  halfL: Float64Array;
  halfW: Float64Array;
  /** Disc radius for round obstacles, 0 for boxes. */
  radius: Float64Array;
  /** Radius of a disc around the centre holding the whole obstacle, metres (a cheap first test). */
  bound: Float64Array;
  /** Half-extents along x and y of the obstacle's axis-aligned bounds, metres (the other cheap test). */
  extX: Float64Array;
  extY: Float64Array;
  /** Bucket grid: cell edge (m), origin, size, and the obstacles overlapping each cell (CSR). */
  readonly cellM = 1;
  minX = 0;
  minY = 0;
  cols = 1;
  rows = 1;
  cellStart: Int32Array;
  cellItems: Int32Array;
  /**
   * The same cells with a second, shorter reach (`nearReachM`): the obstacles within that distance
   * of each cell (CSR like cellStart/cellItems; a subset of each cell's list, also ascending). The
   * contact tests and the avoidance at the current point need only this much, and most cells of
   * a sidewalk hold none or one such obstacle instead of the few of the long reach.
   */
  readonly nearReachM: number;
  /** Reach of the cell lists, metres. */
  readonly reachM: number;
  nearStart: Int32Array;
  nearItems: Int32Array;
  /**
   * The side a person must pass obstacle `i` on, as a unit vector (passX[i], passY[i]), or (0, 0)
   * when every side leaves room (see setPassSides): a post by the kerb is passed on the sidewalk's
   * side, never between it and the road.
   */
  passX: Float64Array;
  passY: Float64Array;

  /**
   * `reachM`: how far from an obstacle a query point may be and still need it, metres;
   * `nearReachM` (at most reachM): the reach of the near lists, metres.
   */
  constructor(scene: SceneDefinition, reachM: number, nearReachM = reachM) {
    if (!(nearReachM >= 0 && nearReachM <= reachM)) throw new RangeError(`StaticObstacles nearReachM = ${nearReachM} m; expected 0 <= nearReachM <= reachM (${reachM} m)`);
    type Obs = { x: number; y: number; yaw: number; l: number; w: number; round: boolean };
    const list: Obs[] = [];
    for (const o of scene.layout.objects) if (o.solid) list.push({ x: o.x, y: o.y, yaw: o.yawDeg * DEG, l: o.lengthM, w: o.widthM, round: o.round });
    for (const o of scene.layout.obstacles) list.push({ x: o.x, y: o.y, yaw: o.yawDeg * DEG, l: o.lengthM, w: o.widthM, round: false });
    const n = list.length;
    this.count = n;
    this.cx = new Float64Array(n); this.cy = new Float64Array(n);
    this.cos = new Float64Array(n); this.sin = new Float64Array(n);
    this.halfL = new Float64Array(n); this.halfW = new Float64Array(n); this.radius = new Float64Array(n);
    this.bound = new Float64Array(n);
    this.extX = new Float64Array(n); this.extY = new Float64Array(n);
    list.forEach((o, i) => {
      this.cx[i] = o.x; this.cy[i] = o.y;
      this.cos[i] = dcos(o.yaw); this.sin[i] = dsin(o.yaw);
      this.halfL[i] = o.l / 2; this.halfW[i] = o.w / 2;
      this.radius[i] = o.round ? o.l / 2 : 0;
      this.bound[i] = o.round ? o.l / 2 : Math.sqrt(o.l * o.l + o.w * o.w) / 2;
      this.extX[i] = o.round ? o.l / 2 : Math.abs(this.cos[i]!) * o.l / 2 + Math.abs(this.sin[i]!) * o.w / 2;
      this.extY[i] = o.round ? o.l / 2 : Math.abs(this.sin[i]!) * o.l / 2 + Math.abs(this.cos[i]!) * o.w / 2;
    });
    const g = scene.layout.ground;
    this.minX = g.xMin - reachM;
    this.minY = g.yMin - reachM;
    this.cols = Math.max(1, Math.ceil((g.xMax - g.xMin + 2 * reachM) / this.cellM));
    this.rows = Math.max(1, Math.ceil((g.yMax - g.yMin + 2 * reachM) / this.cellM));
    this.nearReachM = nearReachM;
    this.reachM = reachM;
    [this.cellStart, this.cellItems] = this.bucket(reachM);
    [this.nearStart, this.nearItems] = this.bucket(nearReachM);
    this.passX = new Float64Array(n);
    this.passY = new Float64Array(n);
  }

  /**
   * Marks, for every obstacle, the sides a person of radius `radiusM` cannot pass it on: the point
   * where the person's centre would be, touching the obstacle's bounds beside it (along +x, -x,
   * +y, -y), is not standable (`standable` false: off the walkable area, which is already shrunk
   * by the body's radius). The pass side is then the opposite of the blocked sides, normalised
   * (left at (0, 0) when no side or opposite sides are blocked). Why: sliding around an obstacle
   * on the goal's side stalls a walker pushed against the kerb behind a bollard whose gap to the
   * road is narrower than a body, for ever (the slide and the kerb cancel).
   */
  setPassSides(radiusM: number, standable: (x: number, y: number) => boolean): void {
    for (let i = 0; i < this.count; i++) {
      const ex = this.extX[i]! + radiusM + 0.01, ey = this.extY[i]! + radiusM + 0.01;
      const x = this.cx[i]!, y = this.cy[i]!;
      let px = 0, py = 0;
      if (!standable(x + ex, y)) px -= 1;
      if (!standable(x - ex, y)) px += 1;
      if (!standable(x, y + ey)) py -= 1;
      if (!standable(x, y - ey)) py += 1;
      const n = Math.sqrt(px * px + py * py);
      this.passX[i] = n > 0 ? px / n : 0;
      this.passY[i] = n > 0 ? py / n : 0;
    }
  }

  /** The obstacles whose axis-aligned bounds grown by `reachM` overlap each cell, ascending (CSR). */
  private bucket(reachM: number): [Int32Array, Int32Array] {
    const cells = this.cols * this.rows;
    const buckets: number[][] = [];
    for (let c = 0; c < cells; c++) buckets.push([]);
    for (let i = 0; i < this.count; i++) {
      // Axis-aligned bounds of the (rotated) obstacle, grown by the reach.
      const ex = this.extX[i]!, ey = this.extY[i]!;
      const c0 = this.colOf(this.cx[i]! - ex - reachM), c1 = this.colOf(this.cx[i]! + ex + reachM);
      const r0 = this.rowOf(this.cy[i]! - ey - reachM), r1 = this.rowOf(this.cy[i]! + ey + reachM);
      for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) buckets[r * this.cols + c]!.push(i);
    }
    const start = new Int32Array(cells + 1);
    let total = 0;
    for (let c = 0; c < cells; c++) { start[c] = total; total += buckets[c]!.length; }
    start[cells] = total;
    const items = new Int32Array(total);
    let k = 0;
    for (let c = 0; c < cells; c++) for (const i of buckets[c]!) items[k++] = i;
    return [start, items];
  }

  private colOf(x: number): number {
    const c = Math.floor((x - this.minX) / this.cellM);
    return c < 0 ? 0 : c >= this.cols ? this.cols - 1 : c;
  }
  private rowOf(y: number): number {
    const r = Math.floor((y - this.minY) / this.cellM);
    return r < 0 ? 0 : r >= this.rows ? this.rows - 1 : r;
  }

  /** Cell holding tile point (x, y): its obstacles are cellItems[cellStart[c] .. cellStart[c+1]). */
  cellOf(x: number, y: number): number {
    return this.rowOf(y) * this.cols + this.colOf(x);
  }

  /** Size of the scratch array `nearest`, `farFrom` and `cellAt` read and write. */
  static readonly SCRATCH = 6;

  /**
   * Nearest surface point of obstacle `i` to the tile point (q[0], q[1]): writes the point to q[2],
   * q[3] and the signed distance from the query point to the surface (negative inside, metres) to
   * q[4]. Inputs and outputs go through `q` so that a hot loop passes no numbers (which V8 would
   * box on every call).
   */
  nearest(i: number, q: Float64Array): void {
    const x = q[0]!, y = q[1]!;
    const dx = x - this.cx[i]!, dy = y - this.cy[i]!;
    const r = this.radius[i]!;
    if (r > 0) {
      const d = Math.sqrt(dx * dx + dy * dy);
      if (d < 1e-9) { q[2] = this.cx[i]! + r; q[3] = this.cy[i]!; q[4] = -r; return; }
      q[2] = this.cx[i]! + (dx / d) * r; q[3] = this.cy[i]! + (dy / d) * r;
      q[4] = d - r;
      return;
    }
    const c = this.cos[i]!, s = this.sin[i]!;
    // Into the box frame: u along the facing, v across it.
    const u = dx * c + dy * s, v = -dx * s + dy * c;
    const hl = this.halfL[i]!, hw = this.halfW[i]!;
    let cu = u < -hl ? -hl : u > hl ? hl : u;
    let cv = v < -hw ? -hw : v > hw ? hw : v;
    let dist: number;
    if (cu === u && cv === v) {
      // Inside: the nearest face.
      const du = hl - Math.abs(u), dv = hw - Math.abs(v);
      if (du < dv) { cu = u >= 0 ? hl : -hl; dist = -du; } else { cv = v >= 0 ? hw : -hw; dist = -dv; }
    } else {
      const eu = u - cu, ev = v - cv;
      dist = Math.sqrt(eu * eu + ev * ev);
    }
    q[2] = this.cx[i]! + cu * c - cv * s;
    q[3] = this.cy[i]! + cu * s + cv * c;
    q[4] = dist;
  }

  /**
   * True if tile point (q[0], q[1]) is certainly farther than q[5] metres from obstacle `i`'s
   * surface (by its axis-aligned bounds, then its bounding disc, with a hair of slack so that
   * rounding never skips one that `nearest` would put within that clearance). Lets callers skip
   * `nearest` for most obstacles (the bounds are the tight test for the long boxes along a street).
   */
  farFrom(i: number, q: Float64Array): boolean {
    const dx = q[0]! - this.cx[i]!, dy = q[1]! - this.cy[i]!;
    const c = q[5]! + 1e-6;
    if ((dx < 0 ? -dx : dx) - this.extX[i]! > c || (dy < 0 ? -dy : dy) - this.extY[i]! > c) return true;
    const b = this.bound[i]! + c;
    return dx * dx + dy * dy > b * b;
  }

  /** Distance from the tile point (x, y) to the nearest obstacle surface, metres (negative inside one; Infinity without obstacles). Not for hot loops. */
  clearanceAt(x: number, y: number): number {
    const q = new Float64Array(StaticObstacles.SCRATCH);
    let best = Infinity;
    for (let i = 0; i < this.count; i++) {
      q[0] = x; q[1] = y;
      this.nearest(i, q);
      if (q[4]! < best) best = q[4]!;
    }
    return best;
  }

  /**
   * The point in front of a seat at (x, y) facing (fx, fy) (a unit vector) where a person stands
   * before sitting down: the first point 5 cm apart along the facing whose clearance is at least
   * `clearM` (body radius plus the avoidance margin, so nothing pushes the person off it), within
   * 2 m; the seat itself if it is clear or no such point exists. Writes out[0], out[1].
   */
  approachOf(x: number, y: number, fx: number, fy: number, clearM: number, out: Float64Array): void {
    out[0] = x; out[1] = y;
    for (let k = 0; k <= 40; k++) {
      const px = x + fx * 0.05 * k, py = y + fy * 0.05 * k;
      if (this.clearanceAt(px, py) >= clearM) { out[0] = px; out[1] = py; return; }
    }
  }

  /** Cell holding the tile point (q[0], q[1]) (as cellOf; numbers passed through `q`). */
  cellAt(q: Float64Array): number {
    let c = Math.floor((q[0]! - this.minX) / this.cellM);
    let r = Math.floor((q[1]! - this.minY) / this.cellM);
    c = c < 0 ? 0 : c >= this.cols ? this.cols - 1 : c;
    r = r < 0 ? 0 : r >= this.rows ? this.rows - 1 : r;
    return r * this.cols + c;
  }

  /**
   * As cellAt, but -1 when the tile point (q[0], q[1]) lies outside the grid (cellAt would clamp it
   * to a border cell, whose lists are then not the obstacles near the point). Only for a point
   * inside its cell do the near lists hold every obstacle within nearReachM of it.
   */
  cellInside(q: Float64Array): number {
    const c = Math.floor((q[0]! - this.minX) / this.cellM);
    const r = Math.floor((q[1]! - this.minY) / this.cellM);
    return c >= 0 && c < this.cols && r >= 0 && r < this.rows ? r * this.cols + c : -1;
  }
}
