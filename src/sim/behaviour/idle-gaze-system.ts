import { ZONE_NAMES, type FallbackConfig, type SimConfig } from '../config/config-schema';
import type { PerceptionOffload } from './perception-offload';
import { copyGaze, type GazeEndCause, type GazeEvent, type GazeReason, type Situation } from '../events/gaze-event';
import { PerceivedSet, perceive, selectPotentialTargets, type PerceptionParams } from '../attention/potential-targets';
import { socialPerceptionParams } from '../perception/social-perception';
import { visualFieldParams } from '../perception/visual-field';
import { DecisionTable } from '../decision/decision-table';
import { chooseTarget, choiceWeights, emptyChoice, lookProbability } from '../decision/choose-target';
import { chooseFallback, fallbackDurations } from '../decision/fallback';
import { drawDuration, SkewedRng, type DurationDistribution } from '../decision/draw-duration';
import { StratifiedDraws, StratifiedRng } from '../decision/stratified-draws';
import { GazeMemory } from '../decision/memory';
import { choiceProfiles, drawProfile, profileIndex, type ChoiceProfile } from '../decision/profile';
import { DIRECTION_AREA, DIRECTION_ZONE, findInterrupter, interrupts } from '../decision/watchfulness';
import { dcos, DEG, datan2, dsin, dsincos } from '../math/det-math';
import { uniform, type Rng } from '../random/rng-streams';
import type { SimContext, SimSystem } from '../sim-context';
import { NeighbourBuffer } from '../spatial/neighbour-index';
import { ENTITY_KINDS, Gender, Kind } from '../world/entity-kind';
import { Flag, GAZE_MODE_NAMES, GazeMode, type World } from '../world/world';
import { DecisionLog } from './decision-log';
import type { GazeInspection } from './gaze-inspection';

// Local copies of the shared constants: hot loops read them without cross-module bindings
// (which tsx, used by the CLI, compiles to getters).
const FL = { ...Flag };
const GM = { ...GazeMode };
const PERSON = Kind.person;
/** Live and perceivable iff (flags & PERCEIVABLE_MASK) === Flag.active. */
const PERCEIVABLE_MASK = Flag.active | Flag.unperceivable;

/** Agent roles: a subject (events, exposure) or an ambient person (config.crowd.ambientGaze 'model': no events). */
const Role = { none: 0, subject: 1, ambient: 2 } as const;
/** Decision-table types per agent kept for exposure (the waiting table has 10, walking 5). */
const MAX_TYPES = 10;
/** Fewest ticks of a step worth handing to the perception offload. */
const MIN_OFFLOAD_JOBS = 8;
const NO_TYPE = 255;
/**
 * Key bases of the stratified decision draws: look by type [0, MAX_TYPES), entity duration by type,
 * fallback duration by GazeMode code (< 8), then the fallback's ground-on-decline draw and direction pick.
 */
const STRATA_DURATION = MAX_TYPES;
const STRATA_FALLBACK = 2 * MAX_TYPES;
const STRATA_DIRECTION = STRATA_FALLBACK + 8;
/** Key of the watchfulness interrupt draw (one key for every gaze). */
const STRATA_INTERRUPT = STRATA_DIRECTION + 2;
const STRATA_KEYS = STRATA_INTERRUPT + 1;

/** Key of an empty body-yaw memo slot (radians; far outside the wrapped range [-pi, pi]). */
const FACE_UNSET = 1e30;

/**
 * The paper's idle-gaze behaviours (Section 4) for every subject, and, with
 * config.crowd.ambientGaze 'model', for the other people too (without events).
 *
 * Per agent, at the situation's update frequency (config.waiting/walking.updateHz, staggered by a
 * per-agent phase): perceive (social + visual), gather the potential targets by attention-area
 * priority plus approaching entities, and, if no gaze is running, decide: pick one target by
 * choice probability (profile biases, memory excluded), look at it with its look probability and
 * a drawn duration, else fall back to a relative direction. During a gaze, watchfulness may cut it
 * for a newcomer, but never before the gaze's type minimum duration. Every step: a gaze whose
 * duration elapsed ends (at its planned end time) and the next gaze is decided at once, so that a
 * subject's gaze time has no gaps, from the last tick's perception (perception is updated at the
 * behaviour's frequency, as in CADIA Populus, paper footnote 4: the entities perceived then that
 * still exist, re-classified from their current positions); the gaze point is refreshed so that moving
 * targets are tracked. A target that leaves the perception range keeps being tracked until the
 * gaze's planned end (people keep looking at a passing car); a target that despawns leaves the
 * gaze on its last known point until the planned end. So every model gaze lasts within its type's
 * [min, max] unless the run ends or the subject leaves.
 *
 * Exposure (Table 1): per zone x type, the seconds a target of that type was the subject's single
 * "target of possible interest" (paper, Section 4: picked by choice probability, then looked at or
 * declined): the duration of the gaze that followed the pick, whether it was the look at the
 * target or the aversion (fallback) after a declined look. So Table 1's share of a cell is the
 * looked-at part of that time, the duration-weighted outcome of its Look Probability (the paper
 * calls Table 1's "%" an example of Look Probability). Counting every potential target instead
 * (about 12 at once at the bus stop) cannot reach the paper's shares: see data/README.md.
 *
 * Baselines: config.behaviour 'none' (no gaze at all) and 'random' (a uniformly random perceived
 * entity or a random direction, up included, for uniform(randomGaze.minS, maxS) seconds).
 *
 * Per-agent state lives in typed arrays indexed by slot and is re-initialised when the slot's uid
 * changes. Each slot's gaze record is reused gaze after gaze; events (only built while someone
 * listens) carry copies.
 */
export class IdleGazeSystem implements SimSystem {
  private situation: Situation;
  private behaviour: SimConfig['behaviour'] = 'model';
  private ambient = false;
  private perception!: PerceptionParams;
  private table!: DecisionTable;
  private fallback!: FallbackConfig;
  private distribution: DurationDistribution = 'uniform';
  private intervalS = 1;
  private profiles: ChoiceProfile[] = [];
  private memory = new GazeMemory(0);
  private memorySpanS = 10;
  private ownObjectsExempt = true;
  private watch!: SimConfig['watchfulness'];
  private random!: SimConfig['randomGaze'];
  private groundAheadM = 2.5;
  private levelM = 10;
  private sideCos = 0;
  private sideSin = 1;
  private otherSideM = 12;
  private otherSideAheadM = 4;
  private readonly farSideY: number | null;

