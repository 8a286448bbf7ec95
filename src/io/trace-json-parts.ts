import { canonicalJson } from '../trace/canonical-json';
import type { Trace } from '../trace/trace-format';
import { isPlainObject } from './config-path';

/**
 * The canonical JSON of a trace (exactly the bytes of src/trace serializeTrace: sorted keys,
 * no whitespace) as many small pieces: arrays and objects down to `depth` levels are split
 * into their elements, so that a chunked Blob builder can yield between pieces and a large
 * trace exports without freezing the page. Depth 3 splits root, tracks and the subject list.
 */
export function* canonicalJsonPieces(value: unknown, depth: number): Generator<string> {
  if (depth > 0 && Array.isArray(value)) {
    yield '[';
    for (let i = 0; i < value.length; i++) {
      if (i > 0) yield ',';
      yield* canonicalJsonPieces(value[i], depth - 1);
    }
    yield ']';
    return;
  }
  if (depth > 0 && isPlainObject(value)) {
    const keys = Object.keys(value).filter((k) => value[k] !== undefined).sort();
    yield '{';
    for (let i = 0; i < keys.length; i++) {
      if (i > 0) yield ',';
      yield `${JSON.stringify(keys[i])}:`;
      yield* canonicalJsonPieces(value[keys[i]!], depth - 1);
    }
    yield '}';
    return;
  }
  yield canonicalJson(value);
}

/** Pieces of the trace's canonical JSON, for buildChunkedBlob. */
export function traceJsonParts(trace: Trace): Generator<string> {
  return canonicalJsonPieces(trace, 3);
}
