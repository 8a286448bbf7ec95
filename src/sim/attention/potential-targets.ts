import type { NeighbourBuffer } from '../spatial/neighbour-index';
import { Zone, sensedSocially, zoneOf, type SocialPerceptionParams } from '../perception/social-perception';
import { View, viewClassOf, type VisualFieldParams } from '../perception/visual-field';
import { dcos, dsin, dsincos } from '../math/det-math';
import type { World } from '../world/world';
import { attentionArea } from './attention-areas';

// Local bindings of the per-pair functions (tsx, used by the CLI, turns cross-module calls into getters).
const zoneOfL = zoneOf;
const sensedL = sensedSocially;
const viewOfL = viewClassOf;
const areaOfL = attentionArea;
const ZONE_NONE = Zone.none;
// Local copies of the zone and view codes (tsx, used by the CLI, turns cross-module reads into getters).
const ZONE_INTIMATE = Zone.intimate;
const ZONE_PERSONAL = Zone.personal;
const ZONE_SOCIAL = Zone.social;
const ZONE_PUBLIC = Zone.public;
const ZONE_EXTRA = Zone.extra;
const VIEW_NONE = View.none;
const VIEW_CENTRAL = View.central;
const VIEW_PERIPHERAL = View.peripheral;

/**
 * Everything one subject perceives at one behaviour tick, in ascending slot order, as reusable
 * typed arrays (structure of arrays; grows, never shrinks, so steady state allocates nothing).
 * `potential[i]` marks the paper's potential targets (see selectPotentialTargets); `type`,
 * `eligible` and `weight` are filled by the decision step.
 */
export class PerceivedSet {
  count = 0;
  capacity = 0;
  slot = new Int32Array(0);
  uid = new Int32Array(0);
  kind = new Uint8Array(0);
  /** Zone index (social-perception.ts Zone). */
  zone = new Int8Array(0);
  /** Attention area 1, 2 or 3. */
  area = new Uint8Array(0);
  /** View class (visual-field.ts View). */
  view = new Uint8Array(0);
  /** Distance from the subject, metres. */
  distM = new Float64Array(0);
  /** Offset entity minus subject, metres. */
  dx = new Float64Array(0);
  dy = new Float64Array(0);
  /** Closing speed (positive = coming closer), metres per second, from the relative velocity. */
  closingMps = new Float64Array(0);
  /** 1 if a potential target (selected by area priority or approaching). */
  potential = new Uint8Array(0);
  /** 1 if added because it approaches faster than the threshold from a lower-priority area. */
  approaching = new Uint8Array(0);
  /** Decision-table type index (decision-table.ts), filled by the caller. */
  type = new Uint8Array(0);
  /** 1 if the decision may pick it (potential and not excluded by memory). */
  eligible = new Uint8Array(0);
  /** Choice weight scratch for the decision step. */
  weight = new Float64Array(0);
  /** Number of potential targets after selectPotentialTargets. */
  potentialCount = 0;
  /** Best (lowest) attention area present, 0 if nothing is perceived. */
  bestArea = 0;
  /**
   * Where the entries' geometry (distM, dx, dy, view) still is when the set was filled from a
   * PerceivedBatch (which copies only what every decision reads): entry i's is at `geometryBase + i`
   * of these arrays, copied in by fetchGeometry(i). Null when the arrays here are complete.
   */
  geometry: { distM: Float64Array; dx: Float64Array; dy: Float64Array; view: Uint8Array } | null = null;
  geometryBase = 0;

  constructor(initial = 64) {
    this.grow(initial);
  }

  private grow(n: number): void {
    if (n <= this.capacity) return;
    const cap = Math.max(n, this.capacity * 2);
    const g = <T extends Int32Array | Uint8Array | Int8Array | Float64Array>(a: T, make: (c: number) => T): T => {
      const b = make(cap);
      b.set(a);
      return b;
    };
    this.slot = g(this.slot, (c) => new Int32Array(c));
    this.uid = g(this.uid, (c) => new Int32Array(c));
    this.kind = g(this.kind, (c) => new Uint8Array(c));
    this.zone = g(this.zone, (c) => new Int8Array(c));
    this.area = g(this.area, (c) => new Uint8Array(c));
    this.view = g(this.view, (c) => new Uint8Array(c));
    this.distM = g(this.distM, (c) => new Float64Array(c));
    this.dx = g(this.dx, (c) => new Float64Array(c));
    this.dy = g(this.dy, (c) => new Float64Array(c));
    this.closingMps = g(this.closingMps, (c) => new Float64Array(c));
    this.potential = g(this.potential, (c) => new Uint8Array(c));
    this.approaching = g(this.approaching, (c) => new Uint8Array(c));
    this.type = g(this.type, (c) => new Uint8Array(c));
    this.eligible = g(this.eligible, (c) => new Uint8Array(c));
    this.weight = g(this.weight, (c) => new Float64Array(c));
    this.capacity = cap;
  }

  /** Makes room for at least `n` entries (keeps the current ones). */
  ensureCapacity(n: number): void {
    if (n > this.capacity) this.grow(n);
  }

