/**
 * `npm run bench [-- --workload perception|full|all] [--agents N[,N...]] [--json]`
 *
 * Prints, for 1,000, 10,000 and 100,000 agents (or the N given), the standard perception
 * workload's median ms per step on the grid and for the O(n^2) reference (up to
 * --reference-max agents), their ratio, and the full simulation's median ms per 60 Hz step, with
 * heap used, heap growth over many steps and pairs per agent (so that the work is seen to be
 * the same). With --json, one JSON object per line. Benchmarks, not tests: nothing here asserts.
 *
 * Timing: a warm-up, then timed steps, each timed alone with performance.now, at least --steps of
 * them and for at least --min-seconds of wall time; the median is reported (the machine is shared,
 * so the minimum and the 90th percentile are printed too). The time floor matters on a shared
 * virtual machine, whose speed changes in spells of a fraction of a second to a few seconds (the
 * same kernel measured 2.2 ms and 3.9 ms per step in alternate half-second windows of one
 * process): a median over 50 steps is the median of one spell, one over several seconds is the
 * typical step. The O(n^2) reference's steps are spread evenly through the same window, one
 * between every few grid steps, so that the ratio compares the two under the same conditions.
 * Heap: process.memoryUsage().heapUsed after global.gc() (run with --expose-gc, as `npm run
 * bench` does), before and after --heap-steps more steps. A flat heap can hide short-lived garbage,
 * so the bytes allocated per step are printed too (see allocatedPerCall). Both are the main thread's:
 * with --threads 2 (the default) the full workload also runs a second thread (SimThread, for part
 * of the perception and realisation), whose heap is its own and whose shared arrays (the world,
 * the realisation state) live outside any heap.
 */
import { getHeapStatistics } from 'node:v8';
import { parseArgs, usageText, UsageError, type OptionSpec } from './cli-args';
import { FullWorkload } from '../bench/full-workload';
import { PerceptionWorkload } from '../bench/perception-workload';
import { PAIR_CLASSES } from '../bench/pair-classification';

const SPEC: Record<string, OptionSpec> = {
  workload: { type: 'string', choices: ['perception', 'full', 'all'], describe: 'which workload to run (default all)' },
  agents: { type: 'string', describe: 'agents (perception) or people (full; see --size): one number or a comma list, each 1..1000000 (default 1000,10000,100000)' },
  size: { type: 'string', choices: ['people', 'subjects'], describe: 'what N counts in the full workload: people (subjects + passers-by, the default) or subjects' },
  json: { type: 'boolean', describe: 'one JSON object per line instead of a table' },
  steps: { type: 'number', integer: true, min: 5, max: 100000, describe: 'least timed steps per measurement (default 50 perception; full 60, 20 from 50,000 people)' },
  'min-seconds': { type: 'number', min: 0, max: 600, describe: 'the timed steps of the whole step go on until this much wall time has passed too (default 3; at most 20,000 steps): the median then spans the machine\'s slow and fast spells' },
  warmup: { type: 'number', integer: true, min: 0, max: 100000, describe: 'untimed steps first (default 30 perception; full 120, 20 from 50,000 subjects)' },
  'heap-steps': { type: 'number', integer: true, min: 0, max: 1000000, describe: 'further steps over which heap growth is measured (default 1000; 300 perception and 60 full from 50,000; the issue\'s target is 10000)' },
  'reference-max': { type: 'number', integer: true, min: 0, max: 100000, describe: 'largest N for the O(n^2) reference (default 10000)' },
  'reference-steps': { type: 'number', integer: true, min: 1, max: 10000, describe: 'timed steps of the reference (default 10)' },
  seed: { type: 'number', integer: true, min: 0, max: 4294967295, describe: 'seed (default 1)' },
  scene: { type: 'string', describe: 'scene of the full workload (default street)' },
  threads: { type: 'number', integer: true, min: 1, max: 2, describe: 'threads of the full workload: 2 (default) perceives and realises part of each step on a second core (the run is the same), 1 runs on one' },
  help: { type: 'boolean', describe: 'this text' },
};

interface Stats {
  median: number;
  min: number;
  p90: number;
}

