import type { SimConfig } from '../config/config-schema';
import { SlotTychei, type Rng } from '../random/rng-streams';
import type { EventBus } from '../events/event-bus';
import type { SimContext, SimSystem } from '../sim-context';
import { datan2, TWO_PI, wrapAngle } from '../math/det-math';
import { Flag, GazeMode, type World } from '../world/world';
import { AngularProfile } from './angular-profile';
import { BlinkController } from './blink-controller';
import { BEHIND_YAW } from './gaze-direction';
import { HeadController } from './head-controller';
import { isMidBlink } from './realised-pose';
import { realisationParams, type RealisationParams } from './realisation-params';
import { NEVER_PAST_S, NO_PENDING_S, RealisationState, UNSET_FAR } from './realisation-state';
import { drawSpeedClass } from './speed-class';
import { TorsoController } from './torso-controller';
import { BLINK_GAZE_SHIFT, type BlinkSink, type RealisationOffload } from './realisation-offload';

/** Tolerance when comparing simulated times, seconds (far below one step). */
const TIME_EPS = 1e-9;
/** Changes of the relative gaze point (metres) and body yaw (radians) below these count as none. */
const REL_EPS_M = 1e-9;
const YAW_EPS = 1e-12;
// Imported constants copied into locals once (module bindings can be accessor calls in the hot loop).
const MODE_RANDOM = GazeMode.random;
const MODE_NONE = GazeMode.none;
const BEHIND = BEHIND_YAW;
const TAU = TWO_PI;
const atan2 = datan2;
const wrap = wrapAngle;
/** Bits of RealisationState.dirCache: dirAtanYaw, dirAtanPitch hold for lastRelX/Y(/H). */
const CACHED_YAW = 1;
const CACHED_PITCH = 2;
const PERSON_MASK = Flag.active | Flag.person;
const SUBJECT = Flag.subject;
/** Fewest subjects of a step worth handing to the realisation offload. */
const MIN_OFFLOAD_SUBJECTS = 64;

/**
 * Gaze realisation: turns every person's gaze intention (`World.gazeMode`, `gazePoint{X,Y,H}`,
 * `gazeStart`/`gazeEnd`, written by the behaviours) into eye, head and torso angles and eyelid
 * closure, every step, for every person (`Flag.person`). Beyond the paper (its future work):
 *
 * - eyes move first within their range; the head follows after `head.latencyS` and takes over
 *   what the eyes cannot reach; the eyes counter-rotate as the head turns; the torso turns only
 *   for large, lasting shifts (and relaxes back with gazes near ahead). Peak speeds (eyes 360, head 100, torso 12 degrees/s by default)
 *   are hard bounds, scaled by the person's speed class (slow, neutral, fast; drawn once per
 *   person from `speedClassMix` of the scene's situation);
 * - idle gaze never pitches up (only the `random` baseline may); looking at the ground pitches
 *   head and eyes down;
 * - gaze-evoked blinks just before the head moves, and spontaneous blinks (see BlinkController),
 *   emitted as `blink` events for subjects (for everyone with `blinks.ambientEvents`).
 *
 * Results: `World.torsoYaw` (rel. body), `headYaw`/`headPitch` (rel. torso), `eyeYaw`/`eyePitch`
 * (rel. head), `lid`, `speedClass`; kept current every step, so traces and the scene sample them
 * whenever they like (see realised-pose.ts). Per-person state lives in typed arrays
 * (RealisationState); the loop runs over slots in ascending order and creates no objects per step
 * (a blink event only while someone listens; `npm run bench` prints what a step allocates). Non-subjects take a lighter path only in their random
 * streams (one shared stream instead of one per person) and in not emitting blink events; a
 * person at rest whose gaze intention, relative gaze point and facing are unchanged (a walker
 * looking ahead) skips the kinematics entirely.
 *
 * Cost (issue 8): the per-person arithmetic of GazeDirection, TorsoController, HeadController,
 * EyeController and BlinkController.lidFromIo is inlined in the one loop below, operation for
 * operation (same doubles, same order), with configuration values and arrays read once per step;
 * the controllers remain the readable definition and are still called for the rare work (a gaze
 * shift, a blink that starts). Work whose result is known is skipped: the pitch arctangent when
 * the gaze point is at or above the eyes (it is then 0 for every idle mode), both arctangents
 * while the relative gaze point is the same to the bit, and the blink state until its wake time.
 * tests/sim/realisation/realisation-reference.test.ts holds the loop bit-identical to the
 * controller-by-controller version it replaced (tests/sim/realisation/reference-realisation.ts).
 *
 * With an `offload` (another thread, see RealisationOffload) the subjects in the upper slots are
 * realised there while this thread does the rest; their blink events follow this thread's, so
 * every event still comes in ascending slot order.
 */