  // Per-slot state.
  private cap = 0;
  private highSlot = 0;
  private sUid = new Int32Array(0);
  private role = new Uint8Array(0);
  private nextTick = new Float64Array(0);
  private profile = new Uint8Array(0);
  private open = new Uint8Array(0);
  private tgtSlot = new Int32Array(0);
  private tgtUid = new Int32Array(0);
  /** Simulated time (s) before which watchfulness may not cut the open gaze: start + its type's minimum duration. */
  private minEnd = new Float64Array(0);
  /** Decision-table type of the target picked for the open gaze (exposure), or NO_TYPE. */
  private expType = new Uint8Array(0);
  /** Random direction relative to the body: cos/sin of yaw, cos/sin of pitch. */
  private rndCy = new Float64Array(0);
  /**
   * Body yaw (radians) whose dcos and dsin are in faceCos and faceSin, per slot (FACE_UNSET, a finite value no body yaw takes: none; finite for the state scanner): the
   * gaze point is refreshed every step, and a walker's body yaw mostly stays the same from one
   * step to the next (the crowd leaves it untouched once it faces its goal), so the two
   * deterministic trig calls are skipped then; same values, since dcos and dsin are pure (zero's
   * sign included).
   */
  private faceYaw = new Float64Array(0);
  private faceCos = new Float64Array(0);
  private faceSin = new Float64Array(0);
  private rndSy = new Float64Array(0);
  private rndCp = new Float64Array(0);
  private rndSp = new Float64Array(0);
  private exposure = new Float64Array(0);
  private prevCount = new Int32Array(0);
  private prev: Int32Array[] = [];
  /** The open gaze of each slot (its pooled record), or null between gazes. */
  private gazes: (GazeEvent | null)[] = [];
  /** Per slot, the gaze record reused gaze after gaze (created at the slot's first gaze); see record(). */
  private pool: (GazeEvent | null)[] = [];
  private rngs: (Rng | null)[] = [];
  private readonly log = new DecisionLog();

  private nextGazeId = 1;
  /** Scratch for dsincos: cos, sin. */
  private readonly sincos = new Float64Array(2);
  private readonly neighbours = new NeighbourBuffer(256);
  /**
   * Another thread that perceives for part of each step's ticks (see PerceptionOffload), or null.
   * It takes the last `offloadShare` of the ticks due (in slot order): this thread reaches them
   * only after the others and the rest of every subject's step, by when they are done (0.8
   * measured best at 10,000 people). Below MIN_OFFLOAD_JOBS jobs a step perceives on its own
   * (handing over costs more than it saves).
   */
  offload: PerceptionOffload | null = null;
  offloadShare = 0.8;
  /** Per slot: this step's job at the offload (-1: none). */
  private jobOf = new Int32Array(0);
  private jobSlots = new Int32Array(64);
  /** Jobs started by beginStep for this step's update. */
  private jobs = 0;
  private readonly set = new PerceivedSet(64);
  private readonly choice = emptyChoice();
  /** Scratch for the uids an agent remembers (GazeMemory.liveUids), grown with the memory capacity. */
  private liveUids = new Int32Array(16);
  private readonly skewed = new SkewedRng();
  /**
   * The run's stratified decision draws (stream decisions:strata; keys: look by type at 0 +,
   * entity duration by type at STRATA_DURATION +, fallback duration by GazeMode at STRATA_FALLBACK +,
   * fallback direction at STRATA_DIRECTION +) and the two views the call sites pass; their `draws`
   * is null with sampling 'independent'.
   */
  private readonly strata: StratifiedDraws;
  private readonly lookRng = new StratifiedRng();
  private readonly durRng = new StratifiedRng();
  private readonly interruptRng = new StratifiedRng();

  constructor(ctx: SimContext) {
    this.situation = ctx.scene.situation;
    const fy = (ctx.scene as { farSideY?: unknown }).farSideY;
    this.farSideY = typeof fy === 'number' && Number.isFinite(fy) ? fy : null;
    this.strata = new StratifiedDraws(ctx.rng.stream('decisions:strata'), STRATA_KEYS);
    this.applyConfig(ctx.config);
  }

  /** Reads a new configuration live: precomputes cosines, tables and profiles once, not per pair. */
  onConfig(ctx: SimContext): void {
    const prevBehaviour = this.behaviour;
    const prevAmbient = this.ambient;
    const prevCapacity = this.memory.capacity;
    this.applyConfig(ctx.config);
    if (this.memory.capacity !== prevCapacity) this.memory.ensure(this.cap);
    const w = ctx.world;
    for (let s = 0; s < this.highSlot; s++) {
      if (this.sUid[s] === 0) continue;
      if (this.role[s] === Role.ambient && prevAmbient && !this.ambient) {
        this.release(ctx, s, 'run-end');
        if (w.uid[s] !== 0) this.rest(w, s);
      } else if (this.behaviour === 'none' && prevBehaviour !== 'none') {
        if (this.open[s] === 1) this.endGaze(ctx, s, 'run-end', ctx.time);
        this.rest(w, s);
      }
    }
  }

