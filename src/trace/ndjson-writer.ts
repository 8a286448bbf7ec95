import { canonicalJson } from './canonical-json';
import type { Trace, TraceBlink, TraceExposure, TraceGaze, TracePerson, TracePresence, TraceTrack } from './trace-format';

/** Header line of an NDJSON trace: everything of the Trace except its lists and duration. */
export type NdjsonHeader = Pick<Trace, 'format' | 'version' | 'seed' | 'scene' | 'situation' | 'stepHz' | 'config'> & { sampleHz: number };

/** Counts written in the end line, so that a reader can tell a complete file from a cut one. */
export interface NdjsonCounts {
  people: number;
  gazes: number;
  blinks: number;
  exposures: number;
  samples: number;
  /** Absent in files of traces without presence intervals (recorded before they were kept). */
  presence?: number;
}

/**
 * Writes a trace as NDJSON (one canonical JSON object per line) to a sink, line by line, so that a
 * large trace never becomes one big string. Lines, each with a `kind`:
 *   header (first: format, version, seed, scene, situation, stepHz, sampleHz, config, encoding),
 *   person, gaze, blink, exposure, presence, track (a chunk of one subject's samples as columns),
 *   end (last: durationS and the counts of each record, for completeness).
 * Records may come in any order between header and end (a live recording writes them as they
 * complete); the reader restores the Trace's order (people by uid, gazes by id, tracks by agent
 * with chunks concatenated in file order, blinks, exposures and presence in file order).
 */
export class NdjsonTraceWriter {
  private wroteHeader = false;
  private done = false;
  constructor(private readonly sink: (chunk: string) => void) {}

  private line(obj: unknown): void {
    if (!this.wroteHeader) throw new Error('NDJSON trace: header must be written first');
    if (this.done) throw new Error('NDJSON trace: already ended');
    this.sink(`${canonicalJson(obj)}\n`);
  }

  header(h: NdjsonHeader): void {
    if (this.wroteHeader) throw new Error('NDJSON trace: header written twice');
    this.wroteHeader = true;
    this.line({ kind: 'header', encoding: 'ndjson', ...h });
  }
  person(p: TracePerson): void {
    this.line({ kind: 'person', person: p });
  }
  gaze(g: TraceGaze): void {
    this.line({ kind: 'gaze', gaze: g });
  }
  blink(b: TraceBlink): void {
    this.line({ kind: 'blink', blink: b });
  }
  exposure(x: TraceExposure): void {
    this.line({ kind: 'exposure', exposure: x });
  }
  presence(x: TracePresence): void {
    this.line({ kind: 'presence', presence: x });
  }
  track(t: TraceTrack): void {
    this.line({ kind: 'track', track: t });
  }
  end(durationS: number, counts: NdjsonCounts): void {
    this.line({ kind: 'end', durationS, counts });
    this.done = true;
  }
}

/** Writes a whole Trace as NDJSON to `sink`, tracks in chunks of `chunkSamples` samples. */
export function writeTraceNdjson(trace: Trace, sink: (chunk: string) => void, chunkSamples = 600): void {
  const w = new NdjsonTraceWriter(sink);
  const { format, version, seed, scene, situation, stepHz, config } = trace;
  w.header({ format, version, seed, scene, situation, stepHz, config, sampleHz: trace.tracks.sampleHz });
  for (const p of trace.people) w.person(p);
  for (const g of trace.gazes) w.gaze(g);
  for (const b of trace.blinks) w.blink(b);
  for (const x of trace.exposures) w.exposure(x);
  for (const x of trace.presence ?? []) w.presence(x);
  let samples = 0;
  const n = Math.max(1, chunkSamples);
  for (const tr of trace.tracks.subjects) {
    samples += tr.t.length;
    if (tr.t.length === 0) w.track(tr);
    for (let i = 0; i < tr.t.length; i += n) {
      w.track({
        agent: tr.agent, t: tr.t.slice(i, i + n), x: tr.x.slice(i, i + n), y: tr.y.slice(i, i + n),
        bodyYaw: tr.bodyYaw.slice(i, i + n), torsoYaw: tr.torsoYaw.slice(i, i + n), headYaw: tr.headYaw.slice(i, i + n),
        headPitch: tr.headPitch.slice(i, i + n), eyeYaw: tr.eyeYaw.slice(i, i + n), eyePitch: tr.eyePitch.slice(i, i + n), lid: tr.lid.slice(i, i + n),
      });
    }
  }
  w.end(trace.durationS, { people: trace.people.length, gazes: trace.gazes.length, blinks: trace.blinks.length, exposures: trace.exposures.length, samples, ...(trace.presence ? { presence: trace.presence.length } : {}) });
}
