import type { SimConfig } from '../../../src/sim/config/config-schema';
import type { Rng } from '../../../src/sim/random/rng-streams';
import type { SimContext, SimSystem } from '../../../src/sim/sim-context';
import { Flag, GazeMode, type World } from '../../../src/sim/world/world';
import { AngularProfile } from '../../../src/sim/realisation/angular-profile';
import { BlinkController } from '../../../src/sim/realisation/blink-controller';
import { EyeController } from '../../../src/sim/realisation/eye-controller';
import { GazeDirection } from '../../../src/sim/realisation/gaze-direction';
import { HeadController } from '../../../src/sim/realisation/head-controller';
import { isMidBlink } from '../../../src/sim/realisation/realised-pose';
import { realisationParams, type RealisationParams } from '../../../src/sim/realisation/realisation-params';
import { NEVER_PAST_S, NO_PENDING_S, RealisationState, UNSET_FAR } from '../../../src/sim/realisation/realisation-state';
import { drawSpeedClass } from '../../../src/sim/realisation/speed-class';
import { TorsoController } from '../../../src/sim/realisation/torso-controller';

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
 * The realisation loop as it was before the per-step cost work of issue 8 (commit 6e0b3cd): every
 * person goes through GazeDirection, TorsoController, HeadController, EyeController and
 * BlinkController one call at a time, doubles passed through their io arrays. RealisationSystem
 * now does the same arithmetic inlined in one loop (and skips arctangents and blink bookkeeping
 * whose results it already has); this copy is the reference it must match bit for bit
 * (realisation-reference.test.ts), so that the controllers stay the readable definition of the
 * kinematics. Test code only.
 */
export class ReferenceRealisation implements SimSystem {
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
  private readonly peaks = new Float64Array(18);

  constructor(ctx: SimContext) {
    this.params = realisationParams(ctx.config);
    this.paramsFor = ctx.config;
    this.setPeaks(this.params);
    this.ambientSpeedRng = ctx.rng.stream('realisation:ambient:speed-class');
    this.ambientBlinkRng = ctx.rng.stream('realisation:ambient:blink');
    this.state.grow(ctx.world.capacity);
  }

  /** Live configuration change: new ranges, speeds and blink values apply from the next step (speed classes already drawn stay). */
  onConfig(ctx: SimContext): void {
    this.params = realisationParams(ctx.config);
    this.paramsFor = ctx.config;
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
    const p = this.params;
    const time = ctx.time;
    const dt = ctx.dt;
    const events = ctx.events;
    const flags = world.flags;
    const ambientEvents = p.ambientEvents;
    const headLatencyS = p.headLatencyS;
    const headUp = p.headUp;
    const headYawRange = p.headYawRange;
    const peaks = this.peaks;
    // Doubles reach the controllers through their preallocated io arrays, never as call
    // arguments or return values (a double crossing a call that is not inlined is boxed on the
    // heap): the loop allocates nothing. Per-step values are written once here.
    const dir = this.direction;
    const dio = dir.io;
    const torso = this.torso;
    const tio = torso.io;
    const head = this.head;
    const hio = head.io;
    const eyes = this.eyes;
    const eio = eyes.io;
    const blinks = this.blinks;
    const bio = blinks.io;
    bio[0] = time;
    tio[7] = dt;
    hio[8] = dt;
    eio[7] = dt;
    for (let slot = 0; slot < world.count; slot++) {
      const f = flags[slot]!;
      if ((f & PERSON_MASK) !== PERSON_MASK) continue;
      if (st.uid[slot] !== world.uid[slot]) this.initPerson(ctx, slot);
      const mode = world.gazeMode[slot]!;
      const emit = (f & SUBJECT) !== 0 || ambientEvents;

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
        blinks.updateFromIo(world, st, slot, p, emit, events);
        continue;
      }
      st.lastRelX[slot] = relX;
      st.lastRelY[slot] = relY;
      st.lastRelH[slot] = relH;
      st.lastBodyYaw[slot] = bodyYaw;

      const t0 = world.torsoYaw[slot]!;
      const hy0 = world.headYaw[slot]!;
      const hp0 = world.headPitch[slot]!;
      dio[0] = t0 + hy0 + world.eyeYaw[slot]!;
      dir.computeFromIo(world, slot);
      const dirYaw = dio[1]!;
      const dirPitch = dio[2]!;
      const plannedS = world.gazeEnd[slot]! - gazeStart;

      // A new gaze shift: a new gaze started, or the mode or the target changed.
      if (shift) {
        st.lastGazeStart[slot] = gazeStart;
        st.lastGazeMode[slot] = mode;
        st.lastGazeTarget[slot] = world.gazeTarget[slot]!;
        const startAt = time + headLatencyS;
        st.headStartAt[slot] = startAt;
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
      }

      // Peak speeds and accelerations of this person's speed class (see setPeaks).
      const k = world.speedClass[slot]!;
      const row = (k < 3 ? k : 1) * 6;
      const idle = mode !== MODE_RANDOM;

      // Torso: toward its goal for this gaze once the head latency has passed (held before).
      if (following) {
        tio[0] = dirYaw; tio[1] = plannedS; tio[2] = t0;
        torso.goalFromIo(p);
        st.torsoGoal[slot] = tio[3]!;
      }
      tio[4] = st.torsoGoal[slot]!; tio[5] = peaks[row]!; tio[6] = peaks[row + 1]!;
      torso.stepFromIo(world, st, slot, p);
      const dT = tio[8]!;

      // Head: after the latency it tracks the gaze (relative to the turned torso); before, it holds its goal.
      // The held goal is kept relative to the body, so a torso still turning does not carry the head along.
      const t1 = world.torsoYaw[slot]!;
      if (following) {
        hio[0] = dirYaw - t1; hio[1] = dirPitch;
        head.goalFromIo(p);
        st.headGoalYaw[slot] = hio[2]! + t1;
        st.headGoalPitch[slot] = hio[3]!;
      }
      const headCap = idle ? (hp0 > 0 ? hp0 : 0) : headUp;
      let hgp = st.headGoalPitch[slot]!;
      if (hgp > headCap) hgp = headCap;
      let hgy = st.headGoalYaw[slot]! - t1;
      if (hgy > headYawRange) hgy = headYawRange;
      else if (hgy < -headYawRange) hgy = -headYawRange;
      hio[4] = hgy; hio[5] = hgp; hio[6] = peaks[row + 2]!; hio[7] = peaks[row + 3]!; hio[9] = headCap;
      head.stepFromIo(world, st, slot, p);

      // Eyes: straight to the target now, counter-rotating against this step's head and torso motion.
      const gp0 = hp0 + world.eyePitch[slot]!;
      eio[0] = dirYaw; eio[1] = dirPitch; eio[2] = dT; eio[3] = hio[10]!; eio[4] = hio[11]!;
      eio[5] = peaks[row + 4]!; eio[6] = peaks[row + 5]!;
      eio[8] = idle ? (gp0 > 0 ? gp0 : 0) : Infinity;
      eyes.stepFromIo(world, st, slot, p);

      blinks.updateFromIo(world, st, slot, p, emit, events);
    }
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
