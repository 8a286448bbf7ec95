/**
 * The simulation's second thread in node (the machine's second core): a worker thread that is
 * both the PerceptionOffload (part of each step's perception) and the RealisationOffload (the
 * subjects in the upper slots of each step's realisation). The world's arrays and the
 * realisation state live in SharedArrayBuffers (World { shared: true }); tasks go through a
 * shared control array, perceived sets come back in a shared PerceivedBatch, blinks in a shared
 * record buffer; the worker is sim-worker.ts. Waiting uses Atomics.wait, so this runs in node (the
 * CLI, the bench, tests), not on a browser's main thread.
 * If the worker fails or stops answering in perception, every tick perceives on the main thread
 * again (same results, only slower), with one line on stderr. In realisation it writes state, so
 * a failure there fails the step (finishRealisation throws, as the same code would have on the
 * main thread); later steps realise on the main thread.
 */
import { MessageChannel, Worker, type MessagePort } from 'node:worker_threads';
import { PerceivedBatch } from '../sim/attention/perceived-batch';
import type { PerceivedSet, PerceptionParams } from '../sim/attention/potential-targets';
import type { PerceptionOffload } from '../sim/behaviour/perception-offload';
import type { SimConfig } from '../sim/config/config-schema';
import type { BlinkSink, RealisationOffload } from '../sim/realisation/realisation-offload';
import type { RealisationState } from '../sim/realisation/realisation-state';
import { typedArrayFields, type World } from '../sim/world/world';
import { Ctrl, CtrlF, Task, type ToWorker } from './sim-thread-protocol';

/** How long a task may take before the worker counts as lost, milliseconds. */
const JOB_TIMEOUT_MS = 10000;

export class SimThread implements PerceptionOffload, RealisationOffload {
  private readonly worker: Worker;
  private readonly port: MessagePort;
  private readonly ctrl = new Int32Array(new SharedArrayBuffer(4 * Ctrl.size));
  private readonly ctrlF = new Float64Array(new SharedArrayBuffer(8 * CtrlF.size));
  private jobs: Int32Array;
  private batch: PerceivedBatch;
  private world: World | null = null;
  private worldGeneration = -1;
  private params: PerceptionParams | null = null;
  private state: RealisationState | null = null;
  private stateGeneration = -1;
  private config: SimConfig | null = null;
  /** Blinks the worker records: BlinkSink quadruples (agent, start, end, cause). */
  private blinks: Float64Array<ArrayBufferLike> = new Float64Array(0);
  private running = 0;
  private realising = false;
  private dead = false;

  /**
   * `capacity`: the jobs and perceived entries a step holds at first (they grow when a step needs
   * more; a job that did not fit is perceived on the main thread that step).
   */
  constructor(capacity: { jobs?: number; entries?: number } = {}) {
    this.jobs = new Int32Array(new SharedArrayBuffer(4 * (capacity.jobs ?? 512)));
    this.batch = PerceivedBatch.create(capacity.jobs ?? 512, capacity.entries ?? 1 << 16, true);
    const { port1, port2 } = new MessageChannel();
    this.port = port1;
    this.worker = new Worker(new URL('./sim-worker-boot.mjs', import.meta.url), {
      workerData: { ctrl: this.ctrl, ctrlF: this.ctrlF, port: port2 },
      transferList: [port2],
    });
    this.worker.unref();
    this.worker.on('error', (e) => this.lose(`simulation thread: ${e.message}`));
    this.post({ type: 'jobs', jobs: this.jobs });
    this.post({ type: 'batch', arrays: this.batch.a });
  }

  start(world: World, params: PerceptionParams, slots: Int32Array, n: number): boolean {
    if (this.dead || !world.shared || n <= 0 || !this.idle()) return false;
    const c = this.ctrl;
    if (n > this.jobs.length) {
      this.jobs = new Int32Array(new SharedArrayBuffer(4 * Math.max(n, 2 * this.jobs.length)));
      this.post({ type: 'jobs', jobs: this.jobs });
    }
    const need = Atomics.load(c, Ctrl.need);
    if (need > 0 || n > this.batch.jobCapacity) {
      this.batch = PerceivedBatch.create(Math.max(n, 2 * this.batch.jobCapacity), 2 * (this.batch.entryCapacity + need), true);
      this.post({ type: 'batch', arrays: this.batch.a });
      Atomics.store(c, Ctrl.need, 0);
    }
    this.syncWorld(world);
    if (params !== this.params) {
      this.post({ type: 'params', params });
      this.params = params;
    }
    for (let j = 0; j < n; j++) this.jobs[j] = slots[j]!;
    Atomics.store(c, Ctrl.jobs, n);
    Atomics.store(c, Ctrl.done, 0);
    this.running = n;
    this.go(Task.perceive);
    return true;
  }

