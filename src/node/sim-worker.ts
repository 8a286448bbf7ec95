/**
 * The worker of SimThread (sim-thread.ts). It waits for a task and runs it against the shared
 * world, only while the main thread waits for it or does work that touches other data:
 * - perceive: rebuilds its own neighbour index over the world and, for each job, perceives
 *   exactly as a behaviour tick does (LayeredGrid.query within the social range, then
 *   `perceive`), storing the set in the shared batch. It only reads the world.
 * - realise: realises the subjects in the upper slots (RealisationSystem.realiseSubjects, on the
 *   main thread's shared RealisationState), recording the blinks they start for the main thread
 *   to emit. It writes only those subjects' slots.
 */
import { receiveMessageOnPort, workerData, type MessagePort } from 'node:worker_threads';
import { PerceivedBatch } from '../sim/attention/perceived-batch';
import { perceive, PerceivedSet, type PerceptionParams } from '../sim/attention/potential-targets';
import type { SimConfig } from '../sim/config/config-schema';
import { EventBus } from '../sim/events/event-bus';
import { RngStreams } from '../sim/random/rng-streams';
import { BLINK_GAZE_SHIFT, BLINK_SPONTANEOUS } from '../sim/realisation/realisation-offload';
import { RealisationState } from '../sim/realisation/realisation-state';
import { RealisationSystem } from '../sim/realisation/realisation-system';
import { LayeredGrid } from '../sim/spatial/layered-grid';
import { NeighbourBuffer } from '../sim/spatial/neighbour-index';
import { World } from '../sim/world/world';
import { Ctrl, CtrlF, Task, type ToWorker } from './sim-thread-protocol';

const { ctrl, ctrlF, port } = workerData as { ctrl: Int32Array; ctrlF: Float64Array; port: MessagePort };
const world = new World(0);
const index = new LayeredGrid();
const neighbours = new NeighbourBuffer(256);
const set = new PerceivedSet(64);
let params: PerceptionParams | null = null;
let jobs: Int32Array = new Int32Array(0);
let batch: PerceivedBatch | null = null;
let config: SimConfig | null = null;
let rstate: RealisationState | null = null;
let realisation: RealisationSystem | null = null;
let records: Float64Array<ArrayBufferLike> = new Float64Array(0);
let recorded = 0;
/** No listener: realiseSubjects builds no event. */
const silent = new EventBus();
/** One listener that writes each blink into the shared records, as BlinkSink quadruples. */
const recorder = new EventBus();
recorder.on((e) => {
  if (e.type !== 'blink') return;
  const o = 4 * recorded++;
  records[o] = e.blink.agent;
  records[o + 1] = e.blink.start;
  records[o + 2] = e.blink.end;
  records[o + 3] = e.blink.cause === 'gaze-shift' ? BLINK_GAZE_SHIFT : BLINK_SPONTANEOUS;
});

function drain(): void {
  for (;;) {
    const m = receiveMessageOnPort(port);
    if (m === undefined) return;
    const msg = m.message as ToWorker;
    if (msg.type === 'world') Object.assign(world, msg.arrays);
    else if (msg.type === 'params') params = msg.params;
    else if (msg.type === 'jobs') jobs = msg.jobs;
    else if (msg.type === 'batch') batch = new PerceivedBatch(msg.arrays);
    else if (msg.type === 'realisation-state') rstate = RealisationState.view(msg.arrays, msg.capacity);
    else if (msg.type === 'config') config = msg.config;
    else records = msg.records;
  }
}

function perceiveJobs(): void {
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
}

function realiseSubjects(): void {
  const cfg = config!;
  // The thread's own instance (controllers, scratch arrays); its streams are never drawn.
  realisation ??= new RealisationSystem({ config: cfg, rng: new RngStreams(cfg.seed), world });
  recorded = 0;
  const record = Atomics.load(ctrl, Ctrl.rrecord) === 1;
  realisation.realiseSubjects(world, rstate!, cfg, ctrlF[CtrlF.time]!, ctrlF[CtrlF.dt]!, Atomics.load(ctrl, Ctrl.rfrom), record ? recorder : silent);
  Atomics.store(ctrl, Ctrl.rblinks, recorded);
  Atomics.store(ctrl, Ctrl.rdone, 1);
  Atomics.notify(ctrl, Ctrl.rdone);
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
    if (Atomics.load(ctrl, Ctrl.task) === Task.realise) realiseSubjects();
    else perceiveJobs();
  } catch (e) {
    Atomics.store(ctrl, Ctrl.failed, 1);
    Atomics.store(ctrl, Ctrl.done, 0x7fffffff);
    Atomics.store(ctrl, Ctrl.rdone, 1);
    Atomics.notify(ctrl, Ctrl.done);
    Atomics.notify(ctrl, Ctrl.rdone);
    process.stderr.write(`simulation worker failed: ${e instanceof Error ? e.stack ?? e.message : String(e)}\n`);
    break;
  }
}
