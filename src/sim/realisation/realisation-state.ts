/** "Long ago", seconds: finite markers keep the state free of NaN and Infinity (a scanner checks it). */
export const NEVER_PAST_S = -1e9;
/** "Never", seconds in the future. */
export const NEVER_S = 1e15;
/** No pending gaze-evoked blink (times are >= 0). */
export const NO_PENDING_S = -1;
/** An unset relative position/yaw: far from anything real, so the fast path is not taken. */
export const UNSET_FAR = 1e30;

import { SlotTychei, type Rng, type TycheiWords } from '../random/rng-streams';
import { newBuffer } from '../world/world';

/**
 * Per-person controller state of gaze realisation, one slot per World slot (structure of typed
 * arrays, grown with the world; nothing is allocated per step). A slot's state belongs to the
 * entity whose uid is in `uid[slot]`; when the world reuses the slot for a new entity the system
 * sees a different uid and re-initialises it.
 */
export class RealisationState implements TycheiWords {
  capacity = 0;
  /** Whether the arrays live in SharedArrayBuffers (another thread realises some slots; see RealisationOffload). */
  readonly shared: boolean;
  /** Bumped whenever the arrays are replaced (grow), so that another thread's views can follow. */
  generation = 0;
  /** uid the slot's state belongs to (0: none yet). */
  uid = new Int32Array(0);

  // Gaze-shift detection: the intention last seen.
  lastGazeStart = new Float64Array(0);
  lastGazeMode = new Uint8Array(0);
  lastGazeTarget = new Int32Array(0);

  /** Simulated time at which the head and torso start moving for the current gaze shift, seconds. */
  headStartAt = new Float64Array(0);
  /** Head goal (yaw rel. body, pitch) and torso goal (rel. body) held during the head latency, radians. */
  headGoalYaw = new Float64Array(0);
  headGoalPitch = new Float64Array(0);
  torsoGoal = new Float64Array(0);

  /**
   * Gaze point relative to the person (metres) and body yaw (radians) at the last full update,
   * to skip people whose intention and pose are unchanged and at rest (UNSET_FAR: never).
   */
  lastRelX = new Float64Array(0);
  lastRelY = new Float64Array(0);
  lastRelH = new Float64Array(0);
  lastBodyYaw = new Float64Array(0);
  /**
   * Arctangents of the desired gaze direction for the relative gaze point in lastRelX/Y/H:
   * `dirAtanYaw` = datan2(relY, relX) (valid with bit 1 of `dirCache`), `dirAtanPitch` =
   * datan2(relH, horizontal distance) (bit 2), radians. Reused while that point stays the same to
   * the bit (a person walking straight with its gaze point), since datan2 costs more than the rest
   * of the direction.
   */
  dirCache = new Uint8Array(0);
  dirAtanYaw = new Float64Array(0);
  dirAtanPitch = new Float64Array(0);

  // Velocities of the profiles, radians per second.
  torsoVel = new Float64Array(0);
  headVelYaw = new Float64Array(0);
  headVelPitch = new Float64Array(0);
  /** Velocity of the eyes' line of sight relative to the body (gaze = torso + head + eyes). */
  gazeVelYaw = new Float64Array(0);
  gazeVelPitch = new Float64Array(0);

  // Blinks (times in simulated seconds).
  blinkStart = new Float64Array(0);
  /** End of the current blink; a blink is in progress while time < blinkEnd. */
  blinkEnd = new Float64Array(0);
  /** Lid closure when the current blink started (a blink that interrupts another starts from there). */
  blinkFrom = new Float64Array(0);
  /** Start of a scheduled gaze-evoked blink, NO_PENDING_S (-1) if none. */
  pendingBlinkAt = new Float64Array(0);
  /** Scheduled time of the next spontaneous blink (renewal process clock). */
  nextSpontaneousAt = new Float64Array(0);
  /**
   * Before this time nothing in the blink state of the slot can change and its lid is open
   * (seconds; kept by RealisationSystem, NEVER_PAST_S: look at the blink state every step).
   */
  blinkWakeAt = new Float64Array(0);

