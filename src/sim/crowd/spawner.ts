import { datan2, dcos, dsin } from '../math/det-math';
import type { Rng, RngStreams } from '../random/rng-streams';
import type { SceneDefinition } from '../scene/scene-schema';
import type { SimContext } from '../sim-context';
import { NeighbourBuffer } from '../spatial/neighbour-index';
import { Gender, Kind } from '../world/entity-kind';
import { Flag } from '../world/world';
import { BusState, dwellLeftS } from './bus-schedule';
import { clippedNormal } from './clipped-normal';
import { CrowdAgents, Group, MAX_PATH_POINTS, PathEnd, PointFlag, Posture, Role } from './crowd-agents';
import type { CompiledRoute, CrowdLayout } from './crowd-layout';
import type { PeopleGrid } from './people-grid';
import type { StaticObstacles } from './static-obstacles';
import type { VehicleTraffic } from './vehicle-traffic';

/** A spawn point must be this clear of other people (centre to centre), metres. */
const CLEAR_M = 0.65;

/**
 * Creates and removes people so that every tile keeps the counts its scene asks for: passers-by of
 * each flow (entering at the start of their route), subjects (walking: entering at the start of the
 * studied stretch; waiting: arriving along the arrival route to a free spot), other waiting
 * people, and people getting off buses. Waiting people board a bus of their line once their wait
 * is over. A subject's spawn and despawn are emitted as events (despawn before the slot is freed,
 * so observers can still read it). Random draws come from streams created once (`crowd:spawn`,
 * `crowd:subjects`, `crowd:others`, `crowd:alight`), in slot/tile order, so runs repeat.
 */
export class CrowdSpawner {
  private readonly spawnRng: Rng;
  private readonly subjectRng: Rng;
  private readonly othersRng: Rng;
  private readonly alightRng: Rng;
  readonly flowLive: Int32Array;
  readonly subjectsLive: Int32Array;
  readonly othersLive: Int32Array;
  /** Occupant (or reserver) slot of spot s of tile t at t * spots + s, -1 if free. */
  readonly spotOwner: Int32Array;
  /** Subjects spawned so far (their genders alternate by the configured female share). */
  subjectSerial = 0;
  /** Serial of non-subject people, for their stream keys. */
  private otherSerial = 0;
  private readonly nb = new NeighbourBuffer(32);
  /**
   * People added this step (not yet in the neighbour index), checked for clearance too: a list per
   * tile (head per tile, next per slot, -1 ends), so that a check looks only at its own tile and
   * the tiles around it (people stay on their tile's ground) and setup stays linear.
   */
  private readonly freshHead: Int32Array;
  private freshNext = new Int32Array(0);
  /** Step stamp at which a slot joined a fresh list (a slot joins at most one list per step). */
  private freshMark = new Int32Array(0);
  private freshStamp = 1;
  /** Tiles whose fresh list is not empty (to clear them at the next step). */
  private readonly freshTiles: Int32Array;
  private freshTileCount = 0;
  private readonly nFlows: number;
  private readonly doorY: number;

  /**
   * Where a waiter walks to for spot s, tile coordinates (m): the spot itself, or for a seat the
   * point in front of it (setSeatApproaches).
   */
  private readonly approachX: Float64Array;
  private readonly approachY: Float64Array;

