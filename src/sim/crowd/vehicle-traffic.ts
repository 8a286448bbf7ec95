import { PI } from '../math/det-math';
import type { Rng } from '../random/rng-streams';
import type { SceneDefinition } from '../scene/scene-schema';
import { Kind } from '../world/entity-kind';
import { Flag, type World } from '../world/world';
import { BusState, stepBusDoors, type BusTiming } from './bus-schedule';
import { clippedNormal } from './clipped-normal';
import { CrowdAgents, Role } from './crowd-agents';
import type { CrowdLayout } from './crowd-layout';
import { idmAccel } from './intelligent-driver';

/** Most vehicles one lane of one tile holds (the ring buffer of its queue). */
const QUEUE_CAP = 64;
/** Harder braking a driver accepts to stop for people on a crossing, m/s^2. */
const CROSSING_BRAKE_MPS2 = 4;
/** Arrival time of a lane that has no cars (rate 0), seconds: never, and finite (state scans forbid NaN and infinities). */
const NEVER_S = 1e15;
/** nextCarAt before the lane's first step: its first slot's arrival is drawn then, so that construction draws nothing. */
const UNSCHEDULED = -1;
/** Distance of the stop line before a crossing, metres. */
const STOP_LINE_M = 1.5;
/** A car slower than this (m/s) at or behind its stop line yields to people at a crossing. */
const YIELDING_MPS = 0.5;

/**
 * Cars and buses in their lanes. Each lane of each tile keeps its vehicles in a queue ordered from
 * the front (furthest along) to the back, so the leader of a vehicle is the one before it: nobody
 * overtakes, every vehicle keeps its distance by the Intelligent Driver Model, and the centre stays
 * on the lane's line. Cars arrive at the lane start at the lane's rate and leave past the lane end.
 * Arrivals `poisson` (the bus stop): a Bernoulli draw per step with p = rate x dt, a Poisson
 * stream, whose count over T seconds spreads by its square root (+-13% over ten minutes of the
 * street's 6 a minute). Arrivals `stratified` (the street): time is cut into slots of one mean gap
 * (60 / rate seconds) and one car arrives in each slot, at a uniform point of it, so any stretch of
 * T seconds brings rate x T cars give or take one (see data/README.md for what each did to the
 * tables). Buses arrive on the scene's timetable, stop with their centre at `stopX`, open the
 * doors, dwell, close and leave. Vehicles stop at a crossing
 * when people are on it and they can still stop.
 */
export class VehicleTraffic {
  readonly lanes: number;
  private readonly queue: Int32Array;
  private readonly qHead: Int32Array;
  readonly qLen: Int32Array;
  private readonly pending: Int32Array;
  /** Car arrival probability per step for each scene car-lane entry, and its lane index. */
  private readonly carLane: Int32Array;
  private readonly carP: Float64Array;
  /** Whether the scene's cars arrive stratified (else a Bernoulli draw per step, carP). */
  private readonly stratified: boolean;
  /** Stratified: the slot length (mean gap, seconds) of each car-lane entry; per tile x entry, the current slot's start and its arrival time (seconds; UNSCHEDULED before the first step). */
  private readonly carGapS: Float64Array;
  private readonly slotStart: Float64Array;
  private readonly nextCarAt: Float64Array;
  private readonly nextBusAt: Float64Array;
  private readonly busLane: number;
  readonly timing: BusTiming;
  /** Slots of buses whose doors just opened this step (read by the spawner), and their count. */
  readonly openedBuses: Int32Array;
  openedCount = 0;
  /** Buses spawned so far: bus k serves line k mod lines. */
  private busSerial = 0;

