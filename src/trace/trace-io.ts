import { canonicalJson, writeCanonicalChunks } from './canonical-json';
import { parseTraceNdjson } from './ndjson-reader';
import type { Trace } from './trace-format';
import { parseTraceValue, TraceError } from './validate-trace';

/** The canonical JSON text of a trace (sorted keys, no whitespace): the same run gives the same bytes. */
export function serializeTrace(trace: Trace): string {
  return canonicalJson(trace);
}

/** Writes the canonical JSON of a trace to `sink` in chunks (same bytes as serializeTrace, never one big string). */
export function writeTraceJsonChunks(trace: Trace, sink: (chunk: string) => void, chunkChars?: number): void {
  writeCanonicalChunks(trace, sink, chunkChars);
}

/** True when the text looks like an NDJSON trace (its first line is a header record). */
export function looksLikeNdjson(text: string): boolean {
  const nl = text.indexOf('\n');
  const first = (nl < 0 ? text : text.slice(0, nl)).trim();
  return first.startsWith('{') && first.includes('"kind":"header"') && nl >= 0 && nl < text.length - 1;
}

/**
 * Parses a trace from text, JSON or NDJSON (detected from the first line), and validates it.
 * Throws TraceError naming the path (or line) of the first problems.
 */
export function parseTraceText(text: string): Trace {
  if (looksLikeNdjson(text)) return parseTraceNdjson(text);
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch (e) {
    throw new TraceError([{ path: '(root)', value: text.slice(0, 60), message: `(root): malformed JSON (${(e as Error).message}); expected a trace JSON object` }]);
  }
  return parseTraceValue(v);
}