  private applyConfig(cfg: SimConfig): void {
    this.behaviour = cfg.behaviour;
    this.ambient = cfg.crowd.ambientGaze === 'model';
    this.perception = {
      social: socialPerceptionParams(cfg.perception),
      visual: visualFieldParams(cfg.perception.view),
      approachSpeedMps: cfg.perception.approachSpeedMps,
    };
    this.table = new DecisionTable(this.situation, cfg);
    const sit = this.situation === 'waiting' ? cfg.waiting : cfg.walking;
    this.fallback = sit.fallback;
    this.distribution = sit.durationDistribution;
    this.lookRng.draws = this.durRng.draws = this.interruptRng.draws = sit.sampling === 'stratified' ? this.strata : null;
    this.intervalS = 1 / sit.updateHz;
    this.profiles = choiceProfiles(cfg.profiles);
    if (cfg.memory.capacity !== this.memory.capacity) this.memory = new GazeMemory(cfg.memory.capacity);
    if (this.liveUids.length < cfg.memory.capacity) this.liveUids = new Int32Array(cfg.memory.capacity);
    this.memorySpanS = cfg.memory.spanS;
    this.ownObjectsExempt = cfg.memory.ownObjectsExempt;
    this.watch = cfg.watchfulness;
    this.random = cfg.randomGaze;
    const d = cfg.directions;
    this.groundAheadM = d.groundAheadM;
    this.levelM = d.levelDistanceM;
    this.sideCos = dcos(d.sideDeg * DEG);
    this.sideSin = dsin(d.sideDeg * DEG);
    this.otherSideM = d.otherSideM;
    this.otherSideAheadM = d.otherSideAheadM;
  }

  /** One simulation step for every subject (and ambient person), in ascending slot order. */
  update(ctx: SimContext): void {
    const w = ctx.world;
    this.ensure(w.capacity);
    const n = Math.max(w.count, this.highSlot);
    const jobs = this.jobs;
    this.jobs = 0;
    for (let s = 0; s < n; s++) {
      const f = w.flags[s]!;
      const live = (f & FL.active) !== 0 && ((f & FL.subject) !== 0 || (this.ambient && (f & FL.person) !== 0));
      if (this.sUid[s] !== 0 && (this.sUid[s] !== w.uid[s] || !live)) this.release(ctx, s, 'subject-left');
      if (!live) continue;
      if (this.sUid[s] === 0) this.initAgent(ctx, s);
      this.stepAgent(ctx, s);
    }
    this.highSlot = w.count;
    if (jobs > 0) {
      for (let j = 0; j < jobs; j++) this.jobOf[this.jobSlots[j]!] = -1;
      this.offload!.finish();
    }
  }

  /**
   * Before the neighbour index is rebuilt (the world is final for this step once the crowd has
   * moved): hands the offload, if any, the perception of the last offloadShare of the ticks due
   * this step (subjects already tracked, same uid, whose tick falls now), so that the other thread
   * rebuilds its own index while this one rebuilds ctx.index. Nothing without an offload.
   */
  beginStep(ctx: SimContext): void {
    this.jobs = 0;
    if (this.offload === null) return;
    this.ensure(ctx.world.capacity);
    this.jobs = this.startJobs(ctx, Math.max(ctx.world.count, this.highSlot));
  }

  /** Whether slot `s` holds an agent already tracked (same uid, live) whose tick falls at this step (as stepAgent tests it). */
  private tickDue(ctx: SimContext, s: number): boolean {
    return this.sUid[s] !== 0 && this.sUid[s] === ctx.world.uid[s] && (ctx.world.flags[s]! & FL.active) !== 0 && ctx.time >= this.nextTick[s]! - 1e-9;
  }

  /** startJobs for beginStep: returns the number of jobs started. */
  private startJobs(ctx: SimContext, n: number): number {
    const w = ctx.world;
    // One pass collects every due slot (ascending); the last k of them become the jobs.
    if (this.jobSlots.length < n) this.jobSlots = new Int32Array(Math.max(n, 2 * this.jobSlots.length));
    const slots = this.jobSlots;
    let due = 0;
    for (let s = 0; s < n; s++) if (this.tickDue(ctx, s)) slots[due++] = s;
    const k = Math.floor(due * this.offloadShare);
    if (k < MIN_OFFLOAD_JOBS) return 0;
    slots.copyWithin(0, due - k, due);
    if (!this.offload!.start(w, this.perception, slots, k)) return 0;
    for (let q = 0; q < k; q++) this.jobOf[this.jobSlots[q]!] = q;
    return k;
  }

  /** Ends every open gaze (endCause run-end) and emits every subject's exposure. */
  finish(ctx: SimContext): void {
    for (let s = 0; s < this.highSlot; s++) {
      if (this.sUid[s] === 0) continue;
      if (this.open[s] === 1) this.endGaze(ctx, s, 'run-end', ctx.time);
      if (this.role[s] === Role.subject) this.emitExposure(ctx, s);
    }
  }

  // ---------------------------------------------------------------- per-agent lifecycle

  private ensure(n: number): void {
    if (n <= this.cap) return;
    const c = Math.max(n, this.cap * 2);
    const f = (a: Float64Array, k = 1) => { const b = new Float64Array(c * k); b.set(a); return b; };
    const i = (a: Int32Array) => { const b = new Int32Array(c); b.set(a); return b; };
    const u = (a: Uint8Array) => { const b = new Uint8Array(c); b.set(a); return b; };
    this.sUid = i(this.sUid);
    this.role = u(this.role);
    this.nextTick = f(this.nextTick);
    this.profile = u(this.profile);
    this.open = u(this.open);
    this.tgtSlot = i(this.tgtSlot);
    this.tgtUid = i(this.tgtUid);
    this.minEnd = f(this.minEnd);
    this.expType = u(this.expType);
    this.rndCy = f(this.rndCy);
    this.faceYaw = f(this.faceYaw);
    this.faceYaw.fill(FACE_UNSET, this.cap, c);
    this.faceCos = f(this.faceCos);
    this.faceSin = f(this.faceSin);
    this.rndSy = f(this.rndSy);
    this.rndCp = f(this.rndCp);
    this.rndSp = f(this.rndSp);
    this.exposure = f(this.exposure, MAX_TYPES);
    this.prevCount = i(this.prevCount);
    this.jobOf = i(this.jobOf);
    this.jobOf.fill(-1, this.cap, c);
    for (let k = this.cap; k < c; k++) {
      this.prev.push(new Int32Array(32));
      this.gazes.push(null);
      this.pool.push(null);
      this.rngs.push(null);
    }
    this.memory.ensure(c);
    this.log.ensure(c);
    this.cap = c;
  }