  /** `people`: the crowd's people grid (positions at the start of the step; empty during setup). */
  constructor(private readonly scene: SceneDefinition, private readonly layout: CrowdLayout, rng: RngStreams, private readonly femaleShareSubjects: number, private readonly people: PeopleGrid) {
    this.spawnRng = rng.stream('crowd:spawn');
    this.subjectRng = rng.stream('crowd:subjects');
    this.othersRng = rng.stream('crowd:others');
    this.alightRng = rng.stream('crowd:alight');
    const T = layout.plan.tiles;
    this.nFlows = scene.pedestrians.flows.length;
    this.flowLive = new Int32Array(T * this.nFlows);
    this.subjectsLive = new Int32Array(T);
    this.othersLive = new Int32Array(T);
    this.spotOwner = new Int32Array(T * Math.max(1, layout.spots.length)).fill(-1);
    this.approachX = new Float64Array(layout.spots.map((p) => p.x));
    this.approachY = new Float64Array(layout.spots.map((p) => p.y));
    this.freshHead = new Int32Array(T).fill(-1);
    this.freshTiles = new Int32Array(T);
    // Doors open onto the near sidewalk, just off its kerb.
    const near = scene.layout.sidewalks.find((s) => s.side === 'near') ?? scene.layout.sidewalks[0]!;
    const roadMid = (scene.layout.road.yMin + scene.layout.road.yMax) / 2;
    this.doorY = near.area.yMin >= roadMid ? near.area.yMin + 0.4 : near.area.yMax - 0.4;
  }

  /** Start of a step: forget last step's fresh spawns. */
  beginStep(): void {
    for (let k = 0; k < this.freshTileCount; k++) this.freshHead[this.freshTiles[k]!] = -1;
    this.freshTileCount = 0;
    this.freshStamp++;
  }

  /** True if no person stands within CLEAR_M of world point (x, y), which lies on tile t. */
  isClear(ctx: SimContext, t: number, x: number, y: number): boolean {
    const w = ctx.world;
    this.people.query(w, x, y, CLEAR_M + 0.5, -1, this.nb);
    for (let k = 0; k < this.nb.count; k++) {
      const j = this.nb.ids[k]!;
      if ((w.flags[j]! & Flag.person) === 0) continue;
      const dx = w.posX[j]! - x, dy = w.posY[j]! - y;
      if (dx * dx + dy * dy < CLEAR_M * CLEAR_M) return false;
    }
    if (this.freshTileCount === 0) return true;
    const plan = this.layout.plan, cols = plan.cols, col = t % cols, row = (t - col) / cols;
    for (let tr = row - 1; tr <= row + 1; tr++) {
      for (let tc = col - 1; tc <= col + 1; tc++) {
        const u = tr * cols + tc;
        if (tr < 0 || tc < 0 || tc >= cols || u >= plan.tiles) continue;
        for (let j = this.freshHead[u]!; j >= 0; j = this.freshNext[j]!) {
          if (!w.isActive(j)) continue;
          const dx = w.posX[j]! - x, dy = w.posY[j]! - y;
          if (dx * dx + dy * dy < CLEAR_M * CLEAR_M) return false;
        }
      }
    }
    return true;
  }

  /** Adds `slot` to the fresh list of tile t. */
  private markFresh(t: number, slot: number, capacity: number): void {
    if (this.freshNext.length < capacity) {
      const b = new Int32Array(capacity); b.set(this.freshNext); this.freshNext = b;
      const m = new Int32Array(capacity); m.set(this.freshMark); this.freshMark = m;
    }
    // Already listed this step (its slot was freed and reused): listing it twice would loop.
    if (this.freshMark[slot] === this.freshStamp) return;
    this.freshMark[slot] = this.freshStamp;
    if (this.freshHead[t] === -1) this.freshTiles[this.freshTileCount++] = t;
    this.freshNext[slot] = this.freshHead[t]!;
    this.freshHead[t] = slot;
  }

