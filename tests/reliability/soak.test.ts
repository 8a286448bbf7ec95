import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { scanTrace, type TraceScan } from './trace-scan';

/**
 * Soak (issue 9): one simulated hour with 1,000 people, headless, in a child process started
 * with --expose-gc (tests/reliability/soak-run.ts). Cheapest honest setup: the street scene at
 * 10 steps per second (config.stepHz, the schema's minimum; the walking behaviour updates at 4 Hz
 * and people move 13 cm per step at 1.3 m/s), the crowd scaled until at least
 * 1,000 people are live, the scene's own 16 subjects running the paper's model, tracks sampled
 * at 2 Hz. The trace is streamed as NDJSON to a file while the run goes on; this test then reads
 * the file back line by line (never as one string) and checks that it is complete.
 */

const ROOT = resolve(__dirname, '../..');
const HOUR_S = 3600;
const STEP_HZ = 10;
const DT = 1 / STEP_HZ;
/** Crowd scale that puts at least 1,000 people in the street scene (measured: 56 gives 1,022..1,024 live people). */
const SCALE = 56;
/** Warm-up before memory must be flat: the crowd fills up and every buffer reaches its size. */
const WARMUP_S = 600;

interface Sample { simS: number; wallS: number; heapMB: number; rssMB: number; bytes: number; gazes: number; people: number; subjects: number; live: number }
interface Report {
  error: string | null;
  wallS: number;
  cpuS: number;
  simS: number;
  gazeStarts: number;
  gazeEnds: number;
  bytes: number;
  chunks: number;
  maxChunk: number;
  samples: Sample[];
  minute: { simS: number; people: number; subjects: number }[];
  options: { sampleHz: number };
}