  private initAgent(ctx: SimContext, s: number): void {
    const w = ctx.world;
    const uid = w.uid[s]!;
    this.sUid[s] = uid;
    this.role[s] = w.has(s, FL.subject) ? Role.subject : Role.ambient;
    // Streams are created once per agent and kept (rng-streams.ts).
    const prof = ctx.rng.stream(`agent:${ctx.world.streamKey[s]}:profile`);
    const p = drawProfile(prof, ctx.config.profiles, ctx.world.streamKey[s], ctx.rng);
    this.profile[s] = profileIndex(p.extrovert, p.shortGlancer);
    // Stagger the ticks: the first one falls at a per-agent phase within one interval.
    this.nextTick[s] = ctx.time + prof.next() * this.intervalS;
    this.rngs[s] = ctx.rng.stream(`agent:${ctx.world.streamKey[s]}:decide`);
    this.open[s] = 0;
    this.gazes[s] = null;
    this.tgtSlot[s] = -1;
    this.tgtUid[s] = 0;
    this.prevCount[s] = 0;
    this.exposure.fill(0, s * MAX_TYPES, (s + 1) * MAX_TYPES);
    this.memory.clear(s);
    this.log.clear(s);
    this.rest(w, s);
  }

  /** The agent in slot `s` left (or stopped being tracked): end its gaze, emit its exposure, forget it. */
  private release(ctx: SimContext, s: number, cause: GazeEndCause): void {
    if (this.open[s] === 1) this.endGaze(ctx, s, cause, ctx.time);
    if (this.role[s] === Role.subject) this.emitExposure(ctx, s);
    this.sUid[s] = 0;
    this.role[s] = Role.none;
    this.rngs[s] = null;
  }

  /** No gaze: mode none, looking level straight ahead. */
  private rest(w: World, s: number): void {
    w.gazeMode[s] = GM.none;
    w.gazeTarget[s] = -1;
    this.refreshPoint(w, s);
  }

  private stepAgent(ctx: SimContext, s: number): void {
    const w = ctx.world;
    let ended = false;
    if (this.behaviour === 'none') {
      w.gazeMode[s] = GM.none;
      w.gazeTarget[s] = -1;
    } else {
      // A gaze whose planned duration has elapsed ends at its planned end time.
      if (this.open[s] === 1 && ctx.time >= w.gazeEnd[s]!) {
        this.endGaze(ctx, s, 'elapsed', w.gazeEnd[s]!);
        ended = true;
      }
      if (w.gazeMode[s] === GM.entity && this.tgtSlot[s]! >= 0 && !this.targetAlive(w, s)) {
        if (this.open[s] === 1 && this.behaviour === 'model') {
          // The target despawned: the gaze stays on its last known point until its planned end.
          this.tgtSlot[s] = -1;
          w.gazeTarget[s] = -1;
        } else {
          // Baseline 'random' (or no open gaze): a vanished target is lost.
          if (this.open[s] === 1) {
            this.endGaze(ctx, s, 'lost', ctx.time);
            ended = true;
          }
          this.rest(w, s);
        }
      } else if (this.behaviour === 'random' && w.gazeMode[s] === GM.entity && !this.targetInRange(w, s)) {
        if (this.open[s] === 1) {
          this.endGaze(ctx, s, 'lost', ctx.time);
          ended = true;
        }
        this.rest(w, s);
      }
    }
    if (ctx.time >= this.nextTick[s]! - 1e-9) {
      let next = this.nextTick[s]! + this.intervalS;
      if (next <= ctx.time) next = ctx.time + this.intervalS;
      this.nextTick[s] = next;
      this.tick(ctx, s);
    } else if (ended) {
      // The next gaze follows at once (no gap in the subject's gaze time), decided on the last
      // tick's perception: the behaviour updates its perception at its own frequency (paper,
      // Section 4 and its footnote 4), so no new query here; see perceiveLast.
      this.perceiveLast(ctx, s, this.set, this.neighbours);
      this.decide(ctx, s);
    }
    this.refreshPoint(w, s);
  }

  /** Whether the tracked target still exists (same uid in its slot). */
  private targetAlive(w: World, s: number): boolean {
    const t = this.tgtSlot[s]!;
    return t >= 0 && w.isActive(t) && w.uid[t] === this.tgtUid[s];
  }

  /** Whether the tracked target still exists and is within the perception range (random baseline). */
  private targetInRange(w: World, s: number): boolean {
    const t = this.tgtSlot[s]!;
    if (t < 0 || !w.isActive(t) || w.uid[t] !== this.tgtUid[s]) return false;
    const dx = w.posX[t]! - w.posX[s]!;
    const dy = w.posY[t]! - w.posY[s]!;
    const r = this.perception.social.rangeM;
    return w.owner[t] === s || dx * dx + dy * dy <= r * r;
  }

  // ---------------------------------------------------------------- one behaviour tick

  /** Perceives and fills the shared PerceivedSet for agent `s` (types and eligibility included). No random draw. */
  private perceiveInto(ctx: SimContext, s: number, set: PerceivedSet, buf: NeighbourBuffer): void {
    const w = ctx.world;
    ctx.index.query(w, w.posX[s]!, w.posY[s]!, this.perception.social.rangeM, s, buf);
    perceive(w, s, buf, this.perception, set);
    this.classify(ctx, s, set);
  }

  /**
   * The perception of the last tick, brought up to date without a new neighbour query: the
   * entities perceived at that tick (`prev`, ascending slots) that still exist (same uid, live,
   * perceivable) are classified again from their current positions and the subject's current
   * facing (zone, area, view, distance, closing speed), so entities that left the range drop
   * out; entities that came into view since then are seen from the next tick on. No random draw.
   */
  private perceiveLast(ctx: SimContext, s: number, set: PerceivedSet, buf: NeighbourBuffer): void {
    const w = ctx.world;
    const flags = w.flags;
    const uid = w.uid;
    const prev = this.prev[s]!;
    const n = this.prevCount[s]!;
    buf.clear();
    for (let j = 0; j < n; j++) {
      const e = prev[2 * j]!;
      if (e < w.count && uid[e] === prev[2 * j + 1] && (flags[e]! & PERCEIVABLE_MASK) === FL.active) buf.push(e);
    }
    perceive(w, s, buf, this.perception, set);
    this.classify(ctx, s, set);
  }