  constructor(private readonly scene: SceneDefinition, private readonly layout: CrowdLayout, private readonly rng: Rng, dt: number) {
    const T = layout.plan.tiles;
    this.lanes = layout.laneY.length;
    this.queue = new Int32Array(T * this.lanes * QUEUE_CAP).fill(-1);
    this.qHead = new Int32Array(T * this.lanes);
    this.qLen = new Int32Array(T * this.lanes);
    this.pending = new Int32Array(T * this.lanes);
    const cl = scene.vehicles.cars.lanes;
    this.carLane = new Int32Array(cl.map((l) => layout.laneIndex.get(l.lane)!));
    this.carP = new Float64Array(cl.length);
    for (let i = 0; i < cl.length; i++) this.carP[i] = Math.min(1, (layout.plan.carRatePerMin[i]! / 60) * dt);
    this.stratified = scene.vehicles.cars.arrivals === 'stratified';
    this.carGapS = new Float64Array(cl.length);
    for (let i = 0; i < cl.length; i++) {
      const rate = layout.plan.carRatePerMin[i]!;
      this.carGapS[i] = rate > 0 ? 60 / rate : NEVER_S;
    }
    this.slotStart = new Float64Array(T * cl.length);
    this.nextCarAt = new Float64Array(T * cl.length).fill(UNSCHEDULED);
    const b = scene.vehicles.buses;
    this.busLane = b ? layout.laneIndex.get(b.lane)! : -1;
    this.nextBusAt = new Float64Array(T).fill(b ? b.firstAtS : 1e15) // 1e15 s: never (finite, so state scans stay clean);
    this.timing = { dwellS: b?.dwellS ?? 0, doorS: b?.doorS ?? 1 };
    this.openedBuses = new Int32Array(Math.max(1, T));
  }

  /** Vehicle slot at position k (0 = front) of the queue of lane `lane` in tile `t`. */
  at(t: number, lane: number, k: number): number {
    const q = t * this.lanes + lane;
    return this.queue[q * QUEUE_CAP + ((this.qHead[q]! + k) % QUEUE_CAP)]!;
  }

  private pushBack(q: number, slot: number): void {
    this.queue[q * QUEUE_CAP + ((this.qHead[q]! + this.qLen[q]!) % QUEUE_CAP)] = slot;
    this.qLen[q]!++;
  }

  private popFront(q: number): void {
    this.queue[q * QUEUE_CAP + this.qHead[q]!] = -1;
    this.qHead[q] = (this.qHead[q]! + 1) % QUEUE_CAP;
    this.qLen[q]!--;
  }

  /** Adds a car or bus at tile x `x` of lane `lane` in tile `t`, moving at `v` m/s. Returns the slot or -1 if the queue is full. */
  addVehicle(world: World, agents: CrowdAgents, t: number, lane: number, x: number, bus: boolean, prefV: number, v: number, time: number): number {
    const q = t * this.lanes + lane;
    if (this.qLen[q]! >= QUEUE_CAP) return -1;
    const c = this.scene.vehicles.cars, b = this.scene.vehicles.buses;
    const len = bus && b ? b.lengthM : c.lengthM, wid = bus && b ? b.widthM : c.widthM, hgt = bus && b ? b.heightM : c.heightM;
    const dir = this.layout.laneDir[lane]!;
    const slot = world.add({
      kind: bus ? Kind.bus : Kind.car,
      x: x + this.layout.originX[t]!, y: this.layout.laneY[lane]! + this.layout.originY[t]!,
      vx: dir * v, vy: 0, yaw: dir > 0 ? 0 : PI,
      radius: len / 2, halfLength: len / 2, halfWidth: wid / 2, height: hgt, lookH: hgt * 0.6,
      prefSpeed: prefV, lane, flags: Flag.moving,
    }, time);
    agents.grow(world.capacity);
    agents.reset(slot, world.uid[slot]!, Role.vehicle, t);
    agents.speed[slot] = v;
    agents.busState[slot] = bus ? BusState.approach : BusState.leaving;
    if (bus) agents.line[slot] = this.busSerial++ % (b?.lines ?? 1);
    this.pushBack(q, slot);
    return slot;
  }

  /** Lane start (tile x of a new vehicle's centre) for a vehicle of half length `hl`. */
  private laneStart(lane: number, hl: number): number {
    const g = this.scene.layout.ground;
    return this.layout.laneDir[lane]! > 0 ? g.xMin - hl : g.xMax + hl;
  }

