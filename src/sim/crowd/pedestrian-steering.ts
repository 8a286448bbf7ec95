import { datan2, DEG, wrapAngle } from '../math/det-math';
import type { SceneDefinition } from '../scene/scene-schema';
import { NeighbourBuffer } from '../spatial/neighbour-index';
import type { World } from '../world/world';
import { avoidPeople, separateHard, type AvoidanceParams } from './collision-avoidance';
import { CrowdAgents, MAX_PATH_POINTS, PathEnd, PointFlag, Role } from './crowd-agents';
import type { CrowdLayout } from './crowd-layout';
import { AvoidIn, avoidObstacles, pushOutOfObstacles, REACH_SLACK_M, type ObstacleParams } from './obstacle-avoidance';
import { currentTarget, reachedTarget } from './path-following';
import type { PeopleGrid } from './people-grid';
import { StaticObstacles } from './static-obstacles';
import type { VehicleTraffic } from './vehicle-traffic';
import { WalkableArea } from './walkable-area';

/** Result of one walker step. */
export const WalkResult = { walking: 0, arrived: 1 } as const;

/** Exact points (spots, doors) count as reached within this distance, metres. */
const EXACT_REACH_M = 0.2;
/**
 * Reach of a bus door, the end of a boarding walk, metres: people crowding one door stand a body
 * apart around its point, and with the exact reach the two nearest stayed 0.2 m from it, each
 * held off by the other, for the rest of the run.
 */
const DOOR_REACH_M = 0.6;
/** Arrival: a walker slows down over this distance before an exact final point, metres. */
const ARRIVE_M = 1.0;
/** Most people a walker's contact list holds; a walker with more near it queries every step instead. */
const CONTACT_MAX = 16;
/**
 * Extra reach of a contact list beyond contact plus the largest approach between two updates,
 * metres: covers the hard corrections (pushes out of people, objects, off the road), which are
 * not bounded by the speed cap.
 */
const CONTACT_SLACK_M = 0.3;
/**
 * A walker's body turns toward the direction of its velocity; the goal yaw (a datan2) is computed
 * again only when that direction moved by more than this since the last time: the sine of the
 * angle between them, about 0.23 degrees. The facing then lags the walking direction by less than
 * that, which nobody sees, and a straight walk costs one datan2 instead of one per step.
 */
const HEADING_TOLERANCE = 0.004;
/**
 * A cell counts as inside a walkable rectangle only with this margin on every side, metres: a
 * point's cell comes from a rounded subtraction, so the point may lie a rounding error outside it.
 */
const CLEAR_PAD_M = 1e-6;
/** Step stamp of a walker that never computed its avoidance (far in the past). */
const NEVER = -(2 ** 30);

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const WALKER = Role.walker, CROSS_WAIT = PointFlag.crossWait, EXACT = PointFlag.exact;

/**
 * Steering of one walking person per step (Reynolds-style behaviours summed into a desired
 * velocity, then relaxed toward it): path following toward the current waypoint, avoidance of
 * and separation from other people (neighbours within the sense radius from the crowd's people
 * grid, which holds the positions at the start of the step, as the simulation's index does),
 * avoidance of solid objects (through the static obstacle grid, built once), a wait at the kerb before a crossing until no
 * car is near. After the move, hard constraints keep bodies from overlapping, out of objects and
 * on the sidewalks or crossings. The body turns toward the walking direction at a bounded rate.
 * Allocates nothing per call once its per-slot arrays have grown to the world's capacity.
 *
 * Rates: path following, the move and the hard constraints run every step. The avoidance of
 * people and objects (the neighbour query and both avoidance terms, most of the cost) runs at the
 * scene's `steering.avoidanceRateHz`: every `avoidEvery` steps per walker, staggered by slot
 * (walker i on the steps where (step + i) % avoidEvery = 0, and on its first step as a walker),
 * its velocity correction kept in between, as crowd simulations commonly update local avoidance
 * below the frame rate. The hard separation needs the people in contact every step: each
 * avoidance update keeps a contact list of the neighbours within contact plus the largest
 * approach until the next update (both at the top speed) plus CONTACT_SLACK_M, a superset of
 * everyone who can touch the walker before then (people spawned in between are placed clear of
 * others and see the walker in their own first update).
 */