function stats(samples: number[]): Stats {
  const s = samples.slice().sort((a, b) => a - b);
  const at = (q: number) => s[Math.min(s.length - 1, Math.floor(q * s.length))]!;
  const median = s.length % 2 === 1 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
  return { median, min: s[0]!, p90: at(0.9) };
}

const gc = (globalThis as { gc?: () => void }).gc;

function heapUsed(): number {
  if (gc) {
    gc();
    gc();
  }
  return process.memoryUsage().heapUsed;
}

/** The most steps over which allocation per step is measured. */
const ALLOC_STEPS = 200;

/**
 * Bytes allocated on the JS heap by one call of `fn`: the median, over `calls` calls, of the rise
 * of V8's used heap size across the call, less the median rise across no call at all (what
 * reading the heap size allocates). A call during which a garbage collection ran shows a fall and
 * is left out. Typed-array contents live outside the JS heap: what this counts is objects, arrays,
 * strings and the boxed doubles V8 makes where a number leaves optimised code.
 */
function allocatedPerCall(calls: number, fn: () => void): number {
  const base: number[] = [];
  const rise: number[] = [];
  for (let i = 0; i < calls; i++) {
    const a = getHeapStatistics().used_heap_size;
    const b = getHeapStatistics().used_heap_size;
    fn();
    const c = getHeapStatistics().used_heap_size;
    if (b >= a) base.push(b - a);
    if (c >= b) rise.push(c - b);
  }
  if (rise.length === 0 || base.length === 0) return 0;
  return Math.max(0, stats(rise).median - stats(base).median);
}

/**
 * Process CPU time (user + system) per call of the last timed loop: on a shared machine the wall
 * clock includes time the process waited for a core, the CPU time does not.
 */
let lastCpuMsPerCall = 0;

/** The most timed steps a --min-seconds window takes beyond --steps (a tiny N would otherwise take millions). */
const MAX_WINDOW_STEPS = 20000;

/** Times `steps` calls of `fn` one by one, in wall-clock ms (no time floor). */
function time(steps: number, fn: () => void): number[] {
  return timeWindow(steps, 0, fn);
}

/**
 * Times `fn` call by call, at least `minSteps` calls and until `minMs` of wall time have passed
 * (the time floor stops at MAX_WINDOW_STEPS calls), and returns the samples. With `other`, also
 * makes `other.steps` calls of `other.fn` (which times itself), spread evenly through the window:
 * `minSteps` and `minMs` are split into that many rounds, each one call of `other.fn` and then its
 * share of `fn`. `lastCpuMsPerCall` is that of `fn` alone.
 */
function timeWindow(minSteps: number, minMs: number, fn: () => void, other?: { steps: number; fn: () => void }): number[] {
  const rounds = other ? other.steps : 1;
  const stepsPerRound = Math.ceil(minSteps / rounds);
  const msPerRound = minMs / rounds;
  const maxPerRound = Math.ceil(Math.max(MAX_WINDOW_STEPS, minSteps) / rounds);
  const samples: number[] = [];
  let cpuUs = 0;
  for (let r = 0; r < rounds; r++) {
    other?.fn();
    const c0 = process.cpuUsage();
    const start = performance.now();
    let k = 0;
    while (k < maxPerRound && (k < stepsPerRound || performance.now() - start < msPerRound)) {
      const t0 = performance.now();
      fn();
      samples.push(performance.now() - t0);
      k++;
    }
    const c = process.cpuUsage(c0);
    cpuUs += c.user + c.system;
  }
  lastCpuMsPerCall = cpuUs / 1000 / samples.length;
  return samples;
}

const r3 = (v: number) => Math.round(v * 1000) / 1000;
const mb = (b: number) => Math.round((b / 1048576) * 100) / 100;

type Row = Record<string, string | number | boolean | null>;

