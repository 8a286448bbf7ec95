import { readFileSync, statSync } from 'node:fs';
import { basename } from 'node:path';
import { formatBytes, MAX_TRACE_BYTES } from '../io/file-limits';
import type { EafObservation, ObserveOptions } from '../observe/eaf-observations';
import { observationsFromText } from '../observe/observations-file';
import { UsageError } from './cli-args';

/**
 * Reads an observations file for `--observed FILE` or `npm run observe`: an ELAN .eaf file of
 * the annotation scheme or an observed-tables JSON. Any problem (unreadable, too large, not
 * following the scheme) becomes a UsageError naming the file and what is wrong.
 */
export function readObservationsFile(path: string, options: ObserveOptions = {}): EafObservation {
  return observationsFromText(basename(path), readTextFile(path, 'observations'), options);
}

/** A text file's contents, refused by size before reading (the import's limit); UsageError naming `what` and the file. */
export function readTextFile(path: string, what: string): string {
  try {
    const size = statSync(path).size;
    if (size > MAX_TRACE_BYTES) throw new UsageError(`${what} ${path} is ${formatBytes(size)}; expected at most ${formatBytes(MAX_TRACE_BYTES)}`);
    return readFileSync(path, 'utf8');
  } catch (e) {
    if (e instanceof UsageError) throw e;
    throw new UsageError(`${what} ${path}: cannot read the file (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
}

/** Runs `fn`, turning the errors of a bad observations file into a UsageError (its message names the file, tier, time and value). */
export function asUsageError<T>(fn: () => T): T {
  try {
    return fn();
  } catch (e) {
    if (e instanceof UsageError) throw e;
    if (e instanceof Error && ['EafError', 'ObservationError', 'ObservedTablesError'].includes(e.name)) throw new UsageError(e.message);
    throw e;
  }
}
