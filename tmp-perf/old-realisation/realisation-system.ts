import type { SimConfig } from '../../src/sim/config/config-schema';
import type { Rng } from '../../src/sim/random/rng-streams';
import type { SimContext, SimSystem } from '../../src/sim/sim-context';
import { Flag, GazeMode, type World } from '../../src/sim/world/world';
import { AngularProfile } from './angular-profile';
import { BlinkController } from './blink-controller';
import { EyeController } from './eye-controller';
import { GazeDirection } from './gaze-direction';
import { HeadController } from './head-controller';
import { isMidBlink } from './realised-pose';
import { realisationParams, type RealisationParams } from './realisation-params';
import { NEVER_PAST_S, NO_PENDING_S, RealisationState, UNSET_FAR } from './realisation-state';
import { drawSpeedClass } from './speed-class';
import { TorsoController } from './torso-controller';

/** Tolerance when comparing simulated times, seconds (far below one step). */
const TIME_EPS = 1e-9;
/** Changes of the relative gaze point (metres) and body yaw (radians) below these count as none. */
const REL_EPS_M = 1e-9;
const YAW_EPS = 1e-12;
// Imported constants copied into locals once (module bindings can be accessor calls in the hot loop).
const MODE_RANDOM = GazeMode.random;
const PERSON_MASK = Flag.active | Flag.person;
const SUBJECT = Flag.subject;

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
 * (RealisationState); the loop runs over slots in ascending order and allocates nothing per step
 * (except the blink events it emits). Non-subjects take a lighter path only in their random
 * streams (one shared stream instead of one per person) and in not emitting blink events; a
 * person at rest whose gaze intention, relative gaze point and facing are unchanged (a walker
 * looking ahead) skips the kinematics entirely.
 */
export class RealisationSystem implements SimSystem {
  private readonly state = new RealisationState();
  private readonly profile = new AngularProfile();
  private readonly direction = new GazeDirection();
  private readonly torso = new TorsoController(this.profile);
  private readonly head = new HeadController(this.profile);
  private readonly eyes = new EyeController(this.profile);
  private readonly blinks = new BlinkController();
  private params: RealisationParams;
  private paramsFor: SimConfig;
  private readonly ambientSpeedRng: Rng;
  private readonly ambientBlinkRng: Rng;

  constructor(ctx: SimContext) {
    this.params = realisationParams(ctx.config);
    this.paramsFor = ctx.config;
    this.ambientSpeedRng = ctx.rng.stream('realisation:ambient:speed-class');
    this.ambientBlinkRng = ctx.rng.stream('realisation:ambient:blink');
    this.state.grow(ctx.world.capacity);
  }