  /** Places cars along every lane at time 0, spaced like the arrival stream at their speeds. */
  populate(world: World, agents: CrowdAgents): void {
    const g = this.scene.layout.ground;
    const c = this.scene.vehicles.cars;
    for (let t = 0; t < this.layout.plan.tiles; t++) {
      for (let i = 0; i < this.carLane.length; i++) {
        const lane = this.carLane[i]!, dir = this.layout.laneDir[lane]!;
        const rate = this.layout.plan.carRatePerMin[i]! / 60;
        if (!(rate > 0)) continue;
        const meanGap = c.speed.meanMps / rate;
        // From the lane end back to its start; the front of the queue is the furthest along.
        let s = meanGap * this.rng.next();
        const len = g.xMax - g.xMin;
        while (s < len) {
          const v = clippedNormal(this.rng, c.speed.meanMps, c.speed.sdMps, c.speed.minMps, c.speed.maxMps);
          const x = dir > 0 ? g.xMax - s : g.xMin + s;
          if (this.addVehicle(world, agents, t, lane, x, false, v, v, 0) < 0) break;
          s += Math.max(c.lengthM + c.idm.minGapM + v * c.idm.headwayS, meanGap * (0.5 + this.rng.next()));
        }
      }
    }
  }

  /**
   * Moves every vehicle one step, spawns arrivals and removes the vehicles past the lane end.
   * `crossingBusy[t * crossings + c]` tells whether people are on crossing c of tile t.
   */
  step(world: World, agents: CrowdAgents, time: number, dt: number, crossingBusy: Uint8Array, remove: (slot: number) => void): void {
    const L = this.layout, g = this.scene.layout.ground, idm = this.scene.vehicles.cars.idm;
    const bus = this.scene.vehicles.buses;
    const nCross = L.crossXMin.length;
    this.openedCount = 0;
    for (let t = 0; t < L.plan.tiles; t++) {
      const ox = L.originX[t]!;
      for (let lane = 0; lane < this.lanes; lane++) {
        const q = t * this.lanes + lane;
        const dir = L.laneDir[lane]!;
        for (let k = 0; k < this.qLen[q]!; k++) {
          const s = this.at(t, lane, k);
          const x = world.posX[s]! - ox, hl = world.halfLength[s]!;
          const v = agents.speed[s]!;
          const front = x + dir * hl;
          let a: number;
          if (k > 0) {
            const l = this.at(t, lane, k - 1);
            const gap = dir * (world.posX[l]! - ox - x) - hl - world.halfLength[l]!;
            a = idmAccel(v, world.prefSpeed[s]!, gap, v - agents.speed[l]!, idm);
          } else {
            a = idmAccel(v, world.prefSpeed[s]!, Infinity, 0, idm);
          }
          // A bus approaching its stop treats the stop as a standing obstacle ahead of its front.
          if (world.kind[s] === Kind.bus && bus && agents.busState[s]! <= BusState.closing) {
            const gap = dir * (bus.stopX + dir * hl - front) + idm.minGapM;
            a = Math.min(a, idmAccel(v, world.prefSpeed[s]!, gap, v, idm));
          }
          // Stop before a crossing with people on it, if it can still stop.
          for (let c = 0; c < nCross; c++) {
            if (crossingBusy[t * nCross + c] === 0) continue;
            const line = dir > 0 ? L.crossXMin[c]! - STOP_LINE_M : L.crossXMax[c]! + STOP_LINE_M;
            const toLine = dir * (line - front);
            if (toLine >= -0.01 && toLine >= (v * v) / (2 * CROSSING_BRAKE_MPS2) - 0.5) {
              a = Math.min(a, idmAccel(v, world.prefSpeed[s]!, toLine + idm.minGapM, v, idm));
            }
          }
          let nv = v + a * dt;
          if (nv < 0) nv = 0;
          agents.speed[s] = nv;
          world.posX[s] = world.posX[s]! + dir * nv * dt;
          world.velX[s] = dir * nv;
          world.velY[s] = 0;
          if (world.kind[s] === Kind.bus && bus) {
            const atStop = Math.abs(world.posX[s]! - ox - bus.stopX) < 0.5 && nv < 0.3;
            if (atStop && agents.busState[s]! !== BusState.leaving) { agents.speed[s] = 0; world.velX[s] = 0; }
            if (stepBusDoors(agents.busState, agents.busTimer, agents.door, s, atStop, dt, this.timing)) this.openedBuses[this.openedCount++] = s;
          }
        }
        // Leave past the lane end (only the front can be past it).
        while (this.qLen[q]! > 0) {
          const s = this.at(t, lane, 0);
          const x = world.posX[s]! - ox;
          const past = dir > 0 ? x - world.halfLength[s]! > g.xMax : x + world.halfLength[s]! < g.xMin;
          if (!past) break;
          this.popFront(q);
          remove(s);
        }
      }
      // Arrivals: cars stratified in time (or by a Bernoulli draw per step), buses on the timetable.
      for (let i = 0; i < this.carLane.length; i++) {
        const lane = this.carLane[i]!, q = t * this.lanes + lane;
        if (this.stratified) {
          const j = t * this.carLane.length + i;
          const gap = this.carGapS[i]!;
          if (this.nextCarAt[j] === UNSCHEDULED) this.nextCarAt[j] = gap < NEVER_S ? gap * this.rng.next() : NEVER_S;
          // At most one arrival per step (a slot is far longer than a step at any allowed rate but the highest).
          if (time >= this.nextCarAt[j]!) {
            this.pending[q] = Math.min(this.pending[q]! + 1, 3);
            const start = this.slotStart[j]! + gap;
            this.slotStart[j] = start;
            this.nextCarAt[j] = start + gap * this.rng.next();
          }
        } else if (this.rng.next() < this.carP[i]!) this.pending[q] = Math.min(this.pending[q]! + 1, 3);
        if (this.pending[q]! > 0 && this.trySpawn(world, agents, t, lane, false, time)) this.pending[q]!--;
      }
      if (bus && time >= this.nextBusAt[t]!) {
        if (this.trySpawn(world, agents, t, this.busLane, true, time)) this.nextBusAt[t] = this.nextBusAt[t]! + bus.intervalS;
      }
    }
  }

