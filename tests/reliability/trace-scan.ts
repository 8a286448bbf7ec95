import { createReadStream } from 'node:fs';
import { createInterface } from 'node:readline';
import { traceBlinkSchema, traceExposureSchema, traceGazeSchema, tracePersonSchema, tracePresenceSchema, traceTrackSchema } from '../../src/trace/trace-format';

/** What reading the NDJSON trace back found. */
export interface TraceScan {
  lines: number;
  kinds: Record<string, number>;
  header: Record<string, unknown> | null;
  end: { durationS: number; counts: Record<string, number> } | null;
  schemaErrors: string[];
  gazeIds: { count: number; min: number; max: number; duplicates: number };
  /** Gazes whose start is before the previous gaze's end for the same subject. */
  overlaps: string[];
  /** Largest time between one gaze's end and the subject's next gaze start, seconds, and how many exceed one step. */
  maxGapS: number;
  gapsOverStep: number;
  gapExamples: string[];
  /** Largest time from a subject's birth to its first gaze, seconds. */
  maxFirstGazeDelayS: number;
  /** Seconds of subject time covered by gazes, and seconds in the gaps between consecutive gazes. */
  sumGazeS: number;
  sumGapS: number;
  /** Subjects present at least 1 s (born to left, or to the end) without any gaze. */
  subjectsWithoutGazesOver1s: number;
  /** Gazes written out of order of their end time by more than one step. */
  outOfOrder: number;
  /** Tracks: samples not increasing in time, or spaced more than one sample period apart. */
  trackProblems: string[];
  subjects: number;
  subjectsWithoutGazes: number;
  exposures: number;
  bornS: Map<number, number>;
}

/**
 * Reads an NDJSON trace file back line by line (a stream, never one string) and checks that it is
 * complete: header first and end last with matching counts, every record valid against the trace
 * schema, gaze ids 1..N, gazes written in the order they end, per subject no overlapping gazes
 * and the gaps between them, tracks without holes. `dt` is the simulation step, seconds.
 */
export async function scanTrace(path: string, sampleHz: number, dt: number): Promise<TraceScan> {
  const DT = dt;
  const scan: TraceScan = {
    lines: 0, kinds: {}, header: null, end: null, schemaErrors: [], gazeIds: { count: 0, min: Infinity, max: -Infinity, duplicates: 0 },
    overlaps: [], maxGapS: 0, sumGazeS: 0, sumGapS: 0, subjectsWithoutGazesOver1s: 0, gapsOverStep: 0, gapExamples: [], maxFirstGazeDelayS: 0, outOfOrder: 0, trackProblems: [], subjects: 0, subjectsWithoutGazes: 0, exposures: 0, bornS: new Map(),
  };
  const schemas: Record<string, { safeParse(v: unknown): { success: boolean; error?: { issues: { path: PropertyKey[]; message: string }[] } } }> = {
    gaze: traceGazeSchema, blink: traceBlinkSchema, exposure: traceExposureSchema, presence: tracePresenceSchema, person: tracePersonSchema, track: traceTrackSchema,
  };
  const lastEnd = new Map<number, number>();
  const firstStart = new Map<number, number>();
  const lastTrackT = new Map<number, number>();
  const seenIds = new Set<number>();
  const subjects = new Set<number>();
  const leftS = new Map<number, number | null>();
  let prevGazeEnd = -Infinity;
  const period = sampleHz > 0 ? 1 / sampleHz : Infinity;
  const rl = createInterface({ input: createReadStream(path, { encoding: 'utf8', highWaterMark: 1 << 16 }), crlfDelay: Infinity });
  for await (const line of rl) {
    scan.lines++;
    if (line === '') continue;
    const rec = JSON.parse(line) as { kind: string } & Record<string, unknown>;
    scan.kinds[rec.kind] = (scan.kinds[rec.kind] ?? 0) + 1;
    if (scan.lines === 1) {
      scan.header = rec;
      continue;
    }
    if (scan.end) scan.schemaErrors.push(`line ${scan.lines}: record after the end line`);
    if (rec.kind === 'end') {
      scan.end = rec as unknown as TraceScan['end'];
      continue;
    }
    const body = rec[rec.kind];
    const schema = schemas[rec.kind];
    if (!schema) {
      scan.schemaErrors.push(`line ${scan.lines}: unknown kind ${rec.kind}`);
      continue;
    }
    const r = schema.safeParse(body);
    if (!r.success && scan.schemaErrors.length < 5) scan.schemaErrors.push(`line ${scan.lines} (${rec.kind}): ${r.error!.issues.map((i) => `${i.path.join('.')}: ${i.message}`).join('; ')}`);
    if (rec.kind === 'gaze') {
      const g = body as { id: number; agent: number; start: number; end: number };
      scan.sumGazeS += g.end - g.start;
      if (seenIds.has(g.id)) scan.gazeIds.duplicates++;
      seenIds.add(g.id);
      scan.gazeIds.count++;
      scan.gazeIds.min = Math.min(scan.gazeIds.min, g.id);
      scan.gazeIds.max = Math.max(scan.gazeIds.max, g.id);
      if (g.end < prevGazeEnd - DT - 1e-6) scan.outOfOrder++;
      prevGazeEnd = Math.max(prevGazeEnd, g.end);
      const prev = lastEnd.get(g.agent);
      if (prev === undefined) {
        firstStart.set(g.agent, g.start);
      } else {
        if (g.start < prev - 1e-4 && scan.overlaps.length < 5) scan.overlaps.push(`gaze ${g.id} of ${g.agent} starts at ${g.start} s before the previous ended at ${prev} s`);
        const gap = g.start - prev;
        if (gap > 0) scan.sumGapS += gap;
        if (gap > scan.maxGapS) scan.maxGapS = gap;
        if (gap > DT + 1e-4) {
          scan.gapsOverStep++;
          if (scan.gapExamples.length < 3) scan.gapExamples.push(`subject ${g.agent}: no gaze from ${prev} s to ${g.start} s`);
        }
      }
      lastEnd.set(g.agent, g.end);
    } else if (rec.kind === 'person') {
      const p = body as { uid: number; subject: boolean; bornS: number; leftS: number | null };
      if (p.subject) {
        subjects.add(p.uid);
        scan.bornS.set(p.uid, p.bornS);
        leftS.set(p.uid, p.leftS);
      }
    } else if (rec.kind === 'exposure') {
      scan.exposures++;
    } else if (rec.kind === 'track') {
      const tr = body as { agent: number; t: number[] };
      let last = lastTrackT.get(tr.agent);
      for (const t of tr.t) {
        if (last !== undefined && scan.trackProblems.length < 5) {
          if (!(t > last)) scan.trackProblems.push(`track ${tr.agent}: ${t} s after ${last} s`);
          else if (t - last > period + DT + 1e-4) scan.trackProblems.push(`track ${tr.agent}: gap from ${last} s to ${t} s (sampling every ${period} s)`);
        }
        last = t;
      }
      if (last !== undefined) lastTrackT.set(tr.agent, last);
    }
  }
  scan.subjects = subjects.size;
  for (const u of subjects) {
    if (!lastEnd.has(u)) {
      scan.subjectsWithoutGazes++;
      const end = leftS.get(u) ?? scan.end?.durationS ?? Infinity;
      if (end - scan.bornS.get(u)! >= 1) scan.subjectsWithoutGazesOver1s++;
    }
    else scan.maxFirstGazeDelayS = Math.max(scan.maxFirstGazeDelayS, firstStart.get(u)! - scan.bornS.get(u)!);
  }
  return scan;
}