  /** Adds a person at tile point (x, y) of tile t; returns its slot. */
  private addPerson(ctx: SimContext, agents: CrowdAgents, t: number, x: number, y: number, yaw: number, subject: boolean, group: number, rng: Rng, speed: number, sit: boolean): number {
    const w = ctx.world, P = this.scene.pedestrians;
    let gender: number;
    // Own random streams are named by the person's place in its flow (World.streamKey), not by
    // uid: one more subject does not shift the draws of the other people.
    const streamKey = subject ? `subject#${this.subjectSerial}` : `person#${this.otherSerial++}`;
    if (subject) {
      // Balanced sequence: exactly the configured share of every run of subjects is female.
      const k = this.subjectSerial++;
      const s = this.femaleShareSubjects;
      gender = Math.floor((k + 1) * s) > Math.floor(k * s) ? Gender.female : Gender.male;
    } else {
      gender = rng.next() < P.femaleShare ? Gender.female : Gender.male;
    }
    const standH = gender === Gender.female ? P.body.heightFemaleM : P.body.heightMaleM;
    const h = sit ? P.body.seatedHeightM : standH;
    const wx = x + this.layout.originX[t]!, wy = y + this.layout.originY[t]!;
    const slot = w.add({
      kind: Kind.person, x: wx, y: wy, yaw, gender, radius: P.body.radiusM, height: h, lookH: h - P.body.eyeBelowTopM,
      prefSpeed: speed, flags: Flag.moving | (subject ? Flag.subject : 0) | (this.layout.inFarSide(x, y) ? Flag.farSide : 0),
      streamKey,
    }, ctx.time);
    agents.grow(w.capacity);
    agents.reset(slot, w.uid[slot]!, Role.walker, t);
    agents.group[slot] = group;
    const st = P.steering;
    agents.comfort[slot] = st.comfortMinM + (st.comfortMaxM - st.comfortMinM) * rng.next();
    this.markFresh(t, slot, w.capacity);
    if (subject) this.subjectsLive[t]!++;
    if (group === Group.other) this.othersLive[t]!++;
    return slot;
  }

  /** Gives `owner` a phone or bag (an entity that follows it, kept in its intimate zone). */
  attachCarry(ctx: SimContext, agents: CrowdAgents, owner: number, what: 'phone' | 'bag'): void {
    const w = ctx.world;
    const phone = what === 'phone';
    const slot = w.add({
      kind: phone ? Kind.phone : Kind.bag, x: w.posX[owner]!, y: w.posY[owner]!, yaw: w.bodyYaw[owner]!,
      radius: phone ? 0.08 : 0.2, halfLength: phone ? 0.075 : 0.2, halfWidth: phone ? 0.04 : 0.1,
      height: phone ? 1.15 : 0.6, lookH: phone ? 1.1 : 0.45, owner, flags: Flag.moving,
    }, ctx.time);
    agents.grow(w.capacity);
    agents.reset(slot, w.uid[slot]!, Role.carried, agents.tile[owner]!);
    agents.carry[owner] = slot;
  }

  /** Draws what a new person carries from the shares. */
  private drawCarry(rng: Rng, phoneShare: number, bagShare: number): 'none' | 'phone' | 'bag' {
    const u = rng.next();
    return u < phoneShare ? 'phone' : u < phoneShare + bagShare ? 'bag' : 'none';
  }

  private emit(ctx: SimContext, type: 'spawn' | 'despawn', slot: number): void {
    if (ctx.events.size > 0) ctx.events.emit({ type, uid: ctx.world.uid[slot]!, slot, time: ctx.time });
  }

  /** Copies route points [from, to) (to exclusive) into the path of `slot`. */
  private copyRoute(agents: CrowdAgents, slot: number, r: CompiledRoute, from: number, to: number): void {
    for (let k = from; k < to; k++) agents.pushPoint(slot, r.xs[k]!, r.ys[k]!, r.flags[k]!);
  }