  startRealisation(world: World, state: RealisationState, config: SimConfig, time: number, dt: number, from: number, record: boolean): boolean {
    if (this.dead || !world.shared || !state.shared || from >= world.count || !this.idle()) return false;
    const c = this.ctrl;
    this.syncWorld(world);
    if (state !== this.state || state.generation !== this.stateGeneration) {
      this.post({ type: 'realisation-state', arrays: typedArrayFields(state), capacity: state.capacity });
      this.state = state;
      this.stateGeneration = state.generation;
    }
    if (config !== this.config) {
      this.post({ type: 'config', config });
      this.config = config;
    }
    // At most two blinks start per person and step (a gaze-evoked one and a spontaneous one).
    const need = 4 * 2 * (world.count - from);
    if (this.blinks.length < need) {
      this.blinks = new Float64Array(new SharedArrayBuffer(8 * Math.max(need, 2 * this.blinks.length)));
      this.post({ type: 'blinks', records: this.blinks });
    }
    this.ctrlF[CtrlF.time] = time;
    this.ctrlF[CtrlF.dt] = dt;
    Atomics.store(c, Ctrl.rfrom, from);
    Atomics.store(c, Ctrl.rrecord, record ? 1 : 0);
    Atomics.store(c, Ctrl.rdone, 0);
    this.realising = true;
    this.go(Task.realise);
    return true;
  }

  finishRealisation(sink: BlinkSink): void {
    if (!this.realising) return;
    this.realising = false;
    if (!this.waitFor(Ctrl.rdone, 1, 'realising on the main thread from the next step')) {
      throw new Error('the realisation thread failed or gave no answer (see stderr); the step is lost');
    }
    const b = this.blinks;
    const n = Atomics.load(this.ctrl, Ctrl.rblinks);
    for (let i = 0; i < n; i++) sink(b[4 * i]!, b[4 * i + 1]!, b[4 * i + 2]!, b[4 * i + 3]!);
  }

  take(j: number, out: PerceivedSet): boolean {
    if (this.dead || j >= this.running || !this.waitFor(Ctrl.done, j + 1, 'perceiving on the main thread')) return false;
    return this.batch.take(j, out);
  }

  finish(): void {
    if (this.running > 0 && !this.dead) this.waitFor(Ctrl.done, this.running, 'perceiving on the main thread');
    this.running = 0;
  }

  dispose(): void {
    this.dead = true;
    Atomics.store(this.ctrl, Ctrl.stop, 1);
    Atomics.add(this.ctrl, Ctrl.gen, 1);
    Atomics.notify(this.ctrl, Ctrl.gen);
    void this.worker.terminate();
    this.port.close();
  }

  /** Whether the worker is free for a new task: the last perception waited for, and the worker not failed. */
  private idle(): boolean {
    this.finish();
    if (Atomics.load(this.ctrl, Ctrl.failed) === 1) {
      this.lose('simulation thread failed; working on the main thread');
      return false;
    }
    return !this.dead;
  }

  /**
   * Waits until ctrl[at] >= value (the worker raises DONE job by job, RDONE once); false, and the
   * thread given up (`then` says what happens instead, on stderr), if it failed or timed out.
   */
  private waitFor(at: number, value: number, then: string): boolean {
    const c = this.ctrl;
    let v = Atomics.load(c, at);
    let waited = 0;
    while (v < value) {
      if (Atomics.wait(c, at, v, 50) === 'timed-out') waited += 50;
      v = Atomics.load(c, at);
      if (waited >= JOB_TIMEOUT_MS && v < value) {
        this.lose(`simulation thread gave no answer in ${JOB_TIMEOUT_MS / 1000} s; ${then}`);
        return false;
      }
    }
    if (Atomics.load(c, Ctrl.failed) === 1) {
      this.lose(`simulation thread failed; ${then}`);
      return false;
    }
    return true;
  }

  /** Hands the worker the world's arrays if they were replaced, and this task's count and capacity. */
  private syncWorld(world: World): void {
    if (world !== this.world || world.generation !== this.worldGeneration) {
      this.post({ type: 'world', arrays: typedArrayFields(world) });
      this.world = world;
      this.worldGeneration = world.generation;
    }
    Atomics.store(this.ctrl, Ctrl.count, world.count);
    Atomics.store(this.ctrl, Ctrl.capacity, world.capacity);
  }

  /** Starts `task` (its inputs written): a new generation. */
  private go(task: number): void {
    Atomics.store(this.ctrl, Ctrl.task, task);
    Atomics.add(this.ctrl, Ctrl.gen, 1);
    Atomics.notify(this.ctrl, Ctrl.gen);
  }

  private post(m: ToWorker): void {
    this.port.postMessage(m);
  }

  private lose(why: string): void {
    if (this.dead) return;
    this.dead = true;
    this.running = 0;
    process.stderr.write(`${why}\n`);
  }
}

/** Simulation options that put one new SimThread to work for both perception and realisation. */
export function simThreadOptions(): { perceptionOffload: SimThread; realisationOffload: SimThread } {
  const t = new SimThread();
  return { perceptionOffload: t, realisationOffload: t };
}