  /**
   * The potential targets of the perceived set, the decision-table type of every entry, and which
   * potential targets are eligible (not remembered, own objects exempt if so configured).
   */
  private classify(ctx: SimContext, s: number, set: PerceivedSet): void {
    const w = ctx.world;
    selectPotentialTargets(set, this.perception.approachSpeedMps);
    const g = w.gender[s]!;
    const table = this.table;
    const waiting = table.waiting;
    const kindType = table.walkingTypeOfKind;
    const gender = w.gender;
    const owner = w.owner;
    const exempt = this.ownObjectsExempt;
    // The uids remembered now (a few): each potential target is compared with them only.
    const live = this.liveUids;
    const nLive = this.memory.liveUids(s, ctx.time, live);
    const slot = set.slot;
    const kind = set.kind;
    const zone = set.zone;
    const uid = set.uid;
    const type = set.type;
    const potential = set.potential;
    const eligible = set.eligible;
    for (let i = 0; i < set.count; i++) {
      const e = slot[i]!;
      const k = kind[i]!;
      // DecisionTable.typeOf, written out: waiting zone x person; walking by kind, people by gender.
      type[i] = waiting ? zone[i]! * 2 + (k === PERSON ? 1 : 0) : k === PERSON ? (gender[e] === g ? 0 : 1) : kindType[k]!;
      // Only potential targets can be eligible, so only they are looked up in memory.
      if (potential[i] !== 1) continue;
      let remembered = false;
      if (nLive > 0 && !(exempt && owner[e] === s)) {
        const u = uid[i]!;
        for (let j = 0; j < nLive; j++) {
          if (live[j] === u) {
            remembered = true;
            break;
          }
        }
      }
      eligible[i] = remembered ? 0 : 1;
    }
  }

  /**
   * One behaviour tick: a fresh perception, watchfulness during a gaze, a decision without one,
   * and the perceived entities kept for the next tick. The classification (potential targets,
   * types, memory) is only computed when something reads it: during a gaze that watchfulness may
   * not cut yet (its type minimum not reached, or watchfulness off), the tick only keeps what it
   * perceived.
   */
  private tick(ctx: SimContext, s: number): void {
    if (this.behaviour === 'model' && this.open[s] === 1 && this.perceptionUnread(ctx, s)) return;
    const set = this.set;
    const w = ctx.world;
    const job = this.jobOf[s]!;
    if (job < 0 || !this.offload!.take(job, set)) {
      ctx.index.query(w, w.posX[s]!, w.posY[s]!, this.perception.social.rangeM, s, this.neighbours);
      perceive(w, s, this.neighbours, this.perception, set);
    }
    let classified = false;
    if (this.behaviour === 'model' && this.open[s] === 1) {
      if (this.watchMayCut(ctx, s)) {
        this.classify(ctx, s, set);
        classified = true;
        this.watchTick(ctx, s);
      }
    } else if (this.behaviour === 'random' && this.open[s] === 1 && w.gazeMode[s] === GM.entity && set.indexOf(this.tgtSlot[s]!, this.tgtUid[s]!) < 0) {
      this.endGaze(ctx, s, 'lost', ctx.time);
    }
    if (this.open[s] === 0) {
      if (!classified) this.classify(ctx, s, set);
      this.decide(ctx, s);
    }
    this.storePerceived(s);
  }

  /**
   * Whether nothing would ever read this tick's perception, so that the tick can skip it: the open
   * gaze of `s` outlasts the next tick (no gaze end between the two decides from it), and
   * watchfulness can cut the gaze neither now nor at the next tick (whose newcomers are those
   * missing from this tick's perception). The next tick then perceives afresh and keeps its own,
   * and the run is the same to the bit, with less work: such a tick takes no random draw and
   * changes no state. Margins of one step: a tick or a gaze end happens at the first step at or
   * after its time. (A live configuration change that turns watchfulness on or shortens a
   * minimum right after a skipped tick finds newcomers against the tick before it.)
   */
  private perceptionUnread(ctx: SimContext, s: number): boolean {
    const after = this.nextTick[s]! + ctx.dt;
    if (!(ctx.world.gazeEnd[s]! >= after)) return false;
    const wc = this.watch;
    if (!(wc.enabled && (wc.higherArea || wc.closerZone))) return true;
    return this.minEnd[s]! - 1e-9 > after;
  }

  /** Whether watchfulness may cut the open gaze of `s` now (enabled, some criterion on, past the type minimum). */
  private watchMayCut(ctx: SimContext, s: number): boolean {
    const wc = this.watch;
    return wc.enabled && (wc.higherArea || wc.closerZone) && !(ctx.time < this.minEnd[s]! - 1e-9);
  }

  /** A new gaze from the current PerceivedSet, by the configured behaviour (nothing for 'none'). */
  private decide(ctx: SimContext, s: number): void {
    if (this.behaviour === 'model') this.decideModel(ctx, s);
    else if (this.behaviour === 'random') this.decideRandom(ctx, s);
  }

  /**
   * During a gaze: a newcomer may interrupt (watchfulness), never before the gaze's type minimum
   * duration. A target no longer perceived (out of range or despawned) keeps its gaze; it then
   * counts as a direction gaze (any newcomer is of higher priority).
   */
  private watchTick(ctx: SimContext, s: number): void {
    const w = ctx.world;
    const set = this.set;
    let area = DIRECTION_AREA;
    let zone = DIRECTION_ZONE;
    if (w.gazeMode[s] === GM.entity) {
      const i = this.tgtSlot[s]! >= 0 ? set.indexOf(this.tgtSlot[s]!, this.tgtUid[s]!) : -1;
      if (i >= 0) {
        area = set.area[i]!;
        zone = set.zone[i]!;
      }
    }
    if (!this.watch.enabled || ctx.time < this.minEnd[s]! - 1e-9) return;
    const k = findInterrupter(set, this.prev[s]!, this.prevCount[s]!, area, zone, this.watch);
    if (k < 0) return;
    this.interruptRng.shadow = this.rngs[s]!;
    this.interruptRng.key = STRATA_INTERRUPT;
    if (!interrupts(this.interruptRng, ctx.time - w.gazeStart[s]!, this.watch)) return;
    this.endGaze(ctx, s, 'interrupted', ctx.time);
    this.decideModel(ctx, s, k);
  }