export class RealisationSystem implements SimSystem {
  private state: RealisationState;
  private readonly profile = new AngularProfile();
  private readonly torso = new TorsoController(this.profile);
  private readonly head = new HeadController(this.profile);
  private readonly blinks = new BlinkController();
  private params: RealisationParams;
  private paramsFor: SimConfig;
  private readonly ambientSpeedRng: Rng;
  private readonly ambientBlinkRng: Rng;
  private readonly peaks = new Float64Array(18);
  /** Per slot: the SlotTychei that draws a subject's blink stream from RealisationState.blinkWords. */
  private readonly subjectRngs: SlotTychei[] = [];

  /**
   * Another thread for the subjects in the upper slots of each step (see RealisationOffload; in
   * node, src/node/sim-thread.ts), used while the world is shared and blink events go to
   * subjects only. It takes about `offloadShare` of the subjects, counted from the top slot down
   * (this thread has the passers-by besides). The run is the same to the bit with or without it.
   */
  offload: RealisationOffload | null = null;
  offloadShare = 0.55;
  /** Subjects realised in the last step (by both threads), for the next step's split. */
  private subjectsSeen = 0;
  /** Subjects in the slots [split, count) that splitForOffload chose. */
  private offloaded = 0;
  /** The event bus of the current update, for `sink`. */
  private events: EventBus | null = null;
  /** Emits a blink the offload recorded, as `start` would have (rare: a few per subject per minute). */
  private readonly sink: BlinkSink = (agent, start, end, cause) => {
    const events = this.events!;
    if (events.size > 0) events.emit({ type: 'blink', blink: { agent, start, end, cause: cause === BLINK_GAZE_SHIFT ? 'gaze-shift' : 'spontaneous' } });
  };

  /**
   * Draws the ambient streams from `ctx.rng`; the state is shared (SharedArrayBuffers) when the
   * world is.
   */
  constructor(ctx: Pick<SimContext, 'config' | 'rng' | 'world'>) {
    this.params = realisationParams(ctx.config);
    this.paramsFor = ctx.config;
    this.setPeaks(this.params);
    this.ambientSpeedRng = ctx.rng.stream('realisation:ambient:speed-class');
    this.ambientBlinkRng = ctx.rng.stream('realisation:ambient:blink');
    this.state = new RealisationState({ shared: ctx.world.shared });
    this.state.grow(ctx.world.capacity);
  }

  /** Live configuration change: new ranges, speeds and blink values apply from the next step (speed classes already drawn stay). */
  onConfig(ctx: SimContext): void {
    this.useConfig(ctx.config);
  }

  /** The parameters and per-class peaks of `config`. */
  private useConfig(config: SimConfig): void {
    this.params = realisationParams(config);
    this.paramsFor = config;
    this.setPeaks(this.params);
  }

  /** True while the person in `slot` has its lids (partly) closed in a blink. */
  isBlinking(world: World, slot: number): boolean {
    return isMidBlink(world, slot);
  }

  update(ctx: SimContext): void {
    if (ctx.config !== this.paramsFor) this.onConfig(ctx);
    const world = ctx.world;
    const st = this.state;
    if (st.capacity < world.capacity) st.grow(world.capacity);
    const count = world.count;
    let split = count;
    let started = false;
    const offload = this.offload;
    if (offload !== null && world.shared && st.shared && !this.params.ambientEvents) {
      split = this.splitForOffload(ctx);
      started = split < count && offload.startRealisation(world, st, ctx.config, ctx.time, ctx.dt, split, ctx.events.size > 0);
      if (!started) split = count;
    }
    let subjects = this.realise(world, ctx.time, ctx.dt, ctx.events, ctx, 0, count, split, false);
    if (started) {
      // Its blinks are all in slots above this thread's subjects: emitted after theirs, in slot order.
      this.events = ctx.events;
      try {
        offload!.finishRealisation(this.sink);
      } finally {
        this.events = null;
      }
      subjects += this.offloaded;
    }
    this.subjectsSeen = subjects;
  }

