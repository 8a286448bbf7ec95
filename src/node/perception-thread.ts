/**
 * PerceptionOffload on a node worker thread (the machine's second core): the world's arrays live
 * in SharedArrayBuffers (World { shared: true }), a step's jobs go through a shared control array
 * and come back in a shared PerceivedBatch; the worker is perception-worker.ts. Waiting uses
 * Atomics.wait, so this runs in node (the CLI, the bench, tests), not on a browser's main thread.
 * If the worker fails or stops answering, every tick perceives on the main thread again (same
 * results, only slower), with one line on stderr.
 */
import { MessageChannel, Worker, type MessagePort } from 'node:worker_threads';
import { PerceivedBatch } from '../sim/attention/perceived-batch';
import type { PerceivedSet, PerceptionParams } from '../sim/attention/potential-targets';
import type { PerceptionOffload } from '../sim/behaviour/perception-offload';
import type { World } from '../sim/world/world';
import { Ctrl, type ToWorker } from './perception-protocol';

/** How long a job may take before the worker counts as lost, milliseconds. */
const JOB_TIMEOUT_MS = 10000;

export class PerceptionThread implements PerceptionOffload {
  private readonly worker: Worker;
  private readonly port: MessagePort;
  private readonly ctrl = new Int32Array(new SharedArrayBuffer(4 * Ctrl.size));
  private jobs: Int32Array;
  private batch: PerceivedBatch;
  private world: World | null = null;
  private worldGeneration = -1;
  private params: PerceptionParams | null = null;
  private running = 0;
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
    this.worker = new Worker(new URL('./perception-worker-boot.mjs', import.meta.url), {
      workerData: { ctrl: this.ctrl, port: port2 },
      transferList: [port2],
    });
    this.worker.unref();
    this.worker.on('error', (e) => this.lose(`perception thread: ${e.message}`));
    this.post({ type: 'jobs', jobs: this.jobs });
    this.post({ type: 'batch', arrays: this.batch.a });
  }

  start(world: World, params: PerceptionParams, slots: Int32Array, n: number): boolean {
    if (this.dead || !world.shared || n <= 0) return false;
    this.finish();
    const c = this.ctrl;
    if (Atomics.load(c, Ctrl.failed) === 1) {
      this.lose('perception thread failed; perceiving on the main thread');
      return false;
    }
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
    if (world !== this.world || world.generation !== this.worldGeneration) {
      const arrays: Record<string, ArrayBufferView> = {};
      for (const [k, v] of Object.entries(world)) if (ArrayBuffer.isView(v)) arrays[k] = v;
      this.post({ type: 'world', arrays });
      this.world = world;
      this.worldGeneration = world.generation;
    }
    if (params !== this.params) {
      this.post({ type: 'params', params });
      this.params = params;
    }
    for (let j = 0; j < n; j++) this.jobs[j] = slots[j]!;
    Atomics.store(c, Ctrl.count, world.count);
    Atomics.store(c, Ctrl.capacity, world.capacity);
    Atomics.store(c, Ctrl.jobs, n);
    Atomics.store(c, Ctrl.done, 0);
    this.running = n;
    Atomics.add(c, Ctrl.gen, 1);
    Atomics.notify(c, Ctrl.gen);
    return true;
  }

  take(j: number, out: PerceivedSet): boolean {
    if (this.dead || j >= this.running || !this.wait(j + 1)) return false;
    return this.batch.take(j, out);
  }

  finish(): void {
    if (this.running > 0 && !this.dead) this.wait(this.running);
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

  /** Waits until `jobs` jobs are done; false (and the thread given up) if it failed or timed out. */
  private wait(jobs: number): boolean {
    const c = this.ctrl;
    let done = Atomics.load(c, Ctrl.done);
    let waited = 0;
    while (done < jobs) {
      if (Atomics.wait(c, Ctrl.done, done, 50) === 'timed-out') waited += 50;
      done = Atomics.load(c, Ctrl.done);
      if (waited >= JOB_TIMEOUT_MS && done < jobs) {
        this.lose(`perception thread gave no answer in ${JOB_TIMEOUT_MS / 1000} s; perceiving on the main thread`);
        return false;
      }
    }
    if (Atomics.load(c, Ctrl.failed) === 1) {
      this.lose('perception thread failed; perceiving on the main thread');
      return false;
    }
    return true;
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