  /** Keeps this tick's perceived entities as (slot, uid) pairs, ascending slot, for the next tick's watchfulness. */
  private storePerceived(s: number): void {
    const set = this.set;
    let buf = this.prev[s]!;
    if (buf.length < 2 * set.count) {
      buf = new Int32Array(Math.max(2 * set.count, 2 * buf.length));
      this.prev[s] = buf;
    }
    for (let i = 0; i < set.count; i++) {
      buf[2 * i] = set.slot[i]!;
      buf[2 * i + 1] = set.uid[i]!;
    }
    this.prevCount[s] = set.count;
  }

  /**
   * The paper's decision step; with `interrupt` >= 0, the look at the newcomer that interrupted the
   * last gaze instead of a choice (its look probability still applies, so that, for example, people
   * in the intimate zone stay avoided; a declined look averts to a fallback direction).
   */
  private decideModel(ctx: SimContext, s: number, interrupt = -1): void {
    const set = this.set;
    const rng = this.rngs[s]!;
    const prof = this.profiles[this.profile[s]!]!;
    if (interrupt >= 0) {
      const lookP = lookProbability(set, interrupt, this.table, prof);
      this.lookRng.shadow = rng;
      this.lookRng.key = set.type[interrupt]!;
      if (this.lookRng.next() < lookP) {
        this.log.push(s, ctx.time, set.uid[interrupt]!, set.type[interrupt]!, 0, lookP, false, true, GM.entity, set.potentialCount);
        this.startEntityGaze(ctx, s, interrupt, 'interrupted', null, lookP, prof);
      } else {
        const mode = chooseFallback(rng, this.fallback, true, this.lookRng, STRATA_DIRECTION);
        this.log.push(s, ctx.time, set.uid[interrupt]!, set.type[interrupt]!, 0, lookP, true, true, mode, set.potentialCount);
        this.startFallback(ctx, s, mode, prof);
      }
      this.expType[s] = set.type[interrupt]!;
      return;
    }
    const c = chooseTarget(set, this.table, prof, rng, this.choice, this.lookRng);
    if (c.index >= 0 && c.looked) {
      this.log.push(s, ctx.time, set.uid[c.index]!, set.type[c.index]!, c.choiceP, c.lookP, false, false, GM.entity, set.potentialCount);
      this.startEntityGaze(ctx, s, c.index, 'choice', c.choiceP, c.lookP, prof);
      this.expType[s] = set.type[c.index]!;
      return;
    }
    const mode = chooseFallback(rng, this.fallback, c.index >= 0, this.lookRng, STRATA_DIRECTION);
    if (c.index >= 0) this.log.push(s, ctx.time, set.uid[c.index]!, set.type[c.index]!, c.choiceP, c.lookP, true, false, mode, set.potentialCount);
    else this.log.push(s, ctx.time, 0, NO_TYPE, 0, 0, false, false, mode, set.potentialCount);
    this.startFallback(ctx, s, mode, prof);
    this.expType[s] = c.index >= 0 ? set.type[c.index]! : NO_TYPE;
  }

  /** A fallback gaze in direction `mode` with a duration drawn from its range. */
  private startFallback(ctx: SimContext, s: number, mode: number, prof: ChoiceProfile): void {
    const r = fallbackDurations(this.fallback, mode);
    this.durRng.shadow = this.rngs[s]!;
    this.durRng.key = STRATA_FALLBACK + mode;
    const dur = drawDuration(this.durRng, r.minS, r.maxS, r.avgS, this.distribution, prof.durationSkew, this.skewed);
    this.startDirectionGaze(ctx, s, mode, dur, 'fallback');
    this.minEnd[s] = ctx.time + r.minS;
  }

  /** The random baseline: a uniformly random perceived entity (entityShare) or a random direction, up included. */
  private decideRandom(ctx: SimContext, s: number): void {
    const set = this.set;
    const rng = this.rngs[s]!;
    const r = this.random;
    if (set.count > 0 && rng.next() < r.entityShare) {
      const i = Math.min(set.count - 1, Math.floor(rng.next() * set.count));
      const dur = uniform(rng, r.minS, r.maxS);
      this.log.push(s, ctx.time, set.uid[i]!, set.type[i]!, 1 / set.count, 1, false, false, GM.entity, set.count);
      this.beginEntity(ctx, s, i, dur, 'choice', 1 / set.count, 1);
      this.expType[s] = set.type[i]!;
      return;
    }
    const yaw = uniform(rng, -r.yawRangeDeg, r.yawRangeDeg) * DEG;
    const pitch = uniform(rng, -r.downDeg, r.upDeg) * DEG;
    this.rndCy[s] = dcos(yaw);
    this.rndSy[s] = dsin(yaw);
    this.rndCp[s] = dcos(pitch);
    this.rndSp[s] = dsin(pitch);
    const dur = uniform(rng, r.minS, r.maxS);
    this.log.push(s, ctx.time, 0, NO_TYPE, 0, 0, false, false, GM.random, set.count);
    this.startDirectionGaze(ctx, s, GM.random, dur, 'fallback');
  }

  private startEntityGaze(ctx: SimContext, s: number, i: number, reason: GazeReason, choiceP: number | null, lookP: number | null, prof: ChoiceProfile): void {
    const t = this.set.type[i]!;
    const tb = this.table;
    this.durRng.shadow = this.rngs[s]!;
    this.durRng.key = STRATA_DURATION + t;
    const dur = drawDuration(this.durRng, tb.minS[t]!, tb.maxS[t]!, tb.avgS[t]!, this.distribution, prof.durationSkew, this.skewed);
    this.beginEntity(ctx, s, i, dur, reason, choiceP, lookP);
    this.minEnd[s] = ctx.time + tb.minS[t]!;
  }