function runPerception(n: number, o: Options): Row {
  const w = new PerceptionWorkload(n, o.seed);
  let pairs = 0;
  const step = () => {
    w.move();
    pairs = w.perceiveGrid();
  };
  for (let i = 0; i < o.warmup; i++) step();
  // Whole step (motion, grid rebuild, all-pairs perception), with the reference's steps spread
  // through the same window (each on the state the grid has just classified; it does not move
  // anyone, so the grid's run is unchanged), then the parts alone.
  const withReference = n <= o.referenceMax;
  let refAgreed = 0;
  let refCpuUs = 0;
  const refStep = (): number => {
    // Checked against the grid's classification of the same state (the grid's last step).
    const gridPairsNow = pairs;
    const gridCountsNow = w.counts.slice();
    const c0 = process.cpuUsage();
    const t0 = performance.now();
    const rp = w.perceiveReference();
    const dt = performance.now() - t0;
    const c = process.cpuUsage(c0);
    refCpuUs += c.user + c.system;
    if (rp === gridPairsNow && sameCounts(w.counts, gridCountsNow)) refAgreed++;
    return dt;
  };
  step();
  if (withReference) w.perceiveReference();
  const refTimes: number[] = [];
  const window = timeWindow(o.steps, o.minSeconds * 1000, step, withReference ? { steps: o.referenceSteps, fn: () => { refTimes.push(refStep()); } } : undefined);
  const total = stats(window);
  const totalCpu = lastCpuMsPerCall;
  const perception = stats(time(o.steps, () => { pairs = w.perceiveGrid(); }));
  const rebuild = stats(time(o.steps, () => w.grid.rebuild(w.world)));
  const gridPairs = pairs;
  const gridCounts = w.counts.slice();
  // The generic path any system uses: one grid query per agent, then classify.
  for (let i = 0; i < 3; i++) w.perceiveIndex();
  const query = stats(time(Math.max(5, Math.floor(o.steps / 5)), () => { pairs = w.perceiveIndex(); }));
  const queryAgrees = pairs === gridPairs && sameCounts(w.counts, gridCounts);

  const reference: Stats | null = withReference ? stats(refTimes) : null;
  const referenceAgrees: boolean | null = withReference ? refAgreed === o.referenceSteps : null;
  const referenceCpu = withReference ? refCpuUs / 1000 / o.referenceSteps : 0;

  const heapBefore = heapUsed();
  const heapSteps = o.heapSteps ?? (n >= 50000 ? 300 : 1000);
  for (let i = 0; i < heapSteps; i++) step();
  const heapAfter = heapUsed();
  const allocBytes = allocatedPerCall(Math.min(ALLOC_STEPS, Math.max(heapSteps, 20)), step);
  return {
    workload: 'perception',
    agents: n,
    steps: window.length,
    msPerStepMedian: r3(total.median),
    msPerStepMin: r3(total.min),
    msPerStepP90: r3(total.p90),
    cpuMsPerStepMean: r3(totalCpu),
    perceptionMsMedian: r3(perception.median),
    gridRebuildMsMedian: r3(rebuild.median),
    gridQueryMsPerStepMedian: r3(query.median),
    referenceMsPerStepMedian: reference ? r3(reference.median) : null,
    referenceCpuMsPerStepMean: reference ? r3(referenceCpu) : null,
    referenceSteps: reference ? o.referenceSteps : null,
    speedup: reference ? Math.round((reference.median / total.median) * 10) / 10 : null,
    pairsPerAgent: Math.round((gridPairs / n) * 1000) / 1000,
    referenceAgrees,
    queryAgrees,
    cellM: r3(w.grid.cellM),
    heapUsedMB: mb(heapAfter),
    heapSteps,
    heapGrowthKB: Math.round((heapAfter - heapBefore) / 1024),
    allocatedKBPerStep: Math.round(allocBytes / 102.4) / 10,
  };
}

