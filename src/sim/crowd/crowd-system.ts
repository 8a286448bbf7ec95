import { DEG } from '../math/det-math';
import type { SimContext, SimSystem } from '../sim-context';
import { Kind } from '../world/entity-kind';
import { Flag } from '../world/world';
import { applyFacingGaze, faceAhead } from './ambient-gaze';
import { BusState } from './bus-schedule';
import { followOwner, followOwners } from './carried-objects';
import { CrowdAgents, PathEnd, Posture, Role } from './crowd-agents';
import { CrowdLayout } from './crowd-layout';
import { PedestrianSteering, turnToward, WalkResult } from './pedestrian-steering';
import { PeopleGrid } from './people-grid';
import { CrowdSpawner } from './spawner';
import { VehicleTraffic } from './vehicle-traffic';

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const ACTIVE = Flag.active, FAR_SIDE = Flag.farSide, WALKER = Role.walker, WAITER = Role.waiter, END_WAIT = PathEnd.wait;

/**
 * Builds the scene's entities and moves the crowd each step: static objects, waiting people at
 * their spots (some with a phone or bag), passers-by on the sidewalk routes, walking subjects on
 * the studied stretch, cars in their lanes and buses that stop, open their doors and leave.
 *
 * Counts: subjects = config.crowd.subjects ?? scene.defaultSubjects; every other count and rate is
 * the scene's times config.crowd.scale. When one copy of the layout has too little room, the
 * layout is tiled (parallel copies, see src/sim/scene/scene-tiling.ts); `layout.plan` tells how.
 *
 * Order within a step: walkers and waiters in ascending slot order (steering, arrival, boarding),
 * then vehicles, then boarding/alighting at open buses, then spawns to keep the counts, then carried
 * objects follow their owners, then the non-subjects' facing gaze. The static objects are created
 * first (slots [0, staticEnd)) and never move or leave, so every per-step loop runs over the
 * dynamic slots [staticEnd, count) only; steering finds its neighbours in the crowd's own grid of
 * people (`people`, rebuilt at the start of each step from the same positions ctx.index holds).
 * Per-step work is linear in the number of moving entities and tiles, and creates no objects in
 * steady state except for newcomers (their random streams and stream keys).
 *
 * For the renderer: `posture(slot)` (stand, sit, walk), `doorOpen(slot)` (0 closed .. 1 open for
 * buses), `layout.originX/originY` (tile origins; each tile draws the scene's layout).
 */
export class CrowdSystem implements SimSystem {
  readonly layout: CrowdLayout;
  readonly agents = new CrowdAgents();
  readonly traffic: VehicleTraffic;
  readonly spawner: CrowdSpawner;
  readonly steering: PedestrianSteering;
  /** The crowd's neighbour grid of people (steering queries), over the whole tile plan. */
  readonly people: PeopleGrid;
  /** Slots [0, staticEnd) hold the layout's static objects (created first, never removed). */
  staticEnd = 0;
  private readonly crossingBusy: Uint8Array;
  /** Goal yaw and largest turn of a waiter this step (turnToward's input), radians. */
  private readonly turnIo = new Float64Array(2);
  private readonly openBus: Int32Array;
  private ctxRef: SimContext;
  private readonly removeVehicle = (slot: number): void => this.spawner.despawn(this.ctxRef, this.agents, slot);