  private beginEntity(ctx: SimContext, s: number, i: number, durS: number, reason: GazeReason, choiceP: number | null, lookP: number | null): void {
    const w = ctx.world;
    const set = this.set;
    const e = set.slot[i]!;
    set.fetchGeometry(i);
    w.gazeMode[s] = GM.entity;
    w.gazeTarget[s] = e;
    this.tgtSlot[s] = e;
    this.tgtUid[s] = set.uid[i]!;
    const sc = this.sincos;
    dsincos(w.bodyYaw[s]!, sc, 0);
    const fx = sc[0]!;
    const fy = sc[1]!;
    const dx = set.dx[i]!;
    const dy = set.dy[i]!;
    // Bearing from the body facing, positive to the left (counter-clockwise).
    const bearingDeg = set.distM[i]! > 0 ? datan2(fx * dy - fy * dx, fx * dx + fy * dy) / DEG : 0;
    const g = this.record(s);
    g.direction = 'entity';
    g.targetId = set.uid[i]!;
    g.targetKind = ENTITY_KINDS[set.kind[i]!] ?? null;
    g.targetType = this.table.names[set.type[i]!]!;
    g.zone = ZONE_NAMES[set.zone[i]!] ?? null;
    g.area = set.area[i] as 1 | 2 | 3;
    g.distanceM = set.distM[i]!;
    g.bearingDeg = bearingDeg;
    g.farSide = w.has(e, FL.farSide);
    g.reason = reason;
    g.choiceP = choiceP;
    g.lookP = lookP;
    const tp = g.targetPoint;
    tp[0] = w.posX[e]!;
    tp[1] = w.posY[e]!;
    tp[2] = w.lookH[e]!;
    this.begin(ctx, s, durS, g);
  }

  private startDirectionGaze(ctx: SimContext, s: number, mode: number, durS: number, reason: GazeReason): void {
    const w = ctx.world;
    w.gazeMode[s] = mode;
    w.gazeTarget[s] = -1;
    this.tgtSlot[s] = -1;
    this.tgtUid[s] = 0;
    this.refreshPoint(w, s);
    const name = GAZE_MODE_NAMES[mode]!;
    const g = this.record(s);
    g.direction = name;
    g.targetId = null;
    g.targetKind = null;
    g.targetType = name;
    g.zone = null;
    g.area = null;
    g.distanceM = null;
    g.bearingDeg = null;
    g.farSide = mode === GM.otherSide;
    g.reason = reason;
    g.choiceP = null;
    g.lookP = null;
    const tp = g.targetPoint;
    tp[0] = w.gazePointX[s]!;
    tp[1] = w.gazePointY[s]!;
    tp[2] = w.gazePointH[s]!;
    this.begin(ctx, s, durS, g);
  }

  /**
   * The gaze record of slot `s`, reused gaze after gaze so that a gaze allocates nothing: it never
   * leaves the system (events and inspection get copies). Created with every field in GazeEvent's
   * order, so that all records share one shape.
   */
  private record(s: number): GazeEvent {
    let g = this.pool[s]!;
    if (g === null) {
      g = {
        id: 0, agent: 0, situation: this.situation, start: 0, end: 0, plannedS: 0,
        direction: 'ahead', targetId: null, targetKind: null, targetType: '', zone: null, area: null,
        distanceM: null, bearingDeg: null, farSide: false, reason: 'choice', choiceP: null, lookP: null,
        targetPoint: [0, 0, 0], endCause: null, candidates: 0,
      };
      this.pool[s] = g;
    }
    return g;
  }

  /** Opens the gaze `g` (the slot's record, its target fields filled) for `durS` seconds from now. */
  private begin(ctx: SimContext, s: number, durS: number, g: GazeEvent): void {
    const w = ctx.world;
    const subject = this.role[s] === Role.subject;
    g.id = subject ? this.nextGazeId++ : 0;
    g.agent = w.uid[s]!;
    g.situation = this.situation;
    g.start = ctx.time;
    g.end = ctx.time + durS;
    g.plannedS = durS;
    g.endCause = null;
    g.candidates = this.set.potentialCount;
    w.gazeStart[s] = g.start;
    w.gazeEnd[s] = g.end;
    this.minEnd[s] = g.start;
    this.expType[s] = NO_TYPE;
    this.open[s] = 1;
    this.gazes[s] = g;
    if (subject && ctx.events.size > 0) ctx.events.emit({ type: 'gaze-start', gaze: copyGaze(g) });
  }

  /** Ends the open gaze of `s` at `endS` with `cause`; a looked-at entity is remembered for the memory span. */
  private endGaze(ctx: SimContext, s: number, cause: GazeEndCause, endS: number): void {
    const g = this.gazes[s];
    this.open[s] = 0;
    this.gazes[s] = null;
    ctx.world.gazeEnd[s] = endS;
    if (g === null || g === undefined) return;
    g.end = endS;
    g.endCause = cause;
    if (g.targetId !== null) this.memory.remember(s, g.targetId, endS + this.memorySpanS * this.profiles[this.profile[s]!]!.memoryScale);
    const t = this.expType[s]!;
    const subject = this.role[s] === Role.subject && ctx.events.size > 0;
    if (t !== NO_TYPE && this.sUid[s] !== 0) {
      this.exposure[s * MAX_TYPES + t]! += endS - g.start;
      if (subject) ctx.events.emit({ type: 'presence', agent: this.sUid[s]!, key: this.table.names[t]!, start: g.start, end: endS });
    }
    this.expType[s] = NO_TYPE;
    if (subject) ctx.events.emit({ type: 'gaze-end', gaze: copyGaze(g) });
  }

  private emitExposure(ctx: SimContext, s: number): void {
    if (ctx.events.size === 0) return;
    const exposureS: Record<string, number> = {};
    const names = this.table.names;
    for (let t = 0; t < names.length; t++) exposureS[names[t]!] = this.exposure[s * MAX_TYPES + t]!;
    ctx.events.emit({ type: 'exposure', agent: this.sUid[s]!, time: ctx.time, exposureS });
  }

  // ---------------------------------------------------------------- gaze point

