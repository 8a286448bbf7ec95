/**
 * Canonical JSON: object keys sorted (code-unit order) at every level, no whitespace, so that
 * equal values always give the same bytes whatever order their keys were built in. Numbers use
 * JavaScript's shortest round-trip form (identical in every engine); -0 is written as 0.
 * Throws on values JSON cannot represent (NaN, Infinity, functions), naming the path.
 */
export function canonicalJson(value: unknown): string {
  const parts: string[] = [];
  writeCanonical(value, { push: (s) => parts.push(s) }, '(root)');
  return parts.join('');
}

/**
 * Writes the canonical JSON of `value` to `sink` in chunks of about `chunkChars` characters,
 * never holding the whole text (for large traces: the browser can build a Blob from the chunks).
 */
export function writeCanonicalChunks(value: unknown, sink: (chunk: string) => void, chunkChars = 1 << 16): void {
  let buf: string[] = [];
  let size = 0;
  writeCanonical(
    value,
    {
      push: (s) => {
        buf.push(s);
        size += s.length;
        if (size >= chunkChars) {
          sink(buf.join(''));
          buf = [];
          size = 0;
        }
      },
    },
    '(root)',
  );
  if (size > 0) sink(buf.join(''));
}

interface PartSink {
  push(s: string): void;
}

function writeCanonical(value: unknown, out: PartSink, path: string): void {
  if (value === null) {
    out.push('null');
    return;
  }
  switch (typeof value) {
    case 'number':
      if (!Number.isFinite(value)) throw new Error(`${path}: ${value} cannot be written to JSON; expected a finite number`);
      out.push(Object.is(value, -0) ? '0' : String(value));
      return;
    case 'string':
      out.push(JSON.stringify(value));
      return;
    case 'boolean':
      out.push(value ? 'true' : 'false');
      return;
    case 'object':
      break;
    default:
      throw new Error(`${path}: a ${typeof value} cannot be written to JSON`);
  }
  if (Array.isArray(value) || ArrayBuffer.isView(value)) {
    const arr = value as ArrayLike<unknown>;
    out.push('[');
    for (let i = 0; i < arr.length; i++) {
      if (i > 0) out.push(',');
      writeCanonical(arr[i], out, `${path}[${i}]`);
    }
    out.push(']');
    return;
  }
  const obj = value as Record<string, unknown>;
  const keys = Object.keys(obj).filter((k) => obj[k] !== undefined).sort();
  out.push('{');
  for (let i = 0; i < keys.length; i++) {
    if (i > 0) out.push(',');
    out.push(`${JSON.stringify(keys[i])}:`);
    writeCanonical(obj[keys[i]!], out, path === '(root)' ? keys[i]! : `${path}.${keys[i]}`);
  }
  out.push('}');
}