  /**
   * A walker of flow f in tile t. At time 0 (`initial`) it is placed at a random point of its route
   * (not on a road crossing); later it enters at the route's start. Returns false if the place is taken.
   */
  spawnFlowWalker(ctx: SimContext, agents: CrowdAgents, t: number, f: number, initial: boolean): boolean {
    const L = this.layout, rng = this.spawnRng;
    const r = L.routes[L.flowRoute[f]!]!;
    const n = r.xs.length;
    const lat = (rng.next() - 0.5) * r.widthM;
    let seg = 0, u = 0;
    if (initial) {
      let total = 0;
      for (let k = 0; k < n - 1; k++) if ((r.flags[k]! & PointFlag.crossWait) === 0) total += Math.hypot(r.xs[k + 1]! - r.xs[k]!, r.ys[k + 1]! - r.ys[k]!);
      let s = rng.next() * total;
      for (seg = 0; seg < n - 1; seg++) {
        if ((r.flags[seg]! & PointFlag.crossWait) !== 0) continue;
        const len = Math.hypot(r.xs[seg + 1]! - r.xs[seg]!, r.ys[seg + 1]! - r.ys[seg]!);
        if (s <= len || seg === n - 2) { u = len > 0 ? Math.min(1, s / len) : 0; break; }
        s -= len;
      }
    }
    const ax = r.xs[seg]!, ay = r.ys[seg]!, bx = r.xs[seg + 1]!, by = r.ys[seg + 1]!;
    const len = Math.hypot(bx - ax, by - ay) || 1;
    const dx = (bx - ax) / len, dy = (by - ay) / len;
    const x = ax + (bx - ax) * u - dy * lat, y = ay + (by - ay) * u + dx * lat;
    if (!this.isClear(ctx, t, x + L.originX[t]!, y + L.originY[t]!)) return false;
    const P = this.scene.pedestrians.speed;
    const v = clippedNormal(rng, P.meanMps, P.sdMps, P.minMps, P.maxMps);
    const yaw = headingOf(dx, dy);
    const slot = this.addPerson(ctx, agents, t, x, y, yaw, false, Group.ambient, rng, v, false);
    ctx.world.velX[slot] = dx * v; ctx.world.velY[slot] = dy * v;
    agents.lat[slot] = lat;
    this.copyRoute(agents, slot, r, 0, n);
    agents.pathIdx[slot] = seg + 1;
    agents.flow[slot] = t * this.nFlows + f;
    this.flowLive[t * this.nFlows + f]!++;
    const c = this.scene.subjects.carry;
    const what = this.drawCarry(rng, c.phone * 0.5, c.bag * 0.5);
    if (what !== 'none') this.attachCarry(ctx, agents, slot, what);
    return true;
  }

  /** A walking subject in tile t: enters at the start of the stretch (or, at time 0, anywhere on it). */
  spawnWalkingSubject(ctx: SimContext, agents: CrowdAgents, t: number, initial: boolean): boolean {
    const L = this.layout, rng = this.subjectRng, S = this.scene.subjects;
    const r = L.routes[2 * L.routeIndex.get(S.route!)!]!;
    const n = r.xs.length;
    const lat = (rng.next() - 0.5) * r.widthM;
    // The stretch is one straight segment in the built-in scene; at time 0 pick a point on its first segment.
    const u = initial ? rng.next() * 0.97 : 0;
    const ax = r.xs[0]!, ay = r.ys[0]!, bx = r.xs[1]!, by = r.ys[1]!;
    const len = Math.hypot(bx - ax, by - ay) || 1;
    const dx = (bx - ax) / len, dy = (by - ay) / len;
    const x = ax + (bx - ax) * u - dy * lat, y = ay + (by - ay) * u + dx * lat;
    if (!this.isClear(ctx, t, x + L.originX[t]!, y + L.originY[t]!)) return false;
    const sp = S.speed!;
    const v = clippedNormal(rng, sp.meanMps, sp.sdMps, sp.minMps, sp.maxMps);
    const slot = this.addPerson(ctx, agents, t, x, y, headingOf(dx, dy), true, Group.subject, rng, v, false);
    ctx.world.velX[slot] = dx * v; ctx.world.velY[slot] = dy * v;
    agents.lat[slot] = lat;
    this.copyRoute(agents, slot, r, 0, n);
    agents.pathIdx[slot] = 1;
    const what = this.drawCarry(rng, S.carry.phone, S.carry.bag);
    if (what !== 'none') this.attachCarry(ctx, agents, slot, what);
    this.emit(ctx, 'spawn', slot);
    return true;
  }