  /** Clears the decision fields (potential, approaching, type, eligible, weight) of entries [from, to). */
  resetDecision(from: number, to: number): void {
    this.potential.fill(0, from, to);
    this.approaching.fill(0, from, to);
    this.type.fill(0, from, to);
    this.eligible.fill(0, from, to);
    this.weight.fill(0, from, to);
  }

  clear(): void {
    this.count = 0;
    this.potentialCount = 0;
    this.bestArea = 0;
    this.geometry = null;
  }

  /** Makes distM, dx, dy and view of entry `i` present (see `geometry`); read them only after this. */
  fetchGeometry(i: number): void {
    const g = this.geometry;
    if (g === null) return;
    const k = this.geometryBase + i;
    this.distM[i] = g.distM[k]!;
    this.dx[i] = g.dx[k]!;
    this.dy[i] = g.dy[k]!;
    this.view[i] = g.view[k]!;
  }

  /** Appends one perceived entity and returns its index. */
  push(slot: number, uid: number, kind: number, zone: number, area: number, view: number, distM: number, dx: number, dy: number, closingMps: number): number {
    if (this.count === this.capacity) this.grow(this.count + 1);
    const i = this.count++;
    this.slot[i] = slot;
    this.uid[i] = uid;
    this.kind[i] = kind;
    this.zone[i] = zone;
    this.area[i] = area;
    this.view[i] = view;
    this.distM[i] = distM;
    this.dx[i] = dx;
    this.dy[i] = dy;
    this.closingMps[i] = closingMps;
    this.potential[i] = 0;
    this.approaching[i] = 0;
    this.type[i] = 0;
    this.eligible[i] = 0;
    this.weight[i] = 0;
    return i;
  }

  /** Index of the entity in `slot` with `uid`, or -1 (linear; the set is small). */
  indexOf(slot: number, uid: number): number {
    for (let i = 0; i < this.count; i++) if (this.slot[i] === slot && this.uid[i] === uid) return i;
    return -1;
  }
}

/** Perception parameters the attention step needs, precomputed from the configuration. */
export interface PerceptionParams {
  social: SocialPerceptionParams;
  visual: VisualFieldParams;
  /** Entities closing in faster than this (metres per second) are added from lower-priority areas. */
  approachSpeedMps: number;
}

/** Scratch of perceive: cos and sin of the body yaw, then of the head yaw. */
const SINCOS = new Float64Array(4);

/**
 * Fills `out` with every entity the subject in `subject` perceives, socially or visually, from
 * the neighbour slots in `neighbours` (ascending, the subject itself excluded by the query).
 * The subject's own carried objects (World.owner === subject) are always in its intimate zone
 * and sensed. Reads only the world; no random draw.
 *
 * This is the gaze system's hot loop (about a hundred neighbours per query), so the tests of
 * zoneOf, sensedSocially, viewClassOf and attentionArea are written out here over local copies
 * of the arrays and parameters, with the same floating-point expressions, and the entries are
 * written straight into `out` (a call per entity boxes its numbers). {@link perceiveReference}
 * is the plain composition of those functions; tests hold the two equal.
 */
