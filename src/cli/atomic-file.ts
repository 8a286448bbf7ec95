import { closeSync, existsSync, openSync, renameSync, rmSync, statSync, writeSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { UsageError } from './cli-args';

/**
 * A file written all or nothing: the text goes to a temporary file in the same directory, which
 * is renamed to the target only by `commit()`; `abort()` (or any failure before commit) deletes
 * it, so a failed run never leaves a partial or stale output file.
 */
export class AtomicFile {
  readonly path: string;
  readonly tmpPath: string;
  private fd: number | null;
  private bytes = 0;

  constructor(path: string) {
    this.path = resolve(path);
    const dir = dirname(this.path);
    if (!existsSync(dir) || !statSync(dir).isDirectory()) throw new UsageError(`--out ${path}: directory ${dir} does not exist`);
    if (existsSync(this.path) && statSync(this.path).isDirectory()) throw new UsageError(`--out ${path} is a directory; expected a file name`);
    this.tmpPath = join(dir, `.${basename(this.path)}.${process.pid}.tmp`);
    this.fd = openSync(this.tmpPath, 'w');
  }

  /** Appends text (UTF-8). */
  write(text: string): void {
    if (this.fd === null) throw new Error('AtomicFile already closed');
    this.bytes += writeSync(this.fd, text);
  }

  get size(): number {
    return this.bytes;
  }

  /** Closes the temporary file and renames it over the target. */
  commit(): void {
    if (this.fd === null) throw new Error('AtomicFile already closed');
    closeSync(this.fd);
    this.fd = null;
    renameSync(this.tmpPath, this.path);
  }

  /** Closes and deletes the temporary file (safe to call more than once). */
  abort(): void {
    if (this.fd !== null) {
      try { closeSync(this.fd); } catch { /* already closed */ }
      this.fd = null;
    }
    rmSync(this.tmpPath, { force: true });
  }
}