  constructor(ctx: SimContext) {
    this.ctxRef = ctx;
    const scene = ctx.scene, cfg = ctx.config;
    const subjects = cfg.crowd.subjects ?? scene.defaultSubjects;
    this.layout = new CrowdLayout(scene, cfg.crowd.scale, subjects);
    this.traffic = new VehicleTraffic(scene, this.layout, ctx.rng.stream('crowd:traffic'), ctx.dt);
    const g = scene.layout.ground, plan = this.layout.plan, pad = 2;
    const tileRows = Math.ceil(plan.tiles / plan.cols);
    // Cells of the sense radius: a steering query visits three short row runs.
    this.people = new PeopleGrid(g.xMin - pad, g.yMin - pad, (plan.cols - 1) * plan.pitchX + g.xMax + pad, (tileRows - 1) * plan.pitchY + g.yMax + pad,
      Math.max(0.5, scene.pedestrians.steering.senseRadiusM), scene.pedestrians.steering.senseRadiusM);
    this.spawner = new CrowdSpawner(scene, this.layout, ctx.rng, cfg.profiles.femaleShare, this.people);
    this.steering = new PedestrianSteering(scene, this.layout, ctx.dt);
    this.spawner.setSeatApproaches(this.steering.obstacles, scene.pedestrians.body.radiusM + scene.pedestrians.steering.obstacleMarginM);
    this.crossingBusy = new Uint8Array(Math.max(1, this.layout.plan.tiles * this.layout.crossXMin.length));
    this.openBus = new Int32Array(this.layout.plan.tiles).fill(-1);
    this.agents.grow(ctx.world.capacity);
  }

  /** Creates the scene's static objects and initial crowd at time 0. */
  init(ctx: SimContext): void {
    this.ctxRef = ctx;
    const w = ctx.world, L = this.layout, scene = ctx.scene, plan = L.plan, sp = this.spawner;
    for (let t = 0; t < plan.tiles; t++) {
      const ox = L.originX[t]!, oy = L.originY[t]!;
      for (const o of scene.layout.objects) {
        let flags = 0;
        if (o.flags.includes('farSide') || L.inFarSide(o.x, o.y)) flags |= Flag.farSide;
        if (o.flags.includes('unperceivable')) flags |= Flag.unperceivable;
        w.add({
          kind: Kind[o.kind], x: o.x + ox, y: o.y + oy, yaw: o.yawDeg * DEG,
          radius: o.round ? o.lengthM / 2 : Math.max(o.lengthM, o.widthM) / 2,
          halfLength: o.round ? 0 : o.lengthM / 2, halfWidth: o.round ? 0 : o.widthM / 2,
          height: o.heightM, lookH: o.lookHM ?? o.heightM / 2, flags,
        }, 0);
      }
    }
    this.staticEnd = w.count;
    this.agents.grow(w.capacity);
    const waiting = scene.situation === 'waiting';
    for (let t = 0; t < plan.tiles; t++) {
      if (waiting) {
        for (let k = 0; k < plan.subjectsPerTile[t]!; k++) {
          const s = sp.freeSpot(t, true);
          if (s < 0) break;
          sp.spawnWaiter(ctx, this.agents, t, s, true, true);
        }
        for (let k = 0; k < plan.othersPerTile[t]!; k++) {
          const s = sp.freeSpot(t, false);
          if (s < 0) break;
          sp.spawnWaiter(ctx, this.agents, t, s, false, true);
        }
      } else {
        // Subjects spread over the stretch (a few tries each if the place is taken).
        for (let k = 0; k < plan.subjectsPerTile[t]!; k++) {
          for (let tries = 0; tries < 8; tries++) if (sp.spawnWalkingSubject(ctx, this.agents, t, true)) break;
        }
      }
      const F = scene.pedestrians.flows.length;
      for (let f = 0; f < F; f++) {
        for (let k = 0; k < plan.flowCounts[t * F + f]!; k++) {
          for (let tries = 0; tries < 8; tries++) if (sp.spawnFlowWalker(ctx, this.agents, t, f, true)) break;
        }
      }
      // Fresh spawns are checked against each other; the index is rebuilt only after init.
    }
    this.traffic.populate(w, this.agents);
    followOwners(w, this.agents, this.staticEnd);
    if (ctx.config.crowd.ambientGaze === 'facing') applyFacingGaze(w, this.agents, this.staticEnd);
  }