  /**
   * The world point the gaze aims at (metres), refreshed every step so that moving targets and a
   * moving subject are tracked: an entity's position at its look height; the ground a few metres
   * ahead; ahead/left/right level at eye height; the other side at the scene's farSideY (or
   * otherSideM to the subject's left when the scene has none); a random direction at levelM.
   */
  private refreshPoint(w: World, s: number): void {
    const mode = w.gazeMode[s]!;
    const x = w.posX[s]!;
    const y = w.posY[s]!;
    const eyeH = w.lookH[s]!;
    if (mode === GM.entity) {
      const t = w.gazeTarget[s]!;
      if (t >= 0) {
        w.gazePointX[s] = w.posX[t]!;
        w.gazePointY[s] = w.posY[t]!;
        w.gazePointH[s] = w.lookH[t]!;
        return;
      }
      // The target despawned during the gaze: keep its last known point until the gaze ends.
      if (this.open[s] === 1) return;
    }
    const body = w.bodyYaw[s]!;
    const cached = this.faceYaw[s]!;
    // Equal yaws, and for zero the same sign (dsin(-0) is -0), give the cached values.
    if (body !== cached || (body === 0 && 1 / body !== 1 / cached)) {
      this.faceYaw[s] = body;
      const sc = this.sincos;
      dsincos(body, sc, 0);
      this.faceCos[s] = sc[0]!;
      this.faceSin[s] = sc[1]!;
    }
    const fx = this.faceCos[s]!;
    const fy = this.faceSin[s]!;
    let px = x + this.levelM * fx;
    let py = y + this.levelM * fy;
    let ph = eyeH;
    if (mode === GM.ground) {
      px = x + this.groundAheadM * fx;
      py = y + this.groundAheadM * fy;
      ph = 0;
    } else if (mode === GM.left || mode === GM.right) {
      const sn = mode === GM.left ? this.sideSin : -this.sideSin;
      px = x + this.levelM * (fx * this.sideCos - fy * sn);
      py = y + this.levelM * (fy * this.sideCos + fx * sn);
    } else if (mode === GM.otherSide) {
      px = x + this.otherSideAheadM * fx;
      py = this.farSideY ?? y + this.otherSideAheadM * fy + this.otherSideM * fx;
      if (this.farSideY === null) px -= this.otherSideM * fy;
    } else if (mode === GM.random) {
      const cy = this.rndCy[s]!;
      const sy = this.rndSy[s]!;
      const hl = this.levelM * this.rndCp[s]!;
      px = x + hl * (fx * cy - fy * sy);
      py = y + hl * (fy * cy + fx * sy);
      ph = eyeH + this.levelM * this.rndSp[s]!;
    }
    w.gazePointX[s] = px;
    w.gazePointY[s] = py;
    w.gazePointH[s] = ph;
  }

  // ---------------------------------------------------------------- inspection

  /**
   * Plain data about the agent in `slot` for the browser inspector: its profile, current gaze with
   * remaining time, the potential targets recomputed now (no random draw is consumed, no state
   * changes), its memory and its last decisions. Null if the slot holds no tracked agent.
   */
  inspect(ctx: SimContext, slot: number): GazeInspection | null {
    const w = ctx.world;
    if (slot < 0 || slot >= this.cap || this.sUid[slot] === 0 || w.uid[slot] !== this.sUid[slot]) return null;
    const pi = this.profile[slot]!;
    const prof = this.profiles[pi]!;
    const set = new PerceivedSet(16);
    this.perceiveInto(ctx, slot, set, new NeighbourBuffer(64));
    const total = choiceWeights(set, this.table, prof);
    const targets: GazeInspection['targets'] = [];
    for (let i = 0; i < set.count; i++) {
      targets.push({
        uid: set.uid[i]!,
        kind: ENTITY_KINDS[set.kind[i]!]!,
        type: this.table.names[set.type[i]!]!,
        zone: ZONE_NAMES[set.zone[i]!]!,
        area: set.area[i] as 1 | 2 | 3,
        distanceM: set.distM[i]!,
        closingMps: set.closingMps[i]!,
        approaching: set.approaching[i] === 1,
        potential: set.potential[i] === 1,
        remembered: set.potential[i] === 1 && set.eligible[i] === 0,
        choiceP: total > 0 ? set.weight[i]! / total : 0,
        lookP: lookProbability(set, i, this.table, prof),
      });
    }
    const decisions: GazeInspection['decisions'] = [];
    const lg = this.log;
    for (let j = 0; j < lg.size[slot]!; j++) {
      const k = lg.indexOf(slot, j);
      const t = lg.type[k]!;
      decisions.push({
        time: lg.time[k]!,
        targetId: lg.targetUid[k]! === 0 ? null : lg.targetUid[k]!,
        targetType: t === NO_TYPE ? null : this.table.names[t]!,
        choiceP: t === NO_TYPE ? null : lg.choiceP[k]!,
        lookP: t === NO_TYPE ? null : lg.lookP[k]!,
        declined: lg.declined[k] === 1,
        interrupted: lg.interrupted[k] === 1,
        result: GAZE_MODE_NAMES[lg.mode[k]!]!,
        candidates: lg.candidates[k]!,
      });
    }
    const g = this.gazes[slot];
    const gender = w.gender[slot] === Gender.female ? 'female' : w.gender[slot] === Gender.male ? 'male' : 'none';
    return {
      uid: this.sUid[slot]!,
      slot,
      role: this.role[slot] === Role.subject ? 'subject' : 'ambient',
      situation: this.situation,
      behaviour: this.behaviour,
      profile: { personality: pi >= 2 ? 'extrovert' : 'introvert', glanceStyle: (pi & 1) === 1 ? 'short' : 'long', gender },
      gaze: g ? copyGaze(g) : null,
      remainingS: g ? Math.max(0, g.end - ctx.time) : 0,
      nextTickS: this.nextTick[slot]!,
      targets,
      memory: this.memory.entries(slot, ctx.time),
      decisions,
    };
  }

  /** uid of the agent's current target, or null (cheap, for overlays). */
  currentTargetUid(slot: number): number | null {
    return slot >= 0 && slot < this.cap && this.open[slot] === 1 && this.tgtUid[slot]! !== 0 ? this.tgtUid[slot]! : null;
  }
}

