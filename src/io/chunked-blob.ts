/** Default size of one Blob part, characters. */
export const BLOB_PART_CHARS = 1 << 18;
/** Longest stretch of work between two yields to the event loop, milliseconds. */
export const YIELD_EVERY_MS = 12;

/** Lets the page breathe (paint, input) before continuing: a macrotask, not a microtask. */
export function yieldToEventLoop(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

export interface ChunkedBlobOptions {
  /** MIME type of the Blob. */
  type: string;
  partChars?: number;
  /** Called after each part with the number of pieces consumed so far (for a progress display). */
  onProgress?: (pieces: number) => void;
  /** Clock for the yield budget, milliseconds (performance.now in the page). */
  now?: () => number;
  /** Awaited when the budget is spent (default: a setTimeout(0) macrotask). */
  yieldFn?: () => Promise<void>;
}

/**
 * Builds a Blob from many text pieces without freezing the page: pieces are concatenated into
 * parts of about `partChars` characters, and the builder yields to the event loop whenever it
 * has worked for YIELD_EVERY_MS, so a large trace exports while the page stays responsive.
 */
export async function buildChunkedBlob(pieces: Iterable<string>, options: ChunkedBlobOptions): Promise<Blob> {
  const partChars = options.partChars ?? BLOB_PART_CHARS;
  const now = options.now ?? (() => performance.now());
  const yieldFn = options.yieldFn ?? yieldToEventLoop;
  const parts: string[] = [];
  let buf: string[] = [];
  let bufChars = 0;
  let count = 0;
  let t0 = now();
  for (const piece of pieces) {
    buf.push(piece);
    bufChars += piece.length;
    count++;
    if (bufChars >= partChars) {
      parts.push(buf.join(''));
      buf = [];
      bufChars = 0;
      options.onProgress?.(count);
    }
    if (now() - t0 >= YIELD_EVERY_MS) {
      await yieldFn();
      t0 = now();
    }
  }
  if (bufChars > 0) parts.push(buf.join(''));
  options.onProgress?.(count);
  return new Blob(parts, { type: options.type });
}