export class PedestrianSteering {
  readonly obstacles: StaticObstacles;
  readonly walkable: WalkableArea;
  private readonly nb = new NeighbourBuffer(64);
  /** Target scratch: currentTarget's t[0..3], then the walker's tile position and the reach radii (see reachedTarget). */
  private readonly target = new Float64Array(8);
  private readonly acc = new Float64Array(2);
  /** Tile position and radius for pushOutOfObstacles. */
  private readonly pos = new Float64Array(3);
  private readonly avoidIn = new Float64Array(AvoidIn.size);
  private readonly obsScratch = new Float64Array(StaticObstacles.SCRATCH);
  /** turnToward's input (goal yaw, largest turn), radians. */
  private readonly turn = new Float64Array(2);
  /** Walkers whose body turns this step (see turnQueued), in walking order. */
  private turnSlots = new Int32Array(256);
  private turnCount = 0;
  private readonly avoid: AvoidanceParams;
  private readonly obst: ObstacleParams;
  private readonly reachM: number;
  private readonly tau: number;
  private readonly maxFactor: number;
  private readonly turnRate: number;
  /** Steps between two avoidance updates of one walker (from the scene's avoidanceRateHz, at least 1). */
  readonly avoidEvery: number;
  /** Reach of a contact list, metres (see the class comment). */
  readonly contactM: number;
  /** The step being computed (ctx.stepIndex, set by beginStep). */
  private stepIndex = 0;
  /** Per slot: the kept avoidance velocity (m/s), the step and world uid of its update. */
  private avoidX = new Float64Array(0);
  private avoidY = new Float64Array(0);
  private avoidStep = new Int32Array(0);
  private avoidUid = new Int32Array(0);
  /** Per slot: contact list (CONTACT_MAX slots from slot * CONTACT_MAX, ascending) and its length (-1: too many, query every step). */
  private contactIds = new Int32Array(0);
  private contactCount = new Int32Array(0);
  /**
   * Per slot: the current target as currentTarget writes it (tile point, segment direction, flags)
   * and its key (pathVer * MAX_PATH_POINTS + pathIdx; -1: none). Recomputed only when the key
   * changes: the path arrays are the widest per-walker data a step would otherwise read.
   */
  private tgtKey = new Int32Array(0);
  private tgtX = new Float64Array(0);
  private tgtY = new Float64Array(0);
  private tgtUx = new Float64Array(0);
  private tgtUy = new Float64Array(0);
  private tgtFlags = new Uint8Array(0);
  /** Per slot: unit walking direction of the last goal yaw computed (0, 0: none) and that yaw, radians. */
  private headX = new Float64Array(0);
  private headY = new Float64Array(0);
  private headYaw = new Float64Array(0);
  /**
   * Per cell of the obstacle grid: 1 when its near list is empty and the whole cell (grown by
   * CLEAR_PAD_M) lies inside one walkable rectangle. A walker small enough for pushOutOfObstacles'
   * near-list path (nearReachM - radius - REACH_SLACK_M > 0, the same expression) ending its move in such a cell is pushed out of
   * nothing and is on walkable ground, so both checks are skipped with the same result.
   */
  private readonly clearCell: Uint8Array;
  private agentsRef: CrowdAgents | null = null;
  /** Whether the other person in a hard contact moves too (walkers share the correction). */
  private readonly otherMoves = (j: number): boolean => this.agentsRef !== null && this.agentsRef.role[j] === WALKER;

