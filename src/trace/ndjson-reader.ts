import { z } from 'zod';
import { simConfigSchema } from '../sim/config/config-schema';
import { formatPath } from '../sim/config/validate-config';
import {
  TRACE_FORMAT, TRACE_VERSION, traceBlinkSchema, traceExposureSchema, traceGazeSchema, tracePersonSchema, tracePresenceSchema, traceTrackSchema,
  type Trace, type TraceBlink, type TraceExposure, type TraceGaze, type TracePerson, type TracePresence, type TraceTrack,
} from './trace-format';
import { TraceError, validateTrace, type TraceIssue } from './validate-trace';

const headerSchema = z
  .object({
    kind: z.literal('header'),
    encoding: z.literal('ndjson'),
    format: z.literal(TRACE_FORMAT),
    version: z.literal(TRACE_VERSION),
    seed: z.number().int().min(0).max(4294967295),
    scene: z.string().min(1).max(64),
    situation: z.enum(['waiting', 'walking']),
    stepHz: z.number().int().min(1).max(1000),
    sampleHz: z.number().min(0).max(1000),
    config: simConfigSchema,
  })
  .strict();

const countsSchema = z.object({ people: z.number().int().min(0), gazes: z.number().int().min(0), blinks: z.number().int().min(0), exposures: z.number().int().min(0), samples: z.number().int().min(0), presence: z.number().int().min(0).optional() }).strict();

const recordSchema = z.discriminatedUnion('kind', [
  z.object({ kind: z.literal('person'), person: tracePersonSchema }).strict(),
  z.object({ kind: z.literal('gaze'), gaze: traceGazeSchema }).strict(),
  z.object({ kind: z.literal('blink'), blink: traceBlinkSchema }).strict(),
  z.object({ kind: z.literal('exposure'), exposure: traceExposureSchema }).strict(),
  z.object({ kind: z.literal('presence'), presence: tracePresenceSchema }).strict(),
  z.object({ kind: z.literal('track'), track: traceTrackSchema }).strict(),
  z.object({ kind: z.literal('end'), durationS: z.number().min(0), counts: countsSchema }).strict(),
]);

function fail(line: number, path: readonly PropertyKey[], message: string, value: unknown): never {
  const p = `line ${line}${path.length ? ` ${formatPath(path)}` : ''}`;
  const issue: TraceIssue = { path: p, value, message: `${p}: ${message}` };
  throw new TraceError([issue]);
}

/**
 * Reassembles a Trace from NDJSON lines (see ndjson-writer.ts), one line at a time, so that a
 * large file can be read as a stream. Throws TraceError naming the line and the field for a bad
 * line, a missing header, records after the end line, a missing end line or counts that do not
 * match (a cut file).
 */
export class NdjsonTraceReader {
  private header: z.infer<typeof headerSchema> | null = null;
  private end: { durationS: number; counts: z.infer<typeof countsSchema> } | null = null;
  private lineNo = 0;
  private readonly people: TracePerson[] = [];
  private readonly gazes: TraceGaze[] = [];
  private readonly blinks: TraceBlink[] = [];
  private readonly exposures: TraceExposure[] = [];
  private readonly presence: TracePresence[] = [];
  private readonly tracks = new Map<number, TraceTrack>();
  private samples = 0;

  /** Feeds one line (without its newline). Blank lines are ignored. */
  line(text: string): void {
    this.lineNo++;
    if (text.trim() === '') return;
    let v: unknown;
    try {
      v = JSON.parse(text);
    } catch (e) {
      fail(this.lineNo, [], `malformed JSON (${(e as Error).message}); expected one JSON object per line`, text.slice(0, 60));
    }
    if (this.header === null) {
      const h = headerSchema.safeParse(v);
      if (!h.success) {
        const iss = h.error.issues[0]!;
        fail(this.lineNo, iss.path, `${iss.message} (the first line must be the trace header)`, undefined);
      }
      this.header = h.data;
      return;
    }
    if (this.end !== null) fail(this.lineNo, [], 'record after the end line; expected nothing after it', text.slice(0, 60));
    const r = recordSchema.safeParse(v);
    if (!r.success) {
      const iss = r.error.issues[0]!;
      fail(this.lineNo, iss.path, iss.message, undefined);
    }
    const rec = r.data;
    switch (rec.kind) {
      case 'person': this.people.push(rec.person); break;
      case 'gaze': this.gazes.push(rec.gaze); break;
      case 'blink': this.blinks.push(rec.blink); break;
      case 'exposure': this.exposures.push(rec.exposure); break;
      case 'presence': this.presence.push(rec.presence); break;
      case 'track': {
        this.samples += rec.track.t.length;
        const prev = this.tracks.get(rec.track.agent);
        if (!prev) this.tracks.set(rec.track.agent, rec.track);
        else for (const c of ['t', 'x', 'y', 'bodyYaw', 'torsoYaw', 'headYaw', 'headPitch', 'eyeYaw', 'eyePitch', 'lid'] as const) for (const n of rec.track[c]) prev[c].push(n);
        break;
      }
      case 'end': this.end = { durationS: rec.durationS, counts: rec.counts }; break;
    }
  }

  /** Feeds a text chunk of whole or partial lines; keep calling, then `finish()`. */
  private pending = '';
  write(chunk: string): void {
    const text = this.pending + chunk;
    let start = 0;
    for (;;) {
      const nl = text.indexOf('\n', start);
      if (nl < 0) break;
      this.line(text.slice(start, nl));
      start = nl + 1;
    }
    this.pending = text.slice(start);
  }

  /** The reassembled, validated Trace. */
  finish(): Trace {
    if (this.pending !== '') {
      const rest = this.pending;
      this.pending = '';
      this.line(rest);
    }
    if (this.header === null) fail(this.lineNo, [], 'no header line; expected an NDJSON trace', undefined);
    if (this.end === null) fail(this.lineNo, [], 'no end line: the file is incomplete (cut short?)', undefined);
    const c = this.end.counts;
    const got = { people: this.people.length, gazes: this.gazes.length, blinks: this.blinks.length, exposures: this.exposures.length, samples: this.samples, presence: this.presence.length };
    // Files written before presence intervals were kept have no presence count (and no presence lines).
    for (const k of ['people', 'gazes', 'blinks', 'exposures', 'samples', 'presence'] as const) {
      if (k === 'presence' && c.presence === undefined && got.presence === 0) continue;
      if (got[k] !== c[k]) fail(this.lineNo, ['counts', k], `the end line announces ${c[k]} ${k} but the file holds ${got[k]}; the file is incomplete or corrupted`, got[k]);
    }
    const h = this.header;
    const uids = [...this.tracks.keys()].sort((a, b) => a - b);
    const trace: Trace = {
      format: h.format, version: h.version, seed: h.seed, scene: h.scene, situation: h.situation,
      durationS: this.end.durationS, stepHz: h.stepHz, config: h.config,
      people: [...this.people].sort((a, b) => a.uid - b.uid),
      gazes: [...this.gazes].sort((a, b) => a.id - b.id),
      blinks: this.blinks,
      exposures: this.exposures,
      ...(c.presence === undefined ? {} : { presence: this.presence }),
      tracks: { sampleHz: h.sampleHz, subjects: uids.map((u) => this.tracks.get(u)!) },
    };
    const v = validateTrace(trace);
    if (!v.ok) throw new TraceError(v.issues);
    return v.value;
  }
}

/** Parses a whole NDJSON trace text. */
export function parseTraceNdjson(text: string): Trace {
  const r = new NdjsonTraceReader();
  r.write(text);
  return r.finish();
}