function sameCounts(a: Int32Array, b: Int32Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function runFull(n: number, o: Options): Row {
  const t0 = performance.now();
  const subjects = o.size === 'people' ? FullWorkload.subjectsForPeople(n, o.scene) : n;
  const w = new FullWorkload(subjects, o.seed, { scene: o.scene, threads: o.threads });
  const buildMs = performance.now() - t0;
  const step = () => w.step();
  // Large crowds take a large part of a second a step: fewer steps by default.
  const big = subjects >= 50000 || (o.size === 'people' && n >= 50000);
  const warmup = o.fullWarmup ?? (big ? 20 : 120);
  const steps = o.fullSteps ?? (big ? 20 : 60);
  const heapSteps = o.heapSteps ?? (big ? 60 : 1000);
  for (let i = 0; i < warmup; i++) step();
  const timed = timeWindow(steps, o.minSeconds * 1000, step);
  const s = stats(timed);
  const cpu = lastCpuMsPerCall;
  const pop = w.people();
  const heapBefore = heapUsed();
  for (let i = 0; i < heapSteps; i++) step();
  const heapAfter = heapUsed();
  const allocBytes = allocatedPerCall(Math.min(ALLOC_STEPS, Math.max(heapSteps, 20)), step);
  w.dispose();
  return {
    workload: 'full',
    scene: w.scene,
    agents: n,
    size: o.size,
    threads: o.threads,
    people: pop.people,
    subjects: pop.subjects,
    entities: pop.entities,
    steps: timed.length,
    msPerStepMedian: r3(s.median),
    msPerStepMin: r3(s.min),
    msPerStepP90: r3(s.p90),
    cpuMsPerStepMean: r3(cpu),
    usPerPersonMedian: pop.people > 0 ? r3((s.median * 1000) / pop.people) : null,
    pairsPerAgent: null,
    referenceMsPerStepMedian: null,
    buildMs: Math.round(buildMs),
    heapUsedMB: mb(heapAfter),
    heapSteps,
    heapGrowthKB: Math.round((heapAfter - heapBefore) / 1024),
    allocatedKBPerStep: Math.round(allocBytes / 102.4) / 10,
  };
}

interface Options {
  workloads: ('perception' | 'full')[];
  agents: number[];
  json: boolean;
  steps: number;
  warmup: number;
  /** Undefined: chosen by the size of the run. */
  fullSteps: number | undefined;
  fullWarmup: number | undefined;
  heapSteps: number | undefined;
  referenceMax: number;
  referenceSteps: number;
  /** Least wall time of the timed steps, seconds. */
  minSeconds: number;
  seed: number;
  scene: string;
  /** What N counts in the full workload. */
  size: 'people' | 'subjects';
  threads: 1 | 2;
}

function parseAgents(raw: string | undefined): number[] {
  if (raw === undefined) return [1000, 10000, 100000];
  const parts = raw.split(',');
  return parts.map((p) => {
    const t = p.trim();
    const v = t === '' ? NaN : Number(t);
    if (!Number.isInteger(v) || v < 1 || v > 1000000) throw new UsageError(`--agents "${raw}": "${p}" is not a whole number from 1 to 1000000; expected N or N,N,...`);
    return v;
  });
}

function options(argv: string[]): Options | null {
  const { options: o } = parseArgs(argv, SPEC);
  if (o.help === true) return null;
  const wl = (o.workload as string | undefined) ?? 'all';
  return {
    workloads: wl === 'all' ? ['perception', 'full'] : [wl as 'perception' | 'full'],
    agents: parseAgents(o.agents as string | undefined),
    json: o.json === true,
    steps: (o.steps as number | undefined) ?? 50,
    warmup: (o.warmup as number | undefined) ?? 30,
    fullSteps: o.steps as number | undefined,
    fullWarmup: o.warmup as number | undefined,
    heapSteps: o['heap-steps'] as number | undefined,
    referenceMax: (o['reference-max'] as number | undefined) ?? 10000,
    referenceSteps: (o['reference-steps'] as number | undefined) ?? 10,
    minSeconds: (o['min-seconds'] as number | undefined) ?? 3,
    seed: (o.seed as number | undefined) ?? 1,
    scene: (o.scene as string | undefined) ?? 'street',
    size: (o.size as 'people' | 'subjects' | undefined) ?? 'people',
    threads: ((o.threads as number | undefined) ?? 2) === 1 ? 1 : 2,
  };
}

const COLUMNS: [string, string][] = [
  ['workload', 'workload'],
  ['agents', 'N'],
  ['people', 'people'],
  ['subjects', 'subjects'],
  ['threads', 'threads'],
  ['msPerStepMedian', 'ms/step'],
  ['msPerStepMin', 'min'],
  ['msPerStepP90', 'p90'],
  ['cpuMsPerStepMean', 'cpu ms'],
  ['perceptionMsMedian', 'percept'],
  ['gridQueryMsPerStepMedian', 'query-path'],
  ['referenceMsPerStepMedian', 'O(n^2) ref'],
  ['speedup', 'x faster'],
  ['usPerPersonMedian', 'us/person'],
  ['pairsPerAgent', 'pairs/agent'],
  ['heapUsedMB', 'heap MB'],
  ['heapGrowthKB', 'growth KB'],
  ['heapSteps', 'over steps'],
  ['allocatedKBPerStep', 'alloc KB/step'],
];

function printTable(rows: Row[]): void {
  const cells = rows.map((r) => COLUMNS.map(([k]) => (r[k] === null || r[k] === undefined ? '-' : String(r[k]))));
  const widths = COLUMNS.map(([, h], i) => Math.max(h.length, ...cells.map((c) => c[i]!.length)));
  const line = (vals: string[]) => vals.map((v, i) => (i === 0 ? v.padEnd(widths[i]!) : v.padStart(widths[i]!))).join('  ');
  process.stdout.write(`${line(COLUMNS.map(([, h]) => h))}\n`);
  for (const c of cells) process.stdout.write(`${line(c)}\n`);
}

function main(argv: string[]): number {
  let o: Options | null;
  try {
    o = options(argv);
  } catch (e) {
    if (e instanceof UsageError) {
      process.stderr.write(`bench: ${e.message}\n${usageText('npm run bench -- [options]', SPEC)}\n`);
      return 2;
    }
    throw e;
  }
  if (!o) {
    process.stdout.write(`${usageText('npm run bench -- [options]', SPEC)}\n`);
    return 0;
  }
  if (!gc) process.stderr.write('bench: global.gc is not exposed (run with --expose-gc, as `npm run bench` does); heap figures include garbage\n');
  const rows: Row[] = [];
  for (const wl of o.workloads) {
    for (const n of o.agents) {
      if (!o.json) process.stderr.write(`bench: ${wl} N=${n} ...\n`);
      const row = wl === 'perception' ? runPerception(n, o) : runFull(n, o);
      rows.push(row);
      if (o.json) process.stdout.write(`${JSON.stringify(row)}\n`);
    }
  }
  const full = rows.filter((r) => r.workload === 'full' && typeof r.usPerPersonMedian === 'number');
  if (full.length >= 2) {
    // The scaling target: cost per person from the smallest to the largest crowd.
    const a = full[0]!, b = full[full.length - 1]!;
    const growth = r3((b.usPerPersonMedian as number) / (a.usPerPersonMedian as number));
    const summary = { workload: 'full-scaling', fromPeople: a.people, toPeople: b.people, usPerPersonFrom: a.usPerPersonMedian, usPerPersonTo: b.usPerPersonMedian, costPerPersonGrowth: growth };
    rows.push(summary);
    if (o.json) process.stdout.write(`${JSON.stringify(summary)}\n`);
  }
  if (!o.json) {
    printTable(rows.filter((r) => r.workload !== 'full-scaling'));
    const sc = rows.find((r) => r.workload === 'full-scaling');
    if (sc) process.stdout.write(`\nfull: cost per person ${String(sc.usPerPersonFrom)} us at ${String(sc.fromPeople)} people -> ${String(sc.usPerPersonTo)} us at ${String(sc.toPeople)} people: x${String(sc.costPerPersonGrowth)}\n`);
    process.stdout.write(`\nperception: N agents at 0.1/m^2, 1.3 m/s, pairs within 7.6 m classified into ${PAIR_CLASSES} zone x view classes (blind cones dropped); ms/step = motion + grid rebuild + all-pairs kernel; query-path = the same via NeighbourIndex.query per agent; O(n^2) ref = BruteForceIndex (N <= ${o.referenceMax}).\nfull: Simulation of scene ${o.scene} with N ${o.size === 'people' ? 'people (subjects chosen so that the planned crowd is N)' : 'subjects'} at 60 Hz, everything on; threads 2 = part of each step's perception and realisation on a second core (the run is the same to the bit). cpu ms = process CPU time per step (mean), immune to waiting for a core on a shared machine; heap after global.gc(); alloc KB/step = median JS-heap bytes allocated by one step (garbage included).\n`);
  }
  return 0;
}

process.exitCode = main(process.argv.slice(2));