  /** Lowest free spot of tile t for a subject (true) or another waiting person, or -1. */
  freeSpot(t: number, subject: boolean): number {
    const L = this.layout, base = t * L.spots.length;
    if (subject) {
      for (let s = 0; s < L.subjectSpots; s++) if (this.spotOwner[base + s] === -1) return s;
      return -1;
    }
    for (let s = L.othersStart; s < L.spots.length; s++) if (this.spotOwner[base + s] === -1) return s;
    // More others than their spots: use the overflow grid from its far end.
    for (let s = L.subjectSpots - 1; s >= (this.scene.subjects.spots?.length ?? 0); s--) if (this.spotOwner[base + s] === -1) return s;
    return -1;
  }

  /**
   * A waiting person (subject or other) in tile t for spot s: at time 0 placed on the spot, later
   * arriving from one end of the arrival route. Returns false if the entry is taken.
   */
  spawnWaiter(ctx: SimContext, agents: CrowdAgents, t: number, s: number, subject: boolean, initial: boolean): boolean {
    const L = this.layout, rng = subject ? this.subjectRng : this.othersRng;
    const spot = L.spots[s]!;
    const wait = subject ? this.scene.subjects.waitS! : this.scene.others!.waitS;
    const P = this.scene.pedestrians.speed;
    const lines = this.scene.vehicles.buses?.lines ?? 1;
    let slot: number;
    if (initial) {
      slot = this.addPerson(ctx, agents, t, spot.x, spot.y, spot.yaw, subject, subject ? Group.subject : Group.other, rng, clippedNormal(rng, P.meanMps, P.sdMps, P.minMps, P.maxMps), spot.sit);
      agents.role[slot] = Role.waiter;
      agents.posture[slot] = spot.sit ? Posture.sit : Posture.stand;
      // Those already waiting at time 0 have waited for part of their time.
      agents.waitUntil[slot] = ctx.time + (wait.minS + (wait.maxS - wait.minS) * rng.next()) * rng.next();
    } else {
      const r = L.routes[2 * L.routeIndex.get(this.scene.subjects.arrivalRoute!)! + (rng.next() < 0.5 ? 0 : 1)]!;
      const lat = (rng.next() - 0.5) * r.widthM;
      const ax = r.xs[0]!, ay = r.ys[0]!, bx = r.xs[1]!, by = r.ys[1]!;
      const len = Math.hypot(bx - ax, by - ay) || 1;
      const dx = (bx - ax) / len, dy = (by - ay) / len;
      const x = ax - dy * lat, y = ay + dx * lat;
      if (!this.isClear(ctx, t, x + L.originX[t]!, y + L.originY[t]!)) return false;
      const v = clippedNormal(rng, P.meanMps, P.sdMps, P.minMps, P.maxMps);
      slot = this.addPerson(ctx, agents, t, x, y, headingOf(dx, dy), subject, subject ? Group.subject : Group.other, rng, v, false);
      ctx.world.velX[slot] = dx * v; ctx.world.velY[slot] = dy * v;
      agents.lat[slot] = lat;
      // Along the route to the point nearest the spot, then straight to the spot.
      const n = r.xs.length;
      let bestSeg = 0, bestD = Infinity, qx = ax, qy = ay;
      for (let k = 0; k < n - 1; k++) {
        const px = r.xs[k]!, py = r.ys[k]!, sx = r.xs[k + 1]! - px, sy = r.ys[k + 1]! - py;
        const l2 = sx * sx + sy * sy;
        const uu = l2 > 0 ? Math.max(0, Math.min(1, ((spot.x - px) * sx + (spot.y - py) * sy) / l2)) : 0;
        const cx = px + sx * uu, cy = py + sy * uu;
        const d = (cx - spot.x) * (cx - spot.x) + (cy - spot.y) * (cy - spot.y);
        if (d < bestD) { bestD = d; bestSeg = k; qx = cx; qy = cy; }
      }
      agents.pushPoint(slot, r.xs[0]!, r.ys[0]!, 0);
      for (let k = 1; k <= bestSeg; k++) agents.pushPoint(slot, r.xs[k]!, r.ys[k]!, 0);
      agents.pushPoint(slot, qx, qy, 0);
      // A seat is reached from the point in front of it (a bench is solid); settle() then sits down on it.
      agents.pushPoint(slot, this.approachX[s]!, this.approachY[s]!, PointFlag.exact);
      agents.pathIdx[slot] = 1;
      agents.pathEnd[slot] = PathEnd.wait;
      agents.waitUntil[slot] = ctx.time + wait.minS + (wait.maxS - wait.minS) * rng.next();
    }
    agents.line[slot] = Math.floor(rng.next() * lines);
    agents.spot[slot] = s;
    agents.restYaw[slot] = spot.yaw;
    this.spotOwner[t * L.spots.length + s] = slot;
    const c = this.scene.subjects.carry;
    const what = spot.carry !== 'none' && initial ? spot.carry : this.drawCarry(rng, subject ? c.phone : c.phone * 0.5, subject ? c.bag : c.bag * 0.5);
    if (what !== 'none') this.attachCarry(ctx, agents, slot, what);
    if (subject) this.emit(ctx, 'spawn', slot);
    return true;
  }

