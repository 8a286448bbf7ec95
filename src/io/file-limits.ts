/** Largest configuration file accepted by the import, bytes (a full configuration is about 6 kB). */
export const MAX_CONFIG_BYTES = 5 * 1024 * 1024;
/** Largest trace file accepted by the import, bytes (long runs with tracks reach tens of MB). */
export const MAX_TRACE_BYTES = 512 * 1024 * 1024;

/** Result of reading a file: its text, or why it was refused. */
export type ReadResult = { ok: true; text: string } | { ok: false; message: string };

/** The part of File / Blob read here (a File in the page, a Blob in tests). */
export interface ReadableFile {
  readonly size: number;
  readonly name?: string;
  text(): Promise<string>;
}

/**
 * Reads a file as text after checking its size BEFORE reading anything, so that a huge file
 * never reaches memory. The message names the file, its size and the limit.
 */
export async function readTextLimited(file: ReadableFile, maxBytes: number): Promise<ReadResult> {
  const name = file.name ? `'${file.name}'` : 'the file';
  if (file.size > maxBytes) return { ok: false, message: `${name} is ${formatBytes(file.size)}; expected at most ${formatBytes(maxBytes)}` };
  if (file.size === 0) return { ok: false, message: `${name} is empty; expected a JSON file` };
  try {
    return { ok: true, text: await file.text() };
  } catch (e) {
    return { ok: false, message: `${name} could not be read (${e instanceof Error ? e.message : String(e)})` };
  }
}

/** Human-readable size (B, kB, MB; powers of 1024). */
export function formatBytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} kB`;
  return `${(n / (1024 * 1024)).toFixed(1)} MB`;
}