  /**
   * The first slot of the subjects to hand to the offload this step: about offloadShare of last
   * step's subjects, counted from the top slot down; each of them not yet seen is initialised
   * here (initPerson draws only from the person's own streams, so the order does not matter).
   * world.count when too few are worth it.
   */
  private splitForOffload(ctx: SimContext): number {
    const world = ctx.world;
    const flags = world.flags;
    const sUid = this.state.uid;
    const wUid = world.uid;
    const target = Math.floor(this.subjectsSeen * this.offloadShare);
    this.offloaded = 0;
    if (target < MIN_OFFLOAD_SUBJECTS) return world.count;
    let n = 0;
    let s = world.count;
    while (s > 0 && n < target) {
      s--;
      const f = flags[s]!;
      if ((f & PERSON_MASK) !== PERSON_MASK || (f & SUBJECT) === 0) continue;
      if (sUid[s] !== wUid[s]) this.initPerson(ctx, s);
      n++;
    }
    this.offloaded = n;
    return s;
  }

  /**
   * For the thread of a RealisationOffload: realises the subjects in slots [from, world.count)
   * at `time` with `state` (the main thread's, shared, every such slot initialised) and
   * `config`, emitting their blinks on `events`. The instance is the thread's own (its scratch
   * arrays and controllers); it must not draw a person's first sight (initPerson), which needs
   * the main thread's streams.
   */
  realiseSubjects(world: World, state: RealisationState, config: SimConfig, time: number, dt: number, from: number, events: EventBus): void {
    this.state = state;
    if (config !== this.paramsFor) this.useConfig(config);
    this.realise(world, time, dt, events, null, from, world.count, world.count, true);
  }

