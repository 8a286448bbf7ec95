import type { PerceivedBatchArrays } from '../sim/attention/perceived-batch';
import type { PerceptionParams } from '../sim/attention/potential-targets';

/**
 * Slots of the control array (an Int32Array over a SharedArrayBuffer) that PerceptionThread and
 * its worker (perception-worker.ts) share: the main thread writes a step's jobs, then bumps GEN;
 * the worker perceives job after job, raising DONE after each.
 */
export const Ctrl = {
  /** Step generation: bumped by the main thread to start a step's jobs. */
  gen: 0,
  /** Jobs of the current generation. */
  jobs: 1,
  /** Jobs done (written by the worker, one by one). */
  done: 2,
  /** World.count and World.capacity for this generation. */
  count: 3,
  capacity: 4,
  /** 1: the worker is to exit. */
  stop: 5,
  /** 1: the worker failed (it perceives nothing more). */
  failed: 6,
  /** Entries a job needed beyond the batch's capacity (the main thread grows it). */
  need: 7,
  size: 8,
} as const;

/** Messages from the main thread, read by the worker before a generation's jobs. */
export type ToWorker =
  | { type: 'world'; arrays: Record<string, ArrayBufferView> }
  | { type: 'params'; params: PerceptionParams }
  | { type: 'jobs'; jobs: Int32Array }
  | { type: 'batch'; arrays: PerceivedBatchArrays };