  /** `dt`: the simulation's fixed step, seconds. */
  constructor(scene: SceneDefinition, private readonly layout: CrowdLayout, private readonly dt: number) {
    const st = scene.pedestrians.steering;
    this.avoid = { horizonS: st.horizonS, avoidGainMps: st.avoidGainMps, separationGainMps: st.separationGainMps };
    this.obst = { marginM: st.obstacleMarginM, gainMps: st.obstacleGainMps, lookAheadS: 0.7 };
    this.reachM = st.waypointReachM;
    this.tau = st.relaxationS;
    this.maxFactor = st.maxSpeedFactor;
    this.turnRate = st.turnRateDegS * DEG;
    this.avoidEvery = Math.max(1, Math.round(1 / (st.avoidanceRateHz * dt)));
    // An obstacle matters to a person within margin + radius of it, at its position or at the point
    // it reaches in lookAheadS at its highest speed (the avoidance looks that far ahead).
    const body = scene.pedestrians.body.radiusM;
    const vmax = Math.max(scene.pedestrians.speed.maxMps, scene.subjects.speed?.maxMps ?? 0) * this.maxFactor;
    // The near lists: the margin plus the body (avoidance at the current point, contact tests).
    this.obstacles = new StaticObstacles(scene, this.obst.marginM + body + vmax * this.obst.lookAheadS + 0.05, this.obst.marginM + body + 0.05);
    this.walkable = new WalkableArea(scene, scene.pedestrians.body.radiusM);
    this.obstacles.setPassSides(body, (x, y) => this.walkable.contains(x, y));
    this.clearCell = clearCells(this.obstacles, this.walkable);
    // Two people approach each other by at most twice the top speed times the steps until the next update.
    this.contactM = 2 * body + 2 * vmax * this.avoidEvery * dt + CONTACT_SLACK_M;
    this.target[6] = this.reachM;
    this.target[7] = EXACT_REACH_M;
  }