  /**
   * Sets the approach point of every seat: a seat stands in or against its bench, whose push-out
   * and avoidance keep a walker too far from the seat itself to ever arrive (it stood in front of
   * the bench for the rest of the run). `clearM`: body radius plus the obstacle margin, metres.
   */
  setSeatApproaches(obstacles: StaticObstacles, clearM: number): void {
    const out = new Float64Array(2);
    this.layout.spots.forEach((p, s) => {
      if (!p.sit) return;
      obstacles.approachOf(p.x, p.y, dcos(p.yaw), dsin(p.yaw), clearM, out);
      this.approachX[s] = out[0]!;
      this.approachY[s] = out[1]!;
    });
  }

  /** A waiter has reached its spot: it stands or sits there. */
  settle(ctx: SimContext, agents: CrowdAgents, slot: number): void {
    const w = ctx.world, L = this.layout, P = this.scene.pedestrians.body;
    const spot = L.spots[agents.spot[slot]!]!;
    const t = agents.tile[slot]!;
    agents.role[slot] = Role.waiter;
    agents.posture[slot] = spot.sit ? Posture.sit : Posture.stand;
    w.posX[slot] = spot.x + L.originX[t]!; w.posY[slot] = spot.y + L.originY[t]!;
    w.velX[slot] = 0; w.velY[slot] = 0;
    if (spot.sit) { w.height[slot] = P.seatedHeightM; w.lookH[slot] = P.seatedHeightM - P.eyeBelowTopM; }
  }

  /** Starts waiter `slot` walking to the nearest door of `bus`; it leaves the scene there. */
  startBoarding(ctx: SimContext, agents: CrowdAgents, slot: number, bus: number): void {
    const w = ctx.world, L = this.layout, P = this.scene.pedestrians.body, B = this.scene.vehicles.buses!;
    const t = agents.tile[slot]!, ox = L.originX[t]!, oy = L.originY[t]!;
    const x = w.posX[slot]! - ox, y = w.posY[slot]! - oy;
    const dir = L.laneDir[w.lane[bus]!]!;
    let doorX = 0, best = Infinity;
    for (const off of B.doorOffsetsM) {
      const dx = w.posX[bus]! - ox + dir * off;
      if (Math.abs(dx - x) < best) { best = Math.abs(dx - x); doorX = dx; }
    }
    const spot = L.spots[agents.spot[slot]!]!;
    if (spot.sit) {
      const gender = w.gender[slot] === Gender.female ? this.scene.pedestrians.body.heightFemaleM : this.scene.pedestrians.body.heightMaleM;
      w.height[slot] = gender; w.lookH[slot] = gender - P.eyeBelowTopM;
    }
    this.spotOwner[t * L.spots.length + agents.spot[slot]!] = -1;
    agents.spot[slot] = -1;
    agents.role[slot] = Role.walker;
    agents.posture[slot] = Posture.walk;
    agents.pathLen[slot] = 0;
    agents.pathIdx[slot] = 0;
    agents.lat[slot] = 0;
    // Step out to the front of the shelter line, then to the door.
    const side = y > this.doorY ? 1 : -1;
    const frontY = this.doorY + side * 1.0;
    const stepY = side > 0 ? Math.max(frontY, y - 1.5) : Math.min(frontY, y + 1.5);
    agents.pushPoint(slot, x, stepY, PointFlag.exact);
    agents.pushPoint(slot, doorX, frontY, 0);
    agents.pushPoint(slot, doorX, this.doorY, PointFlag.exact);
    agents.pathIdx[slot] = 0;
    agents.pathEnd[slot] = PathEnd.board;
  }

