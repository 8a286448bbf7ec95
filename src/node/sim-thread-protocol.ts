import type { PerceivedBatchArrays } from '../sim/attention/perceived-batch';
import type { PerceptionParams } from '../sim/attention/potential-targets';
import type { SimConfig } from '../sim/config/config-schema';

/**
 * Slots of the control array (an Int32Array over a SharedArrayBuffer) that SimThread and its
 * worker (sim-worker.ts) share. The main thread writes a task (TASK: perceive or realise) and its
 * inputs, then bumps GEN. Perception: the worker perceives job after job, raising DONE after each.
 * Realisation: it realises the subjects from RFROM on and sets RDONE.
 */
export const Ctrl = {
  /** Step generation: bumped by the main thread to start a task. */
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
  /** 1: the worker failed (it does nothing more). */
  failed: 6,
  /** Entries a job needed beyond the batch's capacity (the main thread grows it). */
  need: 7,
  /** Task of the current generation: Task.perceive or Task.realise. */
  task: 8,
  /** Realisation: first slot of the subjects to realise. */
  rfrom: 9,
  /** Realisation: 1 to record the blinks started (someone listens to events). */
  rrecord: 10,
  /** Realisation: 1 once done. */
  rdone: 11,
  /** Realisation: blinks recorded (BlinkSink quadruples in the blink buffer). */
  rblinks: 12,
  size: 13,
} as const;

export const Task = { perceive: 1, realise: 2 } as const;

/** Slots of the control array of doubles: the realisation's step time and dt, seconds. */
export const CtrlF = { time: 0, dt: 1, size: 2 } as const;

/** Messages from the main thread, read by the worker before a generation's task. */
export type ToWorker =
  | { type: 'world'; arrays: Record<string, ArrayBufferView> }
  | { type: 'params'; params: PerceptionParams }
  | { type: 'jobs'; jobs: Int32Array }
  | { type: 'batch'; arrays: PerceivedBatchArrays }
  | { type: 'realisation-state'; arrays: Record<string, ArrayBufferView>; capacity: number }
  | { type: 'config'; config: SimConfig }
  | { type: 'blinks'; records: Float64Array<ArrayBufferLike> };