  /**
   * State of each subject's blink stream (`agent:<key>:blink`), four int32 words per slot at
   * 4 * slot (SlotTychei draws it), so that the thread realising the slot can draw it.
   */
  blinkWords = new Int32Array(0);

  /**
   * Blink generator of each slot, as this thread draws it: a SlotTychei over `blinkWords` for
   * subjects, the shared ambient stream for everyone else (a stream per passer-by would cost a
   * generator each).
   */
  blinkRng: (Rng | null)[] = [];

  constructor(options: { shared?: boolean } = {}) {
    this.shared = options.shared ?? false;
  }

  /** The words of the slots' blink streams (TycheiWords, for SlotTychei). */
  get words(): Int32Array {
    return this.blinkWords;
  }

  /**
   * Another thread's view of a shared state: the same arrays (the owner's typedArrayFields, with
   * its `capacity`), and a SlotTychei over `blinkWords` as every slot's blink generator (that thread
   * realises subjects only).
   */
  static view(arrays: Record<string, ArrayBufferView>, capacity: number): RealisationState {
    const st = new RealisationState({ shared: true });
    Object.assign(st, arrays);
    st.capacity = capacity;
    for (let i = 0; i < capacity; i++) st.blinkRng.push(new SlotTychei(st, i));
    return st;
  }

  /** Makes room for at least `n` slots, keeping contents. */
  grow(n: number): void {
    if (n <= this.capacity) return;
    const cap = Math.max(n, this.capacity * 2, 16);
    const shared = this.shared;
    const f64 = (a: Float64Array, fill = 0) => { const b = new Float64Array(newBuffer(cap * 8, shared)).fill(fill); b.set(a); return b; };
    const i32 = (a: Int32Array, fill = 0, size = cap) => { const b = new Int32Array(newBuffer(size * 4, shared)).fill(fill); b.set(a); return b; };
    const u8 = (a: Uint8Array) => { const b = new Uint8Array(newBuffer(cap, shared)); b.set(a); return b; };
    this.generation++;
    this.uid = i32(this.uid);
    this.lastGazeStart = f64(this.lastGazeStart);
    this.lastGazeMode = u8(this.lastGazeMode);
    this.lastGazeTarget = i32(this.lastGazeTarget, -1);
    this.headStartAt = f64(this.headStartAt);
    this.headGoalYaw = f64(this.headGoalYaw);
    this.headGoalPitch = f64(this.headGoalPitch);
    this.torsoGoal = f64(this.torsoGoal);
    this.lastRelX = f64(this.lastRelX);
    this.lastRelY = f64(this.lastRelY);
    this.lastRelH = f64(this.lastRelH);
    this.lastBodyYaw = f64(this.lastBodyYaw);
    this.dirCache = u8(this.dirCache);
    this.dirAtanYaw = f64(this.dirAtanYaw);
    this.dirAtanPitch = f64(this.dirAtanPitch);
    this.torsoVel = f64(this.torsoVel);
    this.headVelYaw = f64(this.headVelYaw);
    this.headVelPitch = f64(this.headVelPitch);
    this.gazeVelYaw = f64(this.gazeVelYaw);
    this.gazeVelPitch = f64(this.gazeVelPitch);
    this.blinkStart = f64(this.blinkStart);
    this.blinkEnd = f64(this.blinkEnd);
    this.blinkFrom = f64(this.blinkFrom);
    this.pendingBlinkAt = f64(this.pendingBlinkAt, NO_PENDING_S);
    this.nextSpontaneousAt = f64(this.nextSpontaneousAt);
    this.blinkWakeAt = f64(this.blinkWakeAt);
    this.blinkWords = i32(this.blinkWords, 0, 4 * cap);
    for (let i = this.blinkRng.length; i < cap; i++) this.blinkRng.push(null);
    this.capacity = cap;
  }
}
