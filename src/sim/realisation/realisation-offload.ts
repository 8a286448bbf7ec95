import type { SimConfig } from '../config/config-schema';
import type { World } from '../world/world';
import type { RealisationState } from './realisation-state';

/** Cause codes of a recorded blink (BlinkRecords): 0 gaze-shift, 1 spontaneous. */
export const BLINK_GAZE_SHIFT = 0;
export const BLINK_SPONTANEOUS = 1;

/** Receives one blink another thread started: the agent's uid, start and end (s), cause code. */
export type BlinkSink = (agent: number, start: number, end: number, cause: number) => void;

/**
 * Another thread that realises some of a step's subjects while RealisationSystem realises
 * everyone else (issue 8: the second core). A subject's realisation reads the world (its gaze
 * intention, position, facing) and writes only its own slot of the world's pose arrays and of
 * RealisationState, and draws only from its own blink stream (SlotTychei, in shared memory); so
 * the subjects in slots [from, count) can be realised on another thread while this one does the
 * slots below and the passers-by (whose shared ambient streams keep them here), and the run is
 * the same to the bit, as long as their blink events are emitted after this thread's (they are
 * in ascending slot order then). The node implementation is src/node/sim-thread.ts.
 */
export interface RealisationOffload {
  /**
   * Starts realising, at simulated `time` with step `dt` (s) and `config`, the subjects (Flag.subject
   * persons) in slots [from, world.count) of `world` with `state` (both shared; every such slot
   * already initialised: state.uid equals world.uid). Blinks they start are recorded when
   * `record`. False if it cannot (nothing started).
   */
  startRealisation(world: World, state: RealisationState, config: SimConfig, time: number, dt: number, from: number, record: boolean): boolean;
  /**
   * Waits until the started realisation is done and passes the blinks it recorded, in slot
   * order, to `sink`. Throws if the thread failed or gave no answer (the step fails, as it would
   * have had the same code failed here; later starts return false).
   */
  finishRealisation(sink: BlinkSink): void;
  /** Stops the thread (later starts return false). */
  dispose(): void;
}