  /** Lets one person off bus `bus` at door `d` if the door is clear; returns whether one got off. */
  alight(ctx: SimContext, agents: CrowdAgents, bus: number, d: number): boolean {
    const w = ctx.world, L = this.layout, B = this.scene.vehicles.buses!, rng = this.alightRng;
    const t = agents.tile[bus]!, ox = L.originX[t]!, oy = L.originY[t]!;
    const dir = L.laneDir[w.lane[bus]!]!;
    const x = w.posX[bus]! - ox + dir * B.doorOffsetsM[d]!;
    const y = this.doorY;
    if (!this.isClear(ctx, t, x + ox, y + oy)) return false;
    const routeId = B.exitRoutes[Math.floor(rng.next() * B.exitRoutes.length)]!;
    const r = L.routes[2 * L.routeIndex.get(routeId)! + (rng.next() < 0.5 ? 0 : 1)]!;
    const P = this.scene.pedestrians.speed;
    const v = clippedNormal(rng, P.meanMps, P.sdMps, P.minMps, P.maxMps);
    const slot = this.addPerson(ctx, agents, t, x, y, headingOf(0, y > L.laneY[w.lane[bus]!]! ? 1 : -1), false, Group.ambient, rng, v, false);
    // Off the door onto the route at the nearest point, then along it.
    const n = r.xs.length;
    let bestSeg = 0, bestD = Infinity, qx = x, qy = y;
    for (let k = 0; k < n - 1; k++) {
      const px = r.xs[k]!, py = r.ys[k]!, sx = r.xs[k + 1]! - px, sy = r.ys[k + 1]! - py;
      const l2 = sx * sx + sy * sy;
      const uu = l2 > 0 ? Math.max(0, Math.min(1, ((x - px) * sx + (y - py) * sy) / l2)) : 0;
      const cx = px + sx * uu, cy = py + sy * uu;
      const dd = (cx - x) * (cx - x) + (cy - y) * (cy - y);
      if (dd < bestD) { bestD = dd; bestSeg = k; qx = cx; qy = cy; }
    }
    agents.pushPoint(slot, x, y, PointFlag.exact);
    agents.pushPoint(slot, qx, qy, PointFlag.exact);
    for (let k = bestSeg + 1; k < n && agents.pathLen[slot]! < MAX_PATH_POINTS; k++) agents.pushPoint(slot, r.xs[k]!, r.ys[k]!, r.flags[k]!);
    agents.pathIdx[slot] = 1;
    agents.lat[slot] = (rng.next() - 0.5) * r.widthM;
    return true;
  }

