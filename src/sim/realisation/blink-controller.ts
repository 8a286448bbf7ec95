import type { BlinkCause } from '../events/gaze-event';
import type { EventBus } from '../events/event-bus';
import { uniform, type Rng } from '../random/rng-streams';
import type { World } from '../world/world';
import { drawInterBlinkInterval } from './inter-blink-interval';
import type { RealisationParams } from './realisation-params';
import { NEVER_S, NO_PENDING_S, type RealisationState } from './realisation-state';

/**
 * The eyelids (`World.lid`, 0 open to 1 closed) and their blinks, of two kinds:
 * - gaze-evoked (paper, Study 2: lids close just before the head moves; Evinger et al. 1994:
 *   with about 97% of gaze shifts over 33 degrees, starting about 40 ms before the head moves):
 *   when a new shift's head movement will exceed `gazeShiftThresholdDeg`, with
 *   `gazeShiftProbability` a blink is scheduled `leadS` before the head's movement onset;
 * - spontaneous: a renewal process with mean rate `spontaneousPerMin` and a refractory period.
 * Each blink lasts uniform(minDurationS, maxDurationS): the lids close over the first
 * `closeFraction` of it and reopen, more slowly, over the rest. A gaze-evoked blink that falls due
 * during another blink closes the lids again from where they are (the earlier blink's event keeps
 * its planned end), unless that blink began at most `leadS` before it and so already covers the
 * shift; a spontaneous blink that falls due during another waits for it to end (its renewal clock
 * keeps running from the scheduled time, so the mean rate is kept).
 */
export class BlinkController {
  /**
   * Doubles exchanged with the hot path without passing them through calls (which would box them):
   * [0] time of the step (s), read by `updateFromIo`; [1] time in, [2] lid out for `lidFromIo`;
   * onGazeShiftFromIo in: [3] time, [4] head movement onset (s), [5] planned head movement (rad).
   */
  readonly io = new Float64Array(6);

  /**
   * Called on a new gaze shift of `slot` at `time`: schedules (or cancels) its gaze-evoked blink.
   * `headStartAt` is the head's movement onset (s), `headAmplitude` the planned head movement (rad).
   */
  onGazeShift(state: RealisationState, slot: number, time: number, headStartAt: number, headAmplitude: number, p: RealisationParams): void {
    const io = this.io;
    io[3] = time; io[4] = headStartAt; io[5] = headAmplitude;
    this.onGazeShiftFromIo(state, slot, p);
  }

  /** `onGazeShift` on `io[3..5]`. */
  onGazeShiftFromIo(state: RealisationState, slot: number, p: RealisationParams): void {
    const io = this.io;
    if (io[5]! > p.blinkShiftThreshold && state.blinkRng[slot]!.next() < p.blinkShiftProbability) {
      const time = io[3]!;
      const at = io[4]! - p.blinkLeadS;
      state.pendingBlinkAt[slot] = at > time ? at : time;
    } else {
      state.pendingBlinkAt[slot] = NO_PENDING_S;
    }
  }

  /** Lid closure of `slot` at time `t` according to its current blink (0 outside a blink). */
  lidAt(state: RealisationState, slot: number, t: number, p: RealisationParams): number {
    this.io[1] = t;
    this.lidFromIo(state, slot, p);
    return this.io[2]!;
  }

  /** `lidAt` for the time in `io[1]`, result in `io[2]`. */
  lidFromIo(state: RealisationState, slot: number, p: RealisationParams): void {
    const io = this.io;
    const t = io[1]!;
    const s = state.blinkStart[slot]!;
    const e = state.blinkEnd[slot]!;
    if (!(t >= s && t < e)) {
      io[2] = 0;
      return;
    }
    const u = (t - s) / (e - s);
    const cf = p.closeFraction;
    if (u < cf) {
      const from = state.blinkFrom[slot]!;
      const v = u / cf;
      io[2] = from + (1 - from) * (v * v * (3 - 2 * v));
      return;
    }
    const v = (u - cf) / (1 - cf);
    io[2] = 1 - v * v * (3 - 2 * v);
  }

  /**
   * Starts due blinks of `slot` and sets its lid for the end of the step at `time`. Emits a
   * `blink` event for each blink started when `emit` is true (subjects, or everyone if configured).
   */
  update(world: World, state: RealisationState, slot: number, time: number, p: RealisationParams, emit: boolean, events: EventBus): void {
    this.io[0] = time;
    this.updateFromIo(world, state, slot, p, emit, events);
  }

  /** `update` for the step time in `io[0]` (set once per step by the system). */
  updateFromIo(world: World, state: RealisationState, slot: number, p: RealisationParams, emit: boolean, events: EventBus): void {
    const io = this.io;
    const time = io[0]!;
    const pending = state.pendingBlinkAt[slot]!;
    if (pending >= 0 && time >= pending) {
      state.pendingBlinkAt[slot] = NO_PENDING_S;
      const busy = pending < state.blinkEnd[slot]! && pending >= state.blinkStart[slot]!;
      // Lids already closing for this shift (a blink began at most leadS earlier): it covers the shift.
      if (!(busy && state.blinkStart[slot]! >= pending - p.blinkLeadS)) this.start(world, state, slot, pending, 'gaze-shift', p, emit, events);
    }
    const due = state.nextSpontaneousAt[slot]!;
    if (time >= due) {
      const end = state.blinkEnd[slot]!;
      if (end <= time) {
        this.start(world, state, slot, due > end ? due : end, 'spontaneous', p, emit, events);
        {
          const next = drawInterBlinkInterval(state.blinkRng[slot]!, p.spontaneousMeanS, p.refractoryS);
          state.nextSpontaneousAt[slot] = next >= NEVER_S ? NEVER_S : due + next;
        }
      }
    }
    // The lid at `time` (lidFromIo inlined: the common case, no blink, is two comparisons).
    const s = state.blinkStart[slot]!;
    const e = state.blinkEnd[slot]!;
    if (!(time >= s && time < e)) {
      world.lid[slot] = 0;
      return;
    }
    io[1] = time;
    this.lidFromIo(state, slot, p);
    world.lid[slot] = io[2]!;
  }

  /** First spontaneous blink of a person first seen at `time`: a random phase of one interval. */
  initSpontaneous(state: RealisationState, slot: number, time: number, p: RealisationParams): void {
    const rng = state.blinkRng[slot]!;
    const phase = rng.next();
    const interval = drawInterBlinkInterval(rng, p.spontaneousMeanS, p.refractoryS);
    state.nextSpontaneousAt[slot] = interval >= NEVER_S ? NEVER_S : time + phase * interval;
  }

  /** Starts a blink at `t0` (rare: a few per person per minute); its event is built only while someone listens. */
  private start(world: World, state: RealisationState, slot: number, t0: number, cause: BlinkCause, p: RealisationParams, emit: boolean, events: EventBus): void {
    const rng: Rng = state.blinkRng[slot]!;
    const from = this.lidAt(state, slot, t0, p);
    const end = t0 + uniform(rng, p.blinkMinS, p.blinkMaxS);
    state.blinkStart[slot] = t0;
    state.blinkEnd[slot] = end;
    state.blinkFrom[slot] = from;
    if (emit && events.size > 0) events.emit({ type: 'blink', blink: { agent: world.uid[slot]!, start: t0, end, cause } });
  }
}
