import { closeSync, openSync, readFileSync, readSync } from 'node:fs';
import { NdjsonTraceReader } from '../trace/ndjson-reader';
import type { Trace } from '../trace/trace-format';
import { parseTraceText } from '../trace/trace-io';
import { TraceError } from '../trace/validate-trace';
import { UsageError } from './cli-args';

/**
 * Reads a trace file, JSON or NDJSON (by extension `.ndjson`, else by its first line). NDJSON is
 * read in 1 MB pieces so that large traces never exist as one string. Throws TraceError or an
 * Error naming the file.
 */
export function readTraceFile(path: string): Trace {
  const fd = openSync(path, 'r');
  try {
    const head = Buffer.alloc(4096);
    const n = readSync(fd, head, 0, head.length, 0);
    const start = head.subarray(0, n).toString('utf8');
    const ndjson = path.endsWith('.ndjson') || /^\s*\{"kind":"header"/.test(start);
    if (!ndjson) return parseTraceText(readFileSync(path, 'utf8'));
    const reader = new NdjsonTraceReader();
    const buf = Buffer.alloc(1 << 20);
    const decoder = new TextDecoder('utf-8');
    let pos = 0;
    for (;;) {
      const k = readSync(fd, buf, 0, buf.length, pos);
      if (k <= 0) break;
      pos += k;
      reader.write(decoder.decode(buf.subarray(0, k), { stream: true }));
    }
    reader.write(decoder.decode());
    return reader.finish();
  } finally {
    closeSync(fd);
  }
}

/** readTraceFile for a command line: an invalid trace or a read error becomes a UsageError naming the file. */
export function readTraceArg(path: string): Trace {
  try {
    return readTraceFile(path);
  } catch (e) {
    if (e instanceof TraceError) throw new UsageError(`${path}: ${e.message}`);
    const code = (e as NodeJS.ErrnoException).code;
    if (code) throw new UsageError(`${path}: cannot read the file (${code})`);
    throw e;
  }
}