describe('soak: one simulated hour with 1,000 people', () => {
  const dir = mkdtempSync(join(tmpdir(), 'idle-gaze-soak-'));
  const out = join(dir, 'soak.ndjson');
  let report: Report;
  let scan: TraceScan;
  let status: number | null;
  let stderr = '';

  beforeAll(async () => {
    const opts = { out, seconds: HOUR_S, stepHz: STEP_HZ, scene: 'street', scale: SCALE, subjects: null, sampleHz: 2, grid: true };
    const r = spawnSync(process.execPath, ['--expose-gc', '--max-old-space-size=1024', '--import', 'tsx', join(ROOT, 'tests/reliability/soak-run.ts'), JSON.stringify(opts)], {
      cwd: ROOT, encoding: 'utf8', timeout: 600_000, maxBuffer: 64 << 20,
    });
    status = r.status;
    stderr = r.stderr;
    report = JSON.parse(r.stdout.trim().split('\n').pop() ?? '{}') as Report;
    // Figures for the record (vitest prints them with --reporter=verbose or on failure).
    console.log(`soak: ${report.simS} s simulated in ${report.wallS?.toFixed(1)} s wall, ${report.cpuS?.toFixed(1)} s CPU; people ${Math.min(...report.minute.map((m) => m.people))}..${Math.max(...report.minute.map((m) => m.people))}; heap MB ${report.samples.map((s) => s.heapMB.toFixed(1)).join(' ')}; trace ${(report.bytes / 1e6).toFixed(1)} MB in ${report.chunks} chunks`);
    scan = await scanTrace(out, report.options.sampleHz, DT);
  }, 620_000);
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('runs the whole hour without error, keeping every number finite (state scanned every simulated minute)', () => {
    expect(status, stderr).toBe(0);
    expect(report.error).toBeNull();
    expect(report.simS).toBeCloseTo(HOUR_S, 6);
    expect(report.minute).toHaveLength(60);
  });

  it('has at least 1,000 people live through the hour after the first minute, with subjects gazing', () => {
    const after = report.minute.filter((m) => m.simS >= 60);
    expect(Math.min(...after.map((m) => m.people))).toBeGreaterThanOrEqual(1000);
    expect(Math.min(...after.map((m) => m.subjects))).toBeGreaterThan(0);
    expect(report.gazeEnds).toBeGreaterThan(1000);
  });

  it('costs under three minutes of CPU (its wall time on an idle 2-core machine; wall time is printed, it varies with load)', () => {
    expect(report.cpuS).toBeLessThan(180);
  });

  it('keeps memory flat after warm-up (heap after full GC every 5 simulated minutes)', () => {
    const post = report.samples.filter((s) => s.simS >= WARMUP_S);
    expect(post.length).toBeGreaterThanOrEqual(10);
    const heap = post.map((s) => s.heapMB);
    // Least-squares slope of heap against simulated time, MB per simulated hour.
    const n = heap.length;
    const xs = post.map((s) => s.simS / 3600);
    const mx = xs.reduce((a, b) => a + b, 0) / n;
    const my = heap.reduce((a, b) => a + b, 0) / n;
    let sxy = 0, sxx = 0;
    for (let i = 0; i < n; i++) { sxy += (xs[i]! - mx) * (heap[i]! - my); sxx += (xs[i]! - mx) ** 2; }
    const slopeMBperH = sxy / sxx;
    // Bound from the numbers: the gazes recorded after warm-up. A leak of only 16 bytes per gaze
    // (less than one retained object) would grow the heap by gazes * 16 bytes; the bound is the
    // larger of that and 4 MB (the GC's noise floor with a 1,000-agent world), so any retention
    // of whole events, strings or trace records is caught.
    const gazesAfter = post[post.length - 1]!.gazes - post[0]!.gazes;
    const boundMB = Math.max(4, (gazesAfter * 16) / 2 ** 20);
    const growthMB = heap[n - 1]! - heap[0]!;
    expect(growthMB, `heap ${heap.map((h) => h.toFixed(1)).join(', ')} MB`).toBeLessThan(boundMB);
    expect(slopeMBperH * ((post[n - 1]!.simS - post[0]!.simS) / 3600), `slope ${slopeMBperH.toFixed(2)} MB/h`).toBeLessThan(boundMB);
  });

  it('streams the trace while it runs: small chunks, the file growing at every sample, never one big string', () => {
    expect(report.maxChunk).toBeLessThan(1 << 20);
    expect(report.chunks).toBeGreaterThan(1000);
    for (let i = 1; i < report.samples.length; i++) expect(report.samples[i]!.bytes).toBeGreaterThan(report.samples[i - 1]!.bytes);
    expect(statSync(out).size).toBe(report.bytes);
    // A string of the whole trace would have shown in the heap: it must be far below the trace's size.
    const maxHeap = Math.max(...report.samples.map((s) => s.heapMB));
    expect(report.bytes / 2 ** 20).toBeGreaterThan(20);
    expect(maxHeap).toBeLessThan(report.bytes / 2 ** 20 + 200);
  });

  it('writes a complete trace: header first, end last with matching counts, every record valid', () => {
    expect(scan.header?.kind).toBe('header');
    expect(scan.end, 'no end line').not.toBeNull();
    expect(scan.schemaErrors).toEqual([]);
    const c = scan.end!.counts;
    expect(scan.kinds.gaze).toBe(c.gazes);
    expect(scan.kinds.blink ?? 0).toBe(c.blinks);
    expect(scan.kinds.exposure ?? 0).toBe(c.exposures);
    expect(scan.kinds.presence ?? 0).toBe(c.presence);
    expect(scan.kinds.person).toBe(c.people);
    expect(scan.end!.durationS).toBeCloseTo(HOUR_S, 3);
    expect(scan.kinds.gaze).toBe(report.gazeStarts);
  });

  it('numbers gazes 1..N without gaps or duplicates and writes them in the order they end', () => {
    expect(scan.gazeIds.duplicates).toBe(0);
    expect(scan.gazeIds.min).toBe(1);
    expect(scan.gazeIds.max).toBe(scan.gazeIds.count);
    expect(scan.outOfOrder).toBe(0);
  });

  it('gives every subject gazes that never overlap, an exposure, and a track without holes', () => {
    expect(scan.subjects).toBeGreaterThan(0);
    expect(scan.subjectsWithoutGazesOver1s).toBe(0);
    expect(scan.overlaps).toEqual([]);
    expect(scan.exposures).toBe(scan.subjects);
    expect(scan.trackProblems).toEqual([]);
  });

  it('leaves no gaps in a subject\'s gaze time: each gaze starts within one step of the previous one\'s end', () => {
    const share = scan.sumGapS / (scan.sumGapS + scan.sumGazeS);
    expect(scan.gapsOverStep, `${scan.gapsOverStep} gaps over one step (${DT} s), ${(100 * share).toFixed(1)}% of subject time without a gaze; largest ${scan.maxGapS.toFixed(3)} s; e.g. ${scan.gapExamples.join('; ')}`).toBe(0);
  });
});