  /**
   * Moves walker `i` by one step of `dt` seconds. Marks crossing c of its tile busy in
   * `crossingBusy` while it is on it. Returns WalkResult.arrived when it reached its final point.
   * Numbers travel through scratch arrays, not call arguments (V8 would box each one passed).
   */
  step(world: World, agents: CrowdAgents, people: PeopleGrid, traffic: VehicleTraffic, i: number, crossingBusy: Uint8Array): number {
    this.agentsRef = agents;
    const dt = this.dt;
    const L = this.layout;
    const t = agents.tile[i]!;
    const ox = L.originX[t]!, oy = L.originY[t]!;
    let lx = world.posX[i]! - ox, ly = world.posY[i]! - oy;
    const tg = this.target;
    const nCross = L.crossXMin.length;

    // Path following, with the wait at the kerb.
    let flags = this.targetOf(agents, i);
    let hold = false;
    tg[4] = lx; tg[5] = ly;
    while (this.reached(agents, i, flags)) {
      const k = agents.pathIdx[i]!;
      if (k >= agents.pathLen[i]! - 1) return WalkResult.arrived;
      if ((flags & CROSS_WAIT) !== 0) {
        const nx = agents.pathX[i * MAX_PATH_POINTS + k + 1]!;
        const c = L.crossingAt(nx);
        if (c >= 0 && traffic.crossingThreatened(world, agents, t, c)) { hold = true; break; }
        if (c >= 0) crossingBusy[t * nCross + c] = 1;
      }
      agents.pathIdx[i] = k + 1;
      flags = this.targetOf(agents, i);
    }

    const pref = world.prefSpeed[i]!;
    let dvx = 0, dvy = 0;
    if (!hold) {
      const dx = tg[0]! - lx, dy = tg[1]! - ly;
      const d = Math.sqrt(dx * dx + dy * dy);
      if (d > 1e-9) {
        let sp = pref;
        const last = agents.pathIdx[i]! === agents.pathLen[i]! - 1;
        if (last && (flags & EXACT) !== 0 && d < ARRIVE_M) sp = (pref * d) / ARRIVE_M;
        dvx = (dx / d) * sp; dvy = (dy / d) * sp;
      }
    }

    // People and objects: recomputed when due (see the class comment), else the kept correction.
    const r = world.radius[i]!;
    const uid = world.uid[i]!, every = this.avoidEvery, si = this.stepIndex;
    const fresh = this.avoidUid[i] !== uid || (si + i) % every === 0 || si - this.avoidStep[i]! >= every;
    if (fresh) {
      const acc = this.acc;
      acc[0] = 0; acc[1] = 0;
      people.queryAround(world, i, this.nb);
      avoidPeople(world, i, this.nb, agents.comfort, this.avoid, acc);
      const ai = this.avoidIn;
      ai[0] = lx; ai[1] = ly; ai[2] = world.velX[i]!; ai[3] = world.velY[i]!; ai[4] = dvx; ai[5] = dvy; ai[6] = r;
      avoidObstacles(this.obstacles, ai, this.obst, acc, this.obsScratch);
      this.avoidX[i] = acc[0]!; this.avoidY[i] = acc[1]!;
      this.avoidUid[i] = uid; this.avoidStep[i] = si;
      this.keepContacts(world, i);
    }
    dvx += this.avoidX[i]!; dvy += this.avoidY[i]!;
    const vmax = pref * this.maxFactor;
    let s2 = dvx * dvx + dvy * dvy;
    if (s2 > vmax * vmax) { const s = vmax / Math.sqrt(s2); dvx *= s; dvy *= s; }

    // Relax toward the desired velocity, then move.
    const k = dt / this.tau < 1 ? dt / this.tau : 1;
    let vx = world.velX[i]! + (dvx - world.velX[i]!) * k;
    let vy = world.velY[i]! + (dvy - world.velY[i]!) * k;
    s2 = vx * vx + vy * vy;
    if (s2 > vmax * vmax) { const s = vmax / Math.sqrt(s2); vx *= s; vy *= s; }
    world.velX[i] = vx; world.velY[i] = vy;
    world.posX[i] = world.posX[i]! + vx * dt;
    world.posY[i] = world.posY[i]! + vy * dt;

    // Hard constraints: people, then objects, then sidewalks and crossings.
    const nc = this.contactCount[i]!;
    if (nc >= 0) separateHard(world, i, this.contactIds, i * CONTACT_MAX, nc, this.otherMoves);
    else {
      // Too many people near for a contact list: this walker's own query, every step.
      if (!fresh) people.queryAround(world, i, this.nb);
      separateHard(world, i, this.nb.ids, 0, this.nb.count, this.otherMoves);
    }
    const px = world.posX[i]! - ox, py = world.posY[i]! - oy;
    const obs = this.obstacles;
    // The obstacle cell as cellInside computes it (cellM is 1 m, the division exact either way).
    const ccol = Math.floor((px - obs.minX) / obs.cellM), crow = Math.floor((py - obs.minY) / obs.cellM);
    if (obs.nearReachM - r - REACH_SLACK_M > 0 && ccol >= 0 && ccol < obs.cols && crow >= 0 && crow < obs.rows && this.clearCell[crow * obs.cols + ccol] === 1) {
      // Nothing to push out of and inside the walkable area (see clearCell): both checks are no-ops.
      lx = px; ly = py;
    } else {
      const pos = this.pos;
      pos[0] = px; pos[1] = py; pos[2] = r;
      pushOutOfObstacles(obs, pos, this.obsScratch);
      if (!this.walkable.containsAt(pos)) this.walkable.projectAt(pos);
      lx = pos[0]!; ly = pos[1]!;
    }
    world.posX[i] = lx + ox; world.posY[i] = ly + oy;

    // On a crossing: cars stop for it.
    if (nCross > 0 && ly < this.walkable.roadYMax + 0.3 && ly > this.walkable.roadYMin - 0.3) {
      const c = L.crossingAt(lx);
      if (c >= 0) crossingBusy[t * nCross + c] = 1;
    }

    // The body turns toward the walking direction: queued, done by turnQueued after every walker
    // has moved (nobody's steering reads another's body facing, so the result is the same).
    if (s2 > 0.04) {
      if (this.turnCount === this.turnSlots.length) { const b = new Int32Array(this.turnSlots.length * 2); b.set(this.turnSlots); this.turnSlots = b; }
      this.turnSlots[this.turnCount++] = i;
    }
    return WalkResult.walking;
  }

