/**
 * Soak runner (issue 9), run by tests/reliability/soak.test.ts in a child process with
 * `node --expose-gc --import tsx`: one simulated hour of a crowd of about 1,000 people, headless,
 * the trace streamed as NDJSON (src/trace TraceRecorder with a sink) to a file through small
 * synchronous writes, memory sampled after a full GC every 5 simulated minutes, the world's
 * arrays scanned for NaN/Infinity every simulated minute (systems' private state: see the strict
 * test in config-properties.test.ts). Prints one JSON report on stdout.
 *
 * Usage: node --expose-gc --import tsx tests/reliability/soak-run.ts '<json options>'
 * Options: { out, seconds, stepHz, scene, scale, subjects, sampleHz, grid }.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { defaultConfig } from '../../src/sim/config/defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { UniformGrid } from '../../src/sim/spatial/uniform-grid';
import { Flag } from '../../src/sim/world/world';
import { TraceRecorder } from '../../src/trace/trace-recorder';
import { assertSimFinite } from './sim-checks';

interface SoakOptions {
  out: string;
  seconds: number;
  stepHz: number;
  scene: string;
  scale: number;
  subjects: number | null;
  sampleHz: number;
  grid: boolean;
}

const opts: SoakOptions = { out: '/tmp/soak.ndjson', seconds: 3600, stepHz: 20, scene: 'street', scale: 1, subjects: null, sampleHz: 2, grid: true, ...JSON.parse(process.argv[2] ?? '{}') };
const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) throw new Error('run with node --expose-gc');

/** A file sink: chunks are copied into a 64 kB buffer and written with writeSync when it fills (no growing string, no unbounded stream queue). */
class FileSink {
  private readonly fd: number;
  private readonly buf = Buffer.alloc(1 << 16);
  private used = 0;
  bytes = 0;
  chunks = 0;
  maxChunk = 0;
  constructor(path: string) {
    this.fd = openSync(path, 'w');
  }
  write = (s: string): void => {
    this.chunks++;
    if (s.length > this.maxChunk) this.maxChunk = s.length;
    const n = Buffer.byteLength(s);
    if (this.used + n > this.buf.length) this.flush();
    if (n > this.buf.length) {
      writeSync(this.fd, s);
    } else {
      this.buf.write(s, this.used);
      this.used += n;
    }
    this.bytes += n;
  };
  flush(): void {
    if (this.used > 0) writeSync(this.fd, this.buf, 0, this.used);
    this.used = 0;
  }
  close(): void {
    this.flush();
    closeSync(this.fd);
  }
}

const cfg = defaultConfig();
cfg.scene = opts.scene;
cfg.stepHz = opts.stepHz;
cfg.crowd.scale = opts.scale;
cfg.crowd.subjects = opts.subjects;
cfg.trace.sampleHz = opts.sampleHz;
cfg.seed = 20261214;

const t0 = performance.now();
const cpu0 = process.cpuUsage();
const sim = new Simulation(cfg, getScene(cfg.scene), opts.grid ? { index: new UniformGrid() } : {});
const sink = new FileSink(opts.out);
const rec = new TraceRecorder(sim, { sink: sink.write });

let gazeStarts = 0;
let gazeEnds = 0;
sim.on((e) => {
  if (e.type === 'gaze-start') gazeStarts++;
  else if (e.type === 'gaze-end') gazeEnds++;
});

function counts(): { live: number; people: number; subjects: number } {
  const w = sim.world;
  let live = 0, people = 0, subjects = 0;
  for (let s = 0; s < w.count; s++) {
    const f = w.flags[s]!;
    if ((f & Flag.active) === 0) continue;
    live++;
    if (f & Flag.person) people++;
    if (f & Flag.subject) subjects++;
  }
  return { live, people, subjects };
}

const samples: { simS: number; wallS: number; cpuS: number; heapMB: number; rssMB: number; bytes: number; gazes: number; people: number; subjects: number; live: number }[] = [];
const minute: { simS: number; people: number; subjects: number }[] = [];
const sample = () => {
  gc();
  const m = process.memoryUsage();
  const c = counts();
  const cu = process.cpuUsage(cpu0);
  samples.push({ simS: sim.time, wallS: (performance.now() - t0) / 1000, cpuS: (cu.user + cu.system) / 1e6, heapMB: m.heapUsed / 2 ** 20, rssMB: m.rss / 2 ** 20, bytes: sink.bytes, gazes: gazeEnds, ...c });
};

let error: string | null = null;
try {
  sample();
  const steps = Math.round(opts.seconds * cfg.stepHz);
  const perMinute = 60 * cfg.stepHz;
  const perSample = 300 * cfg.stepHz;
  for (let i = 1; i <= steps; i++) {
    sim.step();
    rec.sample();
    if (i % perMinute === 0) {
      assertSimFinite(sim, 'world');
      const c = counts();
      minute.push({ simS: sim.time, people: c.people, subjects: c.subjects });
    }
    if (i % perSample === 0) sample();
  }
  sim.finish();
  rec.end();
  assertSimFinite(sim, 'world');
} catch (e) {
  error = e instanceof Error ? (e.stack ?? e.message) : String(e);
}
sink.close();
const wallS = (performance.now() - t0) / 1000;
const cpu = process.cpuUsage(cpu0);
/** CPU seconds of this (single-threaded) run: its wall time on an otherwise idle machine, whatever else shares the cores. */
const cpuS = (cpu.user + cpu.system) / 1e6;
process.stdout.write(`${JSON.stringify({ error, options: opts, wallS, cpuS, simS: sim.time, gazeStarts, gazeEnds, bytes: sink.bytes, chunks: sink.chunks, maxChunk: sink.maxChunk, samples, minute })}\n`);
