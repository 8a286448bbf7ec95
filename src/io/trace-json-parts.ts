import { canonicalJson } from '../trace/canonical-json';
import type { Trace } from '../trace/trace-format';
import { isPlainObject } from './config-path';

/** Numbers (or other scalars) written per piece when a long array of scalars is split. */
const SCALARS_PER_PIECE = 4096;
/** Values at most this "wide" are written as one piece (a gaze record, a person). */
const SMALL_WIDTH = 64;

/** A rough width of a value: scalars count 1, containers their element count plus their elements' widths (stops early). */
function widthOf(v: unknown, limit: number): number {
  if (v === null || typeof v !== 'object') return 1;
  let n = 0;
  const items = Array.isArray(v) ? v : Object.values(v as Record<string, unknown>);
  for (const x of items) {
    n += widthOf(x, limit - n);
    if (n > limit) return n;
  }
  return n + 1;
}

/**
 * The canonical JSON of a value (exactly the bytes of src/trace canonicalJson: sorted keys, no
 * whitespace) as many small pieces, so that a chunked Blob builder can yield between pieces and
 * a large trace exports without freezing the page: small values (a gaze, a person) are one
 * piece each, containers are split into their members, and long arrays of numbers (the track
 * columns) into runs of SCALARS_PER_PIECE.
 */
export function* canonicalJsonPieces(value: unknown): Generator<string> {
  if (widthOf(value, SMALL_WIDTH) <= SMALL_WIDTH) {
    yield canonicalJson(value);
    return;
  }
  if (Array.isArray(value)) {
    const scalars = value.every((x) => x === null || typeof x !== 'object');
    yield '[';
    if (scalars) {
      for (let i = 0; i < value.length; i += SCALARS_PER_PIECE) {
        const run = canonicalJson(value.slice(i, i + SCALARS_PER_PIECE));
        yield (i > 0 ? ',' : '') + run.slice(1, -1);
      }
    } else {
      for (let i = 0; i < value.length; i++) {
        if (i > 0) yield ',';
        yield* canonicalJsonPieces(value[i]);
      }
    }
    yield ']';
    return;
  }
  if (isPlainObject(value)) {
    const keys = Object.keys(value).filter((k) => value[k] !== undefined).sort();
    yield '{';
    for (let i = 0; i < keys.length; i++) {
      yield `${i > 0 ? ',' : ''}${JSON.stringify(keys[i])}:`;
      yield* canonicalJsonPieces(value[keys[i]!]);
    }
    yield '}';
    return;
  }
  yield canonicalJson(value);
}

/** Pieces of the trace's canonical JSON, for buildChunkedBlob. */
export function traceJsonParts(trace: Trace): Generator<string> {
  return canonicalJsonPieces(trace);
}