  /** reachedTarget for walker `i`'s current target (this.target), with the door's reach for the last point of a boarding walk. */
  private reached(agents: CrowdAgents, i: number, flags: number): boolean {
    const tg = this.target;
    tg[7] = agents.pathEnd[i] === PathEnd.board && agents.pathIdx[i]! === agents.pathLen[i]! - 1 ? DOOR_REACH_M : EXACT_REACH_M;
    return reachedTarget(tg, flags);
  }

  /**
   * currentTarget of walker `i` into this.target[0..3] (returns the point's flags), from the
   * per-slot cache while the path and the index into it are unchanged.
   */
  private targetOf(agents: CrowdAgents, i: number): number {
    const tg = this.target;
    const key = agents.pathVer[i]! * MAX_PATH_POINTS + agents.pathIdx[i]!;
    if (this.tgtKey[i] === key) {
      tg[0] = this.tgtX[i]!; tg[1] = this.tgtY[i]!; tg[2] = this.tgtUx[i]!; tg[3] = this.tgtUy[i]!;
      return this.tgtFlags[i]!;
    }
    const f = currentTarget(agents, i, tg);
    this.tgtKey[i] = key;
    this.tgtX[i] = tg[0]!; this.tgtY[i] = tg[1]!; this.tgtUx[i] = tg[2]!; this.tgtUy[i] = tg[3]!; this.tgtFlags[i] = f;
    return f;
  }

  /**
   * Keeps as the contact list of `i` the neighbours of its fresh query (this.nb, ascending) within
   * contactM of it now; -1 if more than CONTACT_MAX.
   */
  private keepContacts(world: World, i: number): void {
    const { posX, posY } = world;
    const x = posX[i]!, y = posY[i]!, m2 = this.contactM * this.contactM;
    const nb = this.nb, ids = this.contactIds, base = i * CONTACT_MAX;
    let n = 0;
    for (let k = 0; k < nb.count; k++) {
      const j = nb.ids[k]!;
      const dx = posX[j]! - x, dy = posY[j]! - y;
      if (dx * dx + dy * dy > m2) continue;
      if (n === CONTACT_MAX) { n = -1; break; }
      ids[base + n++] = j;
    }
    this.contactCount[i] = n;
  }

  /**
   * For checks: copies the contact list of walker `slot` (from its last avoidance update) into
   * `out`; false (out empty) when it had too many people near for a list and queries every step.
   */
  contactsOf(slot: number, out: NeighbourBuffer): boolean {
    out.clear();
    const n = slot < this.contactCount.length ? this.contactCount[slot]! : 0;
    for (let k = 0; k < n; k++) out.push(this.contactIds[slot * CONTACT_MAX + k]!);
    return n >= 0;
  }

  /**
   * Start of step `stepIndex` (ctx.stepIndex): no body turns queued; the per-slot arrays grown
   * to `capacity` slots (the world's).
   */
  beginStep(stepIndex: number, capacity: number): void {
    this.turnCount = 0;
    this.stepIndex = stepIndex;
    if (capacity > this.avoidX.length) {
      const cap = Math.max(capacity, this.avoidX.length * 2, 64);
      const f64 = (a: Float64Array) => { const b = new Float64Array(cap); b.set(a); return b; };
      const i32 = (a: Int32Array, fill: number) => { const b = new Int32Array(cap).fill(fill); b.set(a); return b; };
      this.avoidX = f64(this.avoidX); this.avoidY = f64(this.avoidY);
      this.avoidStep = i32(this.avoidStep, NEVER); this.avoidUid = i32(this.avoidUid, -1);
      this.contactCount = i32(this.contactCount, 0);
      this.tgtKey = i32(this.tgtKey, -1);
      this.tgtX = f64(this.tgtX); this.tgtY = f64(this.tgtY); this.tgtUx = f64(this.tgtUx); this.tgtUy = f64(this.tgtUy);
      const tf = new Uint8Array(cap); tf.set(this.tgtFlags); this.tgtFlags = tf;
      this.headX = f64(this.headX); this.headY = f64(this.headY); this.headYaw = f64(this.headYaw);
      const c = new Int32Array(cap * CONTACT_MAX); c.set(this.contactIds); this.contactIds = c;
    }
  }