  /**
   * The realisation of the persons in slots [from, to), in ascending order, at `time`: all of
   * them, but subjects only below `subjectsFrom` (the offload has those from there on), or
   * subjects only. `ctx` draws the first sight of a person (initPerson); null on an offload's thread.
   * Returns the number of subjects realised.
   */
  private realise(world: World, time: number, dt: number, events: EventBus, ctx: SimContext | null, from: number, to: number, subjectsFrom: number, subjectsOnly: boolean): number {
    const st = this.state;
    const p = this.params;
    const ambientEvents = p.ambientEvents;
    let subjects = 0;
    const headLatencyS = p.headLatencyS;
    const peaks = this.peaks;
    // Configuration values used per person, read once per step (same doubles, so same results).
    const eyeYawRange = p.eyeYawRange;
    const eyeUp = p.eyeUp;
    const eyeDown = p.eyeDown;
    const headYawRange = p.headYawRange;
    const headUp = p.headUp;
    const headDown = p.headDown;
    const headAlignment = p.headAlignment;
    const torsoYawRange = p.torsoYawRange;
    const torsoThreshold = p.torsoThreshold;
    const torsoMinGazeS = p.torsoMinGazeS;
    const reach = headYawRange + eyeYawRange;
    // World and state arrays as locals (nothing in this loop grows the world: listeners only read).
    const flags = world.flags;
    const wUid = world.uid;
    const gazeMode = world.gazeMode;
    const gazeStartA = world.gazeStart;
    const gazeEndA = world.gazeEnd;
    const gazeTarget = world.gazeTarget;
    const gazePointX = world.gazePointX;
    const gazePointY = world.gazePointY;
    const gazePointH = world.gazePointH;
    const posX = world.posX;
    const posY = world.posY;
    const lookH = world.lookH;
    const bodyYawA = world.bodyYaw;
    const torsoYaw = world.torsoYaw;
    const headYaw = world.headYaw;
    const headPitch = world.headPitch;
    const eyeYaw = world.eyeYaw;
    const eyePitch = world.eyePitch;
    const speedClass = world.speedClass;
    const lid = world.lid;
    const sUid = st.uid;
    const lastGazeStart = st.lastGazeStart;
    const lastGazeMode = st.lastGazeMode;
    const lastGazeTarget = st.lastGazeTarget;
    const headStartAt = st.headStartAt;
    const headGoalYaw = st.headGoalYaw;
    const headGoalPitch = st.headGoalPitch;
    const torsoGoal = st.torsoGoal;
    const lastRelX = st.lastRelX;
    const lastRelY = st.lastRelY;
    const lastRelH = st.lastRelH;
    const lastBodyYaw = st.lastBodyYaw;
    const torsoVel = st.torsoVel;
    const headVelYaw = st.headVelYaw;
    const headVelPitch = st.headVelPitch;
    const gazeVelYaw = st.gazeVelYaw;
    const gazeVelPitch = st.gazeVelPitch;
    const dirCache = st.dirCache;
    const dirAtanYaw = st.dirAtanYaw;
    const dirAtanPitch = st.dirAtanPitch;
    const blinkWakeAt = st.blinkWakeAt;
    const pendingBlinkAt = st.pendingBlinkAt;
    const nextSpontaneousAt = st.nextSpontaneousAt;
    const blinkStart = st.blinkStart;
    const blinkEnd = st.blinkEnd;
    const blinkFrom = st.blinkFrom;
    const closeFraction = p.closeFraction;
    // Rare work (a new gaze shift, a blink) goes through the controllers, doubles through their io arrays.
    const torso = this.torso;
    const tio = torso.io;
    const head = this.head;
    const hio = head.io;
    const blinks = this.blinks;
    const bio = blinks.io;
    bio[0] = time;
    for (let slot = from; slot < to; slot++) {
      const f = flags[slot]!;
      if ((f & PERSON_MASK) !== PERSON_MASK) continue;
      if ((f & SUBJECT) !== 0) {
        if (slot >= subjectsFrom) continue;
        subjects++;
      } else if (subjectsOnly) continue;
      if (sUid[slot] !== wUid[slot]) {
        if (ctx === null) throw new Error(`realisation: slot ${slot} (uid ${wUid[slot]}) was not initialised before it was handed to another thread`);
        this.initPerson(ctx, slot);
      }
      const mode = gazeMode[slot]!;

      const gazeStart = gazeStartA[slot]!;
      const shift = gazeStart !== lastGazeStart[slot] || mode !== lastGazeMode[slot] || gazeTarget[slot] !== lastGazeTarget[slot];
      let following = time > headStartAt[slot]! + TIME_EPS;
      const relX = gazePointX[slot]! - posX[slot]!;
      const relY = gazePointY[slot]! - posY[slot]!;
      const relH = gazePointH[slot]! - lookH[slot]!;
      const bodyYaw = bodyYawA[slot]!;

      // Fast path: everything at rest on its goal, and neither the intention nor the gaze point
      // relative to the person nor the body facing changed (to within 1e-9 m / 1e-12 rad) since
      // the last full update: nothing would move. Typical of people looking ahead as they walk.
      const atRest =
        !shift && following &&
        torsoVel[slot] === 0 && headVelYaw[slot] === 0 && headVelPitch[slot] === 0 &&
        gazeVelYaw[slot] === 0 && gazeVelPitch[slot] === 0 &&
        Math.abs(relX - lastRelX[slot]!) <= REL_EPS_M && Math.abs(relY - lastRelY[slot]!) <= REL_EPS_M &&
        Math.abs(relH - lastRelH[slot]!) <= REL_EPS_M && Math.abs(bodyYaw - lastBodyYaw[slot]!) <= YAW_EPS;
      if (!atRest) {
        // The arctangents of the last full update still hold if the relative gaze point is the same
        // to the bit (datan2 depends only on its arguments; it does not tell -0 from +0).
        let cache = dirCache[slot]!;
        if (relX !== lastRelX[slot] || relY !== lastRelY[slot]) cache = 0;
        else if (relH !== lastRelH[slot]) cache &= ~CACHED_PITCH;
        lastRelX[slot] = relX;
        lastRelY[slot] = relY;
        lastRelH[slot] = relH;
        lastBodyYaw[slot] = bodyYaw;

        const t0 = torsoYaw[slot]!;
        const hy0 = headYaw[slot]!;
        const hp0 = headPitch[slot]!;
        const ey0 = eyeYaw[slot]!;
        const ep0 = eyePitch[slot]!;

        // Desired gaze direction (GazeDirection.computeFromIo, inlined; relX/Y/H are its dx, dy, dh).
        let dirYaw = 0;
        let dirPitch = 0;
        if (mode !== MODE_NONE) {
          const horiz = Math.sqrt(relX * relX + relY * relY);
          if (horiz > 1e-9) {
            let bearing: number;
            if ((cache & CACHED_YAW) !== 0) bearing = dirAtanYaw[slot]!;
            else {
              bearing = atan2(relY, relX);
              dirAtanYaw[slot] = bearing;
              cache |= CACHED_YAW;
            }
            dirYaw = wrap(bearing - bodyYaw);
            if (dirYaw > BEHIND || dirYaw < -BEHIND) {
              const nearYaw = t0 + hy0 + ey0;
              const alt = dirYaw > 0 ? dirYaw - TAU : dirYaw + TAU;
              const dAlt = alt - nearYaw;
              const dYaw = dirYaw - nearYaw;
              if (dAlt * dAlt < dYaw * dYaw) dirYaw = alt;
            }
          }
          // datan2(dh, horiz) is exactly +0 for dh = 0 and positive for dh > 0 (clamped to 0 for idle
          // modes): the arctangent is needed only for a point below the eyes, or above for `random`.
          if (relH < 0 || (relH > 0 && mode === MODE_RANDOM)) {
            if ((cache & CACHED_PITCH) !== 0) dirPitch = dirAtanPitch[slot]!;
            else {
              dirPitch = atan2(relH, horiz);
              dirAtanPitch[slot] = dirPitch;
              cache |= CACHED_PITCH;
            }
          }
          dirCache[slot] = cache;
        }
        const plannedS = gazeEndA[slot]! - gazeStart;

        // A new gaze shift: a new gaze started, or the mode or the target changed.
        if (shift) {
          lastGazeStart[slot] = gazeStart;
          lastGazeMode[slot] = mode;
          lastGazeTarget[slot] = gazeTarget[slot]!;
          const startAt = time + headLatencyS;
          headStartAt[slot] = startAt;
          following = false;
          // Planned head movement as seen from the body: the head's final orientation with the torso
          // at its goal for this gaze, against where the head is now.
          tio[0] = dirYaw; tio[1] = plannedS; tio[2] = t0;
          torso.goalFromIo(p);
          const tg = tio[3]!;
          hio[0] = dirYaw - tg; hio[1] = dirPitch;
          head.goalFromIo(p);
          const ay = tg + hio[2]! - (t0 + hy0);
          const ap = hio[3]! - hp0;
          bio[3] = time; bio[4] = startAt; bio[5] = Math.sqrt(ay * ay + ap * ap);
          blinks.onGazeShiftFromIo(st, slot, p);
          blinkWakeAt[slot] = NEVER_PAST_S;
        }

        // Peak speeds and accelerations of this person's speed class (see setPeaks).
        const k = speedClass[slot]!;
        const row = (k < 3 ? k : 1) * 6;
        const idle = mode !== MODE_RANDOM;

        // Torso (TorsoController, inlined): toward its goal for this gaze once the head latency has
        // passed (held before); a 1-D AngularProfile step.
        let tg = torsoGoal[slot]!;
        if (following) {
          const a = dirYaw < 0 ? -dirYaw : dirYaw;
          if (a <= torsoThreshold) tg = 0;
          else if (plannedS < torsoMinGazeS) tg = t0;
          else {
            const t = a - torsoThreshold;
            tg = dirYaw < 0 ? -t : t;
          }
          if (tg < dirYaw - reach) tg = dirYaw - reach;
          else if (tg > dirYaw + reach) tg = dirYaw + reach;
          if (tg > torsoYawRange) tg = torsoYawRange;
          else if (tg < -torsoYawRange) tg = -torsoYawRange;
          torsoGoal[slot] = tg;
        }
        let t1 = t0;
        {
          const peak = peaks[row]!;
          const ex = tg - t0;
          const d = Math.sqrt(ex * ex);
          let vx = 0;
          if (d <= 1e-12 || peak <= 0) {
            if (d <= 1e-12) t1 = tg;
          } else {
            const accel = peaks[row + 1]!;
            const ux = ex / d;
            const along = torsoVel[slot]! * ux;
            let s = along > 0 ? along : 0;
            s += accel * dt;
            const brake = Math.sqrt(2 * accel * d);
            if (s > brake) s = brake;
            if (s > peak) s = peak;
            const len = s * dt;
            if (len >= d) {
              t1 = tg;
              vx = ex / dt;
            } else {
              t1 = t0 + ux * len;
              vx = ux * s;
            }
          }
          if (t1 > torsoYawRange) t1 = torsoYawRange;
          else if (t1 < -torsoYawRange) t1 = -torsoYawRange;
          torsoYaw[slot] = t1;
          torsoVel[slot] = vx;
        }
        const dT = t1 - t0;

        // Head (HeadController, inlined): after the latency it tracks the gaze (relative to the
        // turned torso); before, it holds its goal. The held goal is kept relative to the body, so a
        // torso still turning does not carry the head along.
        let hgp: number;
        let hgyBody: number;
        if (following) {
          const gazeYaw = dirYaw - t1;
          const a = gazeYaw < 0 ? -gazeYaw : gazeYaw;
          const minYaw = a > eyeYawRange ? a - eyeYawRange : 0;
          let hy = minYaw + headAlignment * (a - minYaw);
          if (hy > headYawRange) hy = headYawRange;
          hgyBody = (gazeYaw < 0 ? -hy : hy) + t1;
          let minPitch = 0;
          if (dirPitch > eyeUp) minPitch = dirPitch - eyeUp;
          else if (dirPitch < -eyeDown) minPitch = dirPitch + eyeDown;
          const v = minPitch + headAlignment * (dirPitch - minPitch);
          const lo = -headDown;
          hgp = v < lo ? lo : v > headUp ? headUp : v;
          headGoalYaw[slot] = hgyBody;
          headGoalPitch[slot] = hgp;
        } else {
          hgyBody = headGoalYaw[slot]!;
          hgp = headGoalPitch[slot]!;
        }
        const headCap = idle ? (hp0 > 0 ? hp0 : 0) : headUp;
        if (hgp > headCap) hgp = headCap;
        let hgy = hgyBody - t1;
        if (hgy > headYawRange) hgy = headYawRange;
        else if (hgy < -headYawRange) hgy = -headYawRange;
        let hy1 = hy0;
        let hp1 = hp0;
        {
          // 2-D AngularProfile step from (hy0, hp0) toward (hgy, hgp).
          const peak = peaks[row + 2]!;
          const ex = hgy - hy0;
          const ey = hgp - hp0;
          const d = Math.sqrt(ex * ex + ey * ey);
          let vx = 0;
          let vy = 0;
          if (d <= 1e-12 || peak <= 0) {
            if (d <= 1e-12) { hy1 = hgy; hp1 = hgp; }
          } else {
            const accel = peaks[row + 3]!;
            const ux = ex / d;
            const uy = ey / d;
            const along = headVelYaw[slot]! * ux + headVelPitch[slot]! * uy;
            let s = along > 0 ? along : 0;
            s += accel * dt;
            const brake = Math.sqrt(2 * accel * d);
            if (s > brake) s = brake;
            if (s > peak) s = peak;
            const len = s * dt;
            if (len >= d) {
              hy1 = hgy; hp1 = hgp;
              vx = ex / dt; vy = ey / dt;
            } else {
              hy1 = hy0 + ux * len; hp1 = hp0 + uy * len;
              vx = ux * s; vy = uy * s;
            }
          }
          if (hy1 < -headYawRange) hy1 = -headYawRange;
          else if (hy1 > headYawRange) hy1 = headYawRange;
          const up = headCap < headUp ? headCap : headUp;
          const down = -headDown;
          hp1 = hp1 < down ? down : hp1 > up ? up : hp1;
          headYaw[slot] = hy1;
          headPitch[slot] = hp1;
          headVelYaw[slot] = vx;
          headVelPitch[slot] = vy;
        }
        const dHY = hy1 - hy0;
        const dHP = hp1 - hp0;

        // Eyes (EyeController, inlined): straight to the target now, counter-rotating against this
        // step's head and torso motion.
        {
          // Idle gaze never pitches the line of sight above max(0, its pitch at the step's start); no cap
          // for `random` (written without an Infinity cap: V8 boxes a phi of a double and Infinity).
          const pitchCapGp0 = hp0 + ep0;
          const gy0 = t1 - dT + (hy1 - dHY) + ey0;
          const gp0 = hp1 - dHP + ep0;
          // 2-D AngularProfile step of the line of sight from (gy0, gp0) toward (dirYaw, dirPitch),
          // with the speed budget left by this step's head and torso motion. The budget matters
          // only when the goal is not within 1e-12 rad (else the line of sight lands on it).
          let ox = dirYaw;
          let oy = dirPitch;
          const ex = dirYaw - gy0;
          const ey = dirPitch - gp0;
          const d = Math.sqrt(ex * ex + ey * ey);
          if (d > 1e-12) {
            const cy = dT + dHY;
            const carried = Math.sqrt(cy * cy + dHP * dHP) / dt;
            const eyePeak = peaks[row + 4]!;
            const peak = eyePeak > carried ? eyePeak - carried : 0;
            if (peak <= 0) {
              ox = gy0; oy = gp0;
            } else {
              const accel = peaks[row + 5]!;
              const ux = ex / d;
              const uy = ey / d;
              const along = gazeVelYaw[slot]! * ux + gazeVelPitch[slot]! * uy;
              let s = along > 0 ? along : 0;
              s += accel * dt;
              const brake = Math.sqrt(2 * accel * d);
              if (s > brake) s = brake;
              if (s > peak) s = peak;
              const len = s * dt;
              if (len < d) {
                ox = gy0 + ux * len; oy = gp0 + uy * len;
              }
            }
          }
          let gp = oy;
          if (idle) {
            const pitchCap = pitchCapGp0 > 0 ? pitchCapGp0 : 0;
            if (!(oy < pitchCap)) gp = pitchCap;
          }
          const vy = ox - t1 - hy1;
          const ey1 = vy < -eyeYawRange ? -eyeYawRange : vy > eyeYawRange ? eyeYawRange : vy;
          const down = -eyeDown;
          const vp = gp - hp1;
          const ep1 = vp < down ? down : vp > eyeUp ? eyeUp : vp;
          eyeYaw[slot] = ey1;
          eyePitch[slot] = ep1;
          // Actual line-of-sight velocity (after the range clamp), so the profile does not wind up.
          gazeVelYaw[slot] = (t1 + hy1 + ey1 - gy0) / dt;
          gazeVelPitch[slot] = (hp1 + ep1 - gp0) / dt;
        }
      }

      // Blinks. Before the wake time nothing is due and no blink is in progress: the lid is open.
      // Otherwise, while nothing is due, the lid follows the current blink (BlinkController.lidFromIo,
      // inlined) or, the blink over, opens and the wake time is set; anything due goes through
      // BlinkController.updateFromIo.
      if (time < blinkWakeAt[slot]!) lid[slot] = 0;
      else {
        const pb = pendingBlinkAt[slot]!;
        const due = nextSpontaneousAt[slot]!;
        if ((pb < 0 || time < pb) && time < due) {
          const bs = blinkStart[slot]!;
          const be = blinkEnd[slot]!;
          if (time >= bs && time < be) {
            const u = (time - bs) / (be - bs);
            if (u < closeFraction) {
              const from = blinkFrom[slot]!;
              const v = u / closeFraction;
              lid[slot] = from + (1 - from) * (v * v * (3 - 2 * v));
            } else {
              const v = (u - closeFraction) / (1 - closeFraction);
              lid[slot] = 1 - v * v * (3 - 2 * v);
            }
          } else {
            lid[slot] = 0;
            if (time >= be) blinkWakeAt[slot] = pb >= 0 && pb < due ? pb : due;
          }
        } else this.blinkStep(world, slot, (f & SUBJECT) !== 0 || ambientEvents, events);
      }
    }
    return subjects;
  }