  /** Removes `slot` and what it carries, updating the counts; a subject's despawn event comes first. */
  despawn(ctx: SimContext, agents: CrowdAgents, slot: number): void {
    const w = ctx.world;
    if (!w.isActive(slot)) return;
    if ((w.flags[slot]! & Flag.subject) !== 0) this.emit(ctx, 'despawn', slot);
    const c = agents.carry[slot]!;
    if (c >= 0 && w.isActive(c) && w.owner[c] === slot && agents.uid[c] === w.uid[c]) {
      w.remove(c);
      agents.role[c] = Role.none; agents.uid[c] = 0;
    }
    const t = agents.tile[slot]!;
    if (agents.spot[slot]! >= 0) this.spotOwner[t * this.layout.spots.length + agents.spot[slot]!] = -1;
    if (agents.flow[slot]! >= 0) this.flowLive[agents.flow[slot]!]!--;
    if (agents.group[slot] === Group.subject) this.subjectsLive[t]!--;
    if (agents.group[slot] === Group.other) this.othersLive[t]!--;
    w.remove(slot);
    agents.role[slot] = Role.none;
    agents.uid[slot] = 0;
  }

  /** Keeps every tile at its counts: at most one new person per flow and kind per tile and step. */
  topUp(ctx: SimContext, agents: CrowdAgents): void {
    const L = this.layout, plan = L.plan, F = this.nFlows;
    const waiting = this.scene.situation === 'waiting';
    for (let t = 0; t < plan.tiles; t++) {
      for (let f = 0; f < F; f++) {
        if (this.flowLive[t * F + f]! < plan.flowCounts[t * F + f]!) this.spawnFlowWalker(ctx, agents, t, f, false);
      }
      if (this.subjectsLive[t]! < plan.subjectsPerTile[t]!) {
        if (waiting) {
          const s = this.freeSpot(t, true);
          if (s >= 0) this.spawnWaiter(ctx, agents, t, s, true, false);
        } else {
          // Several may have left in one step: a few tries, each with a new lateral place.
          for (let k = 0; k < 4 && this.subjectsLive[t]! < plan.subjectsPerTile[t]!; k++) this.spawnWalkingSubject(ctx, agents, t, false);
        }
      }
      if (waiting && this.othersLive[t]! < plan.othersPerTile[t]!) {
        const s = this.freeSpot(t, false);
        if (s >= 0) this.spawnWaiter(ctx, agents, t, s, false, false);
      }
    }
  }

  /** Boarding and alighting at the buses whose doors are open. */
  serveBuses(ctx: SimContext, agents: CrowdAgents, traffic: VehicleTraffic, from = 0): void {
    const B = this.scene.vehicles.buses;
    if (!B) return;
    const w = ctx.world;
    for (let k = 0; k < traffic.openedCount; k++) {
      const bus = traffic.openedBuses[k]!;
      agents.alightLeft[bus] = B.alight.min + Math.floor(this.alightRng.next() * (B.alight.max - B.alight.min + 1));
    }
    for (let bus = from; bus < w.count; bus++) {
      if (w.kind[bus] !== Kind.bus || !w.isActive(bus) || agents.uid[bus] !== w.uid[bus]) continue;
      if (agents.busState[bus] !== BusState.dwell) continue;
      if (agents.alightLeft[bus]! > 0 && this.alight(ctx, agents, bus, agents.alightLeft[bus]! % B.doorOffsetsM.length)) agents.alightLeft[bus]!--;
    }
  }

  /** If a bus of the waiter's line stands open in its tile with time enough left, the waiter goes to it. */
  maybeBoard(ctx: SimContext, agents: CrowdAgents, traffic: VehicleTraffic, slot: number, openBus: Int32Array): void {
    const t = agents.tile[slot]!, bus = openBus[t]!;
    if (bus < 0 || agents.line[bus] !== agents.line[slot]) return;
    const w = ctx.world;
    const dx = w.posX[bus]! - w.posX[slot]!, dy = w.posY[bus]! - w.posY[slot]!;
    const need = (Math.abs(dx) + Math.abs(dy)) / Math.max(0.5, w.prefSpeed[slot]!) + 2;
    if (dwellLeftS(agents.busState[bus]!, agents.busTimer[bus]!, traffic.timing) < need) return;
    this.startBoarding(ctx, agents, slot, bus);
  }
}

/** Heading (radians) of the unit direction (dx, dy), by the deterministic atan2. */
function headingOf(dx: number, dy: number): number {
  return datan2(dy, dx);
}