export function perceive(world: World, subject: number, neighbours: NeighbourBuffer, p: PerceptionParams, out: PerceivedSet): void {
  const sc = SINCOS;
  out.clear();
  out.ensureCapacity(neighbours.count);
  const posX = world.posX;
  const posY = world.posY;
  const velX = world.velX;
  const velY = world.velY;
  const owner = world.owner;
  const uidOf = world.uid;
  const kindOf = world.kind;
  const sx = posX[subject]!;
  const sy = posY[subject]!;
  const svx = velX[subject]!;
  const svy = velY[subject]!;
  dsincos(world.bodyYaw[subject]!, sc, 0);
  dsincos(world.headWorldYaw(subject), sc, 2);
  const fx = sc[0]!;
  const fy = sc[1]!;
  const hx = sc[2]!;
  const hy = sc[3]!;
  const sp = p.social;
  const intimateM = sp.intimateM;
  const personalM = sp.personalM;
  const socialM = sp.socialM;
  const publicM = sp.publicM;
  const rangeM = sp.rangeM;
  const socialBlindCos = sp.socialBlindCos;
  const publicBlindCos = sp.publicBlindCos;
  const socialAll = sp.socialBlindAll;
  const publicAll = sp.publicBlindAll;
  const vp = p.visual;
  const viewRangeM = vp.rangeM;
  const centralAll = vp.centralAll;
  const peripheralAll = vp.peripheralAll;
  const centralCos = vp.centralCos;
  const peripheralCos = vp.peripheralCos;
  const oSlot = out.slot;
  const oUid = out.uid;
  const oKind = out.kind;
  const oZone = out.zone;
  const oArea = out.area;
  const oView = out.view;
  const oDist = out.distM;
  const oDx = out.dx;
  const oDy = out.dy;
  const oClosing = out.closingMps;
  const ids = neighbours.ids;
  const count = neighbours.count;
  let n = 0;
  for (let k = 0; k < count; k++) {
    const e = ids[k]!;
    if (e === subject) continue;
    const dx = posX[e]! - sx;
    const dy = posY[e]! - sy;
    const distM = Math.sqrt(dx * dx + dy * dy);
    const own = owner[e] === subject;
    // zoneOf (cheapest first: beyond the range nothing is perceived).
    let zone: number;
    if (own || distM < intimateM) zone = ZONE_INTIMATE;
    else if (distM < personalM) zone = ZONE_PERSONAL;
    else if (distM < socialM) zone = ZONE_SOCIAL;
    else if (distM < publicM) zone = ZONE_PUBLIC;
    else if (distM <= rangeM) zone = ZONE_EXTRA;
    else continue;
    // viewClassOf: central, else peripheral, else none; nothing beyond the view range.
    let view: number = VIEW_NONE;
    if (!(distM > viewRangeM)) {
      const along = dx * hx + dy * hy;
      if (centralAll || along >= centralCos * distM) view = VIEW_CENTRAL;
      else if (peripheralAll || along >= peripheralCos * distM) view = VIEW_PERIPHERAL;
    }
    // sensedSocially: all around up to personal; social and public outside their blind cones
    // (inBlindCone: -(d . f) > cos(half) |d|); never in the extra zone. Then attentionArea.
    let area: number;
    if (own || zone <= ZONE_PERSONAL
      || (zone === ZONE_SOCIAL && !socialAll && !(-(dx * fx + dy * fy) > socialBlindCos * distM))
      || (zone === ZONE_PUBLIC && !publicAll && !(-(dx * fx + dy * fy) > publicBlindCos * distM))) {
      area = view === VIEW_NONE ? 3 : view;
    } else if (view === VIEW_NONE) continue;
    else area = 3;
    // Closing speed: minus the rate of change of distance, from the relative velocity.
    const closing = distM > 0 ? -(dx * (velX[e]! - svx) + dy * (velY[e]! - svy)) / distM : 0;
    oSlot[n] = e;
    oUid[n] = uidOf[e]!;
    oKind[n] = kindOf[e]!;
    oZone[n] = zone;
    oArea[n] = area;
    oView[n] = view;
    oDist[n] = distM;
    oDx[n] = dx;
    oDy[n] = dy;
    oClosing[n] = closing;
    n++;
  }
  out.count = n;
  out.resetDecision(0, n);
}

/**
 * The reference of {@link perceive}: the same result from the per-entity functions zoneOf,
 * sensedSocially, viewClassOf and attentionArea, one entity at a time.
 */
export function perceiveReference(world: World, subject: number, neighbours: NeighbourBuffer, p: PerceptionParams, out: PerceivedSet): void {
  out.clear();
  const sx = world.posX[subject]!;
  const sy = world.posY[subject]!;
  const svx = world.velX[subject]!;
  const svy = world.velY[subject]!;
  const body = world.bodyYaw[subject]!;
  const fx = dcos(body);
  const fy = dsin(body);
  const head = world.headWorldYaw(subject);
  const hx = dcos(head);
  const hy = dsin(head);
  const ids = neighbours.ids;
  for (let k = 0; k < neighbours.count; k++) {
    const e = ids[k]!;
    if (e === subject) continue;
    const dx = world.posX[e]! - sx;
    const dy = world.posY[e]! - sy;
    const distM = Math.sqrt(dx * dx + dy * dy);
    const own = world.owner[e] === subject;
    // Cheapest first: the zone (a distance compare); beyond range nothing is perceived.
    const zone = own ? ZONE_INTIMATE : zoneOfL(distM, p.social);
    if (zone === ZONE_NONE) continue;
    const sensed = own || sensedL(zone, dx, dy, distM, fx, fy, p.social);
    const view = viewOfL(dx, dy, distM, hx, hy, p.visual);
    const area = areaOfL(sensed, view);
    if (area === 0) continue;
    // Closing speed: minus the rate of change of distance, from the relative velocity.
    const closing = distM > 0 ? -(dx * (world.velX[e]! - svx) + dy * (world.velY[e]! - svy)) / distM : 0;
    out.push(e, world.uid[e]!, world.kind[e]!, zone, area, view, distM, dx, dy, closing);
  }
}

/**
 * The paper's potential targets: collected by area priority, Area 1 first, stopping at the first
 * area that yields any; then entities from the remaining (lower-priority) areas that move toward
 * the subject faster than `approachSpeedMps` are added. Marks `out.potential` and returns the count.
 */
export function selectPotentialTargets(out: PerceivedSet, approachSpeedMps: number): number {
  let best = 0;
  for (let i = 0; i < out.count; i++) {
    const a = out.area[i]!;
    if (best === 0 || a < best) best = a;
  }
  out.bestArea = best;
  let n = 0;
  for (let i = 0; i < out.count; i++) {
    if (out.area[i] === best) {
      out.potential[i] = 1;
      n++;
    } else if (out.closingMps[i]! > approachSpeedMps) {
      out.potential[i] = 1;
      out.approaching[i] = 1;
      n++;
    }
  }
  out.potentialCount = n;
  return n;
}