  /**
   * The blinks of `slot` for this step (BlinkController.updateFromIo, step time in its io[0]),
   * then its wake time: the earliest time anything is due (a pending gaze-evoked blink, the next
   * spontaneous one) once no blink is in progress, NEVER_PAST_S (look every step) during a blink.
   * Until then the lid stays open without a look at the blink state: pendingBlinkAt,
   * nextSpontaneousAt and blinkEnd change only here, on a gaze shift and at initPerson (both of
   * which reset the wake time).
   */
  private blinkStep(world: World, slot: number, emit: boolean, events: EventBus): void {
    const st = this.state;
    this.blinks.updateFromIo(world, st, slot, this.params, emit, events);
    const time = this.blinks.io[0]!;
    let wake = NEVER_PAST_S;
    if (time >= st.blinkEnd[slot]!) {
      const pending = st.pendingBlinkAt[slot]!;
      const due = st.nextSpontaneousAt[slot]!;
      wake = pending >= 0 && pending < due ? pending : due;
    }
    st.blinkWakeAt[slot] = wake;
  }

  /**
   * Per speed class k (0 slow, 1 neutral, 2 fast), at 6k..6k+5: torso peak and accel, head peak
   * and accel, eye peak and accel (rad/s, rad/s^2), each the configured value times the class's
   * scale; computed once per configuration instead of per person and step.
   */
  private setPeaks(p: RealisationParams): void {
    const t = this.peaks;
    for (let k = 0; k < 3; k++) {
      const scale = p.speedScale[k]!;
      t[k * 6] = p.torsoPeak * scale;
      t[k * 6 + 1] = p.torsoAccel * scale;
      t[k * 6 + 2] = p.headPeak * scale;
      t[k * 6 + 3] = p.headAccel * scale;
      t[k * 6 + 4] = p.eyePeak * scale;
      t[k * 6 + 5] = p.eyeAccel * scale;
    }
  }