  /**
   * Turns the body of every walker queued by `step` this step toward its velocity, at the bounded
   * turn rate, in the order they walked. The goal yaw is the velocity's direction, recomputed
   * only when it moved by more than HEADING_TOLERANCE (the kept yaw is within that of the true
   * one, whoever held the slot before). A loop of its own so that the deterministic datan2 is
   * inlined here (inside `step` V8 would box its numbers, an allocation per walker).
   */
  turnQueued(world: World): void {
    const tu = this.turn, slots = this.turnSlots;
    const hx = this.headX, hy = this.headY, hyaw = this.headYaw, tol2 = HEADING_TOLERANCE * HEADING_TOLERANCE;
    tu[1] = this.turnRate * this.dt;
    for (let k = 0; k < this.turnCount; k++) {
      const i = slots[k]!;
      const vx = world.velX[i]!, vy = world.velY[i]!, ux = hx[i]!, uy = hy[i]!;
      // Same side and sin(angle) = cross / |v| within the tolerance (squared, no root).
      const cross = ux * vy - uy * vx, v2 = vx * vx + vy * vy;
      if (ux * vx + uy * vy > 0 && cross * cross <= tol2 * v2) tu[0] = hyaw[i]!;
      else {
        const yaw = datan2(vy, vx), inv = 1 / Math.sqrt(v2);
        hx[i] = vx * inv; hy[i] = vy * inv; hyaw[i] = yaw;
        tu[0] = yaw;
      }
      // Already facing the goal exactly: turnToward would leave the yaw as it is.
      if (tu[0] !== world.bodyYaw[i]) turnToward(world, i, tu);
    }
    this.turnCount = 0;
  }
}

/**
 * Turns the body of `i` toward yaw io[0] (radians) by at most io[1] radians (numbers through `io`:
 * V8 boxes numbers passed to calls).
 */
export function turnToward(world: World, i: number, io: Float64Array): void {
  const goal = io[0]!, maxStep = io[1]!;
  const d = wrapAngle(goal - world.bodyYaw[i]!);
  world.bodyYaw[i] = wrapAngle(world.bodyYaw[i]! + (d > maxStep ? maxStep : d < -maxStep ? -maxStep : d));
}

/**
 * The clear cells of the obstacle grid (see PedestrianSteering.clearCell): no obstacle in the
 * near list and the cell, grown by CLEAR_PAD_M, inside one of the walkable rectangles.
 */
function clearCells(obs: StaticObstacles, walk: WalkableArea): Uint8Array {
  const out = new Uint8Array(obs.cols * obs.rows);
  for (let row = 0; row < obs.rows; row++) {
    const y0 = obs.minY + row * obs.cellM - CLEAR_PAD_M, y1 = obs.minY + (row + 1) * obs.cellM + CLEAR_PAD_M;
    for (let col = 0; col < obs.cols; col++) {
      const c = row * obs.cols + col;
      if (obs.nearStart[c + 1]! !== obs.nearStart[c]!) continue;
      const x0 = obs.minX + col * obs.cellM - CLEAR_PAD_M, x1 = obs.minX + (col + 1) * obs.cellM + CLEAR_PAD_M;
      for (let k = 0; k < walk.n; k++) {
        if (x0 >= walk.xMin[k]! && x1 <= walk.xMax[k]! && y0 >= walk.yMin[k]! && y1 <= walk.yMax[k]!) { out[c] = 1; break; }
      }
    }
  }
  return out;
}