  /** Live configuration change: new ranges, speeds and blink values apply from the next step (speed classes already drawn stay). */
  onConfig(ctx: SimContext): void {
    this.params = realisationParams(ctx.config);
    this.paramsFor = ctx.config;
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
    const p = this.params;
    const time = ctx.time;
    const dt = ctx.dt;
    const flags = world.flags;
    for (let slot = 0; slot < world.count; slot++) {
      const f = flags[slot]!;
      if ((f & PERSON_MASK) !== PERSON_MASK) continue;
      if (st.uid[slot] !== world.uid[slot]) this.initPerson(ctx, slot);
      const mode = world.gazeMode[slot]!;
      const emit = (f & SUBJECT) !== 0 || p.ambientEvents;

      const gazeStart = world.gazeStart[slot]!;
      const shift = gazeStart !== st.lastGazeStart[slot] || mode !== st.lastGazeMode[slot] || world.gazeTarget[slot] !== st.lastGazeTarget[slot];
      let following = time > st.headStartAt[slot]! + TIME_EPS;
      const relX = world.gazePointX[slot]! - world.posX[slot]!;
      const relY = world.gazePointY[slot]! - world.posY[slot]!;
      const relH = world.gazePointH[slot]! - world.lookH[slot]!;
      const bodyYaw = world.bodyYaw[slot]!;

      // Fast path: everything at rest on its goal, and neither the intention nor the gaze point
      // relative to the person nor the body facing changed (to within 1e-9 m / 1e-12 rad) since
      // the last full update: nothing would move. Typical of people looking ahead as they walk.
      if (
        !shift && following &&
        st.torsoVel[slot] === 0 && st.headVelYaw[slot] === 0 && st.headVelPitch[slot] === 0 &&
        st.gazeVelYaw[slot] === 0 && st.gazeVelPitch[slot] === 0 &&
        Math.abs(relX - st.lastRelX[slot]!) <= REL_EPS_M && Math.abs(relY - st.lastRelY[slot]!) <= REL_EPS_M &&
        Math.abs(relH - st.lastRelH[slot]!) <= REL_EPS_M && Math.abs(bodyYaw - st.lastBodyYaw[slot]!) <= YAW_EPS
      ) {
        this.blinks.update(world, st, slot, time, p, emit, ctx.events);
        continue;
      }
      st.lastRelX[slot] = relX;
      st.lastRelY[slot] = relY;
      st.lastRelH[slot] = relH;
      st.lastBodyYaw[slot] = bodyYaw;

      const t0 = world.torsoYaw[slot]!;
      const hy0 = world.headYaw[slot]!;
      const hp0 = world.headPitch[slot]!;
      const dir = this.direction;
      dir.compute(world, slot, t0 + hy0 + world.eyeYaw[slot]!);

      // A new gaze shift: a new gaze started, or the mode or the target changed.
      if (shift) {
        st.lastGazeStart[slot] = gazeStart;
        st.lastGazeMode[slot] = mode;
        st.lastGazeTarget[slot] = world.gazeTarget[slot]!;
        const startAt = time + p.headLatencyS;
        st.headStartAt[slot] = startAt;
        following = false;
        // Planned head movement as seen from the body: the head's final orientation with the torso
        // at its goal for this gaze, against where the head is now.
        const tg = this.torso.goal(dir.yaw, world.gazeEnd[slot]! - gazeStart, t0, p);
        this.head.goal(dir.yaw - tg, dir.pitch, p);
        const ay = tg + this.head.goalYaw - (t0 + hy0);
        const ap = this.head.goalPitch - hp0;
        this.blinks.onGazeShift(st, slot, time, startAt, Math.sqrt(ay * ay + ap * ap), p);
      }

      const k = world.speedClass[slot]!;
      const scale = p.speedScale[k < 3 ? k : 1]!;
      const idle = mode !== MODE_RANDOM;

      // Torso: toward its goal for this gaze once the head latency has passed (held before).
      if (following) st.torsoGoal[slot] = this.torso.goal(dir.yaw, world.gazeEnd[slot]! - gazeStart, t0, p);
      this.torso.step(world, st, slot, st.torsoGoal[slot]!, p.torsoPeak * scale, p.torsoAccel * scale, dt, p);
      const dT = this.torso.delta;

      // Head: after the latency it tracks the gaze (relative to the turned torso); before, it holds its goal.
      // The held goal is kept relative to the body, so a torso still turning does not carry the head along.
      const t1 = world.torsoYaw[slot]!;
      if (following) {
        this.head.goal(dir.yaw - t1, dir.pitch, p);
        st.headGoalYaw[slot] = this.head.goalYaw + t1;
        st.headGoalPitch[slot] = this.head.goalPitch;
      }
      const headCap = idle ? (hp0 > 0 ? hp0 : 0) : p.headUp;
      let hgp = st.headGoalPitch[slot]!;
      if (hgp > headCap) hgp = headCap;
      let hgy = st.headGoalYaw[slot]! - t1;
      if (hgy > p.headYawRange) hgy = p.headYawRange;
      else if (hgy < -p.headYawRange) hgy = -p.headYawRange;
      this.head.step(world, st, slot, hgy, hgp, p.headPeak * scale, p.headAccel * scale, dt, p, headCap);

      // Eyes: straight to the target now, counter-rotating against this step's head and torso motion.
      const gp0 = hp0 + world.eyePitch[slot]!;
      const gazeCap = idle ? (gp0 > 0 ? gp0 : 0) : Infinity;
      this.eyes.step(world, st, slot, dir.yaw, dir.pitch, dT, this.head.deltaYaw, this.head.deltaPitch, p.eyePeak * scale, p.eyeAccel * scale, dt, p, gazeCap);

      this.blinks.update(world, st, slot, time, p, emit, ctx.events);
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
    st.blinkRng[slot] = subject ? ctx.rng.stream(`agent:${ctx.world.streamKey[slot]}:blink`) : this.ambientBlinkRng;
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
    this.blinks.initSpontaneous(st, slot, ctx.time, this.params);
  }
}