  /** First sight of the entity in `slot` (new uid): speed class, random streams, controller state. */
  private initPerson(ctx: SimContext, slot: number): void {
    const world = ctx.world;
    const st = this.state;
    const uid = world.uid[slot]!;
    const subject = (world.flags[slot]! & Flag.subject) !== 0;
    st.uid[slot] = uid;
    const speedRng = subject ? ctx.rng.stream(`agent:${ctx.world.streamKey[slot]}:speed-class`) : this.ambientSpeedRng;
    world.speedClass[slot] = drawSpeedClass(speedRng, ctx.config, ctx.scene.situation);
    if (subject) {
      ctx.rng.stream(`agent:${ctx.world.streamKey[slot]}:blink`).saveTo(st.blinkWords, 4 * slot);
      st.blinkRng[slot] = this.subjectRngs[slot] ??= new SlotTychei(st, slot);
    } else st.blinkRng[slot] = this.ambientBlinkRng;
    // The person starts looking ahead: a gaze the behaviour already set is its first shift.
    st.lastGazeStart[slot] = world.gazeStart[slot]!;
    st.lastGazeMode[slot] = GazeMode.none;
    st.lastGazeTarget[slot] = -1;
    st.headStartAt[slot] = NEVER_PAST_S;
    st.headGoalYaw[slot] = world.torsoYaw[slot]! + world.headYaw[slot]!;
    st.headGoalPitch[slot] = world.headPitch[slot]!;
    st.torsoGoal[slot] = world.torsoYaw[slot]!;
    st.torsoVel[slot] = 0; st.headVelYaw[slot] = 0; st.headVelPitch[slot] = 0;
    st.gazeVelYaw[slot] = 0; st.gazeVelPitch[slot] = 0;
    st.blinkStart[slot] = NEVER_PAST_S;
    st.blinkEnd[slot] = NEVER_PAST_S;
    st.blinkFrom[slot] = 0;
    st.pendingBlinkAt[slot] = NO_PENDING_S;
    st.lastRelX[slot] = UNSET_FAR;
    st.lastRelY[slot] = UNSET_FAR;
    st.lastRelH[slot] = UNSET_FAR;
    st.lastBodyYaw[slot] = UNSET_FAR;
    st.dirCache[slot] = 0;
    st.blinkWakeAt[slot] = NEVER_PAST_S;
    this.blinks.initSpontaneous(st, slot, ctx.time, this.params);
  }
}
