/**
 * The worker of PerceptionThread (perception-thread.ts): waits for a step's jobs, rebuilds its own
 * neighbour index over the shared world, and for each job perceives exactly as a behaviour tick
 * does (LayeredGrid.query within the social range, then `perceive`), storing the set in the shared
 * batch. It only reads the world, and only while the main thread's behaviour update waits for it.
 */
import { receiveMessageOnPort, workerData, type MessagePort } from 'node:worker_threads';
import { PerceivedBatch } from '../sim/attention/perceived-batch';
import { perceive, PerceivedSet, type PerceptionParams } from '../sim/attention/potential-targets';
import { LayeredGrid } from '../sim/spatial/layered-grid';
import { NeighbourBuffer } from '../sim/spatial/neighbour-index';
import { World } from '../sim/world/world';
import { Ctrl, type ToWorker } from './perception-protocol';

const { ctrl, port } = workerData as { ctrl: Int32Array; port: MessagePort };
const world = new World(0);
const index = new LayeredGrid();
const neighbours = new NeighbourBuffer(256);
const set = new PerceivedSet(64);
let params: PerceptionParams | null = null;
let jobs: Int32Array = new Int32Array(0);
let batch: PerceivedBatch | null = null;

function drain(): void {
  for (;;) {
    const m = receiveMessageOnPort(port);
    if (m === undefined) return;
    const msg = m.message as ToWorker;
    if (msg.type === 'world') Object.assign(world, msg.arrays);
    else if (msg.type === 'params') params = msg.params;
    else if (msg.type === 'jobs') jobs = msg.jobs;
    else batch = new PerceivedBatch(msg.arrays);
  }
}

let gen = 0;
for (;;) {
  while (Atomics.load(ctrl, Ctrl.gen) === gen) Atomics.wait(ctrl, Ctrl.gen, gen);
  gen = Atomics.load(ctrl, Ctrl.gen);
  if (Atomics.load(ctrl, Ctrl.stop) === 1) break;
  try {
    drain();
    world.count = Atomics.load(ctrl, Ctrl.count);
    world.capacity = Atomics.load(ctrl, Ctrl.capacity);
    index.rebuild(world);
    const n = Atomics.load(ctrl, Ctrl.jobs);
    const p = params!;
    const b = batch!;
    for (let j = 0; j < n; j++) {
      const s = jobs[j]!;
      index.query(world, world.posX[s]!, world.posY[s]!, p.social.rangeM, s, neighbours);
      perceive(world, s, neighbours, p, set);
      const over = b.put(j, set);
      if (over > 0) Atomics.store(ctrl, Ctrl.need, Math.max(Atomics.load(ctrl, Ctrl.need), over));
      Atomics.store(ctrl, Ctrl.done, j + 1);
      Atomics.notify(ctrl, Ctrl.done);
    }
  } catch (e) {
    Atomics.store(ctrl, Ctrl.failed, 1);
    Atomics.store(ctrl, Ctrl.done, 0x7fffffff);
    Atomics.notify(ctrl, Ctrl.done);
    process.stderr.write(`perception worker failed: ${e instanceof Error ? e.stack ?? e.message : String(e)}\n`);
    break;
  }
}