  /** Spawns a vehicle at the start of a lane if the last one has left room; returns whether it did. */
  private trySpawn(world: World, agents: CrowdAgents, t: number, lane: number, isBus: boolean, time: number): boolean {
    const c = this.scene.vehicles.cars, b = this.scene.vehicles.buses;
    const hl = (isBus && b ? b.lengthM : c.lengthM) / 2;
    const x0 = this.laneStart(lane, hl);
    const dir = this.layout.laneDir[lane]!;
    const q = t * this.lanes + lane;
    let v = isBus && b ? b.speedMps : clippedNormal(this.rng, c.speed.meanMps, c.speed.sdMps, c.speed.minMps, c.speed.maxMps);
    const pref = v;
    if (this.qLen[q]! > 0) {
      const last = this.at(t, lane, this.qLen[q]! - 1);
      const gap = dir * (world.posX[last]! - this.layout.originX[t]! - x0) - hl - world.halfLength[last]!;
      const vl = agents.speed[last]!;
      if (gap < c.idm.minGapM + Math.min(v, vl) * c.idm.headwayS + 1) return false;
      if (vl < v) v = vl;
    }
    return this.addVehicle(world, agents, t, lane, x0, isBus, pref, v, time) >= 0;
  }

  /** True if a vehicle in tile `t` is on crossing c or so close to it that it could not stop comfortably. */
  crossingThreatened(world: World, agents: CrowdAgents, t: number, c: number): boolean {
    const L = this.layout, ox = L.originX[t]!, idm = this.scene.vehicles.cars.idm;
    const x0 = L.crossXMin[c]!, x1 = L.crossXMax[c]!;
    for (let lane = 0; lane < this.lanes; lane++) {
      const dir = L.laneDir[lane]!;
      const q = t * this.lanes + lane;
      for (let k = 0; k < this.qLen[q]!; k++) {
        const s = this.at(t, lane, k);
        const x = world.posX[s]! - ox, hl = world.halfLength[s]!, v = agents.speed[s]!;
        if (x + hl > x0 - 0.5 && x - hl < x1 + 0.5) return true;
        const front = x + dir * hl;
        const toCross = dir > 0 ? x0 - front : front - x1;
        // A car standing at or behind its stop line is yielding (it stops there for people on the
        // crossing): no threat. Counting it kept a walker at the kerb, on the crossing's edge, and the
        // car stopped for that walker, waiting for each other for the rest of the run.
        if (v < YIELDING_MPS && toCross >= STOP_LINE_M - 0.01) continue;
        if (toCross >= 0 && toCross < (v * v) / (2 * idm.brakeMps2) + v * 1.5 + STOP_LINE_M + 1) return true;
      }
    }
    return false;
  }
}