  update(ctx: SimContext): void {
    this.ctxRef = ctx;
    const w = ctx.world, a = this.agents, L = this.layout, dt = ctx.dt;
    a.grow(w.capacity);
    this.spawner.beginStep();
    this.steering.beginStep(ctx.stepIndex, w.capacity);
    this.crossingBusy.fill(0);
    this.findOpenBuses(ctx);
    const turnIo = this.turnIo;
    turnIo[1] = ctx.scene.pedestrians.steering.turnRateDegS * DEG * dt;
    const fs = ctx.scene.layout.farSide, farX0 = fs.xMin, farX1 = fs.xMax, farY0 = fs.yMin, farY1 = fs.yMax;
    this.people.rebuild(w, this.staticEnd);
    for (let i = this.staticEnd; i < w.count; i++) {
      if ((w.flags[i]! & ACTIVE) === 0 || a.uid[i] !== w.uid[i]) continue;
      const role = a.role[i];
      if (role === WALKER) {
        const r = this.steering.step(w, a, this.people, this.traffic, i, this.crossingBusy);
        if (r === WalkResult.arrived) {
          if (a.pathEnd[i] === END_WAIT) this.spawner.settle(ctx, a, i);
          else { this.spawner.despawn(ctx, a, i); continue; }
        }
        const t = a.tile[i]!;
        // In the far-side region (L.inFarSide, inlined: no numbers passed, V8 would box them).
        const fx = w.posX[i]! - L.originX[t]!, fy = w.posY[i]! - L.originY[t]!;
        const far = fx >= farX0 && fx <= farX1 && fy >= farY0 && fy <= farY1;
        w.flags[i] = far ? w.flags[i]! | FAR_SIDE : w.flags[i]! & ~FAR_SIDE;
      } else if (role === WAITER) {
        turnIo[0] = a.restYaw[i]!;
        turnToward(w, i, turnIo);
        if (ctx.time >= a.waitUntil[i]!) this.spawner.maybeBoard(ctx, a, this.traffic, i, this.openBus);
      }
    }
    this.steering.turnQueued(w);
    this.traffic.step(w, a, ctx.time, dt, this.crossingBusy, this.removeVehicle);
    this.spawner.serveBuses(ctx, a, this.traffic, this.staticEnd);
    this.spawner.topUp(ctx, a);
    // followOwners then applyFacingGaze, as one pass: the first writes only carried objects and
    // the second only people, from fields of people the first never writes (the shared cos/sin
    // memo holds the same values whichever fills it), so the result is the same.
    if (ctx.config.crowd.ambientGaze === 'facing') for (let i = this.staticEnd; i < w.count; i++) { followOwner(w, a, i); faceAhead(w, a, i); }
    else followOwners(w, a, this.staticEnd);
  }

  /** For each tile, a bus standing at the stop with its doors open (or -1). */
  private findOpenBuses(ctx: SimContext): void {
    this.openBus.fill(-1);
    const bus = ctx.scene.vehicles.buses;
    if (!bus) return;
    const lane = this.layout.laneIndex.get(bus.lane)!;
    for (let t = 0; t < this.layout.plan.tiles; t++) {
      const n = this.traffic.qLen[t * this.traffic.lanes + lane]!;
      for (let k = 0; k < n; k++) {
        const s = this.traffic.at(t, lane, k);
        if (ctx.world.kind[s] === Kind.bus && this.agents.busState[s] === BusState.dwell) { this.openBus[t] = s; break; }
      }
    }
  }

  /** Posture of the person in `slot` (Posture.stand, sit or walk); stand for anything else. */
  posture(slot: number): number {
    return this.agents.uid[slot] === this.ctxRef.world.uid[slot] ? this.agents.posture[slot]! : Posture.stand;
  }

  /** Door opening of the bus in `slot`, 0 closed .. 1 open (0 for anything that is not a bus). */
  doorOpen(slot: number): number {
    const w = this.ctxRef.world;
    return w.kind[slot] === Kind.bus && this.agents.uid[slot] === w.uid[slot] ? this.agents.door[slot]! : 0;
  }
}
