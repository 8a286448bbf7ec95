/**
 * Finds every NaN or infinite number reachable from a value: plain numbers, arrays, typed arrays
 * (all slots), Maps and Sets (their values), and the own fields of objects and class instances.
 * Functions are skipped and each object is visited once, so cycles are safe. Used by the
 * reliability tests to prove that no system's state (world arrays, per-agent buffers, spatial
 * index, configuration) ever holds a non-finite value.
 *
 * The visiting order is irrelevant to the simulation: this is a read-only check, never part of a step.
 */
export interface NonFiniteHit {
  /** Where the value lives, such as `world.posX[12]` or `gaze.state.plannedS[3]`. */
  path: string;
  value: number;
}

/** Options of scanNonFinite. */
export interface ScanOptions {
  /** Stop after this many hits (default 20). */
  maxHits?: number;
  /** Do not descend deeper than this many levels below the root (default 12). */
  maxDepth?: number;
  /** Report only NaN, not +-Infinity (for state that uses infinities as "never" sentinels). */
  nanOnly?: boolean;
}

/** Returns the non-finite numbers reachable from `root`, each with its path below `name`. */
export function scanNonFinite(root: unknown, name = '(root)', options: ScanOptions = {}): NonFiniteHit[] {
  const maxHits = options.maxHits ?? 20;
  const maxDepth = options.maxDepth ?? 12;
  const bad = options.nanOnly ? (x: number) => Number.isNaN(x) : (x: number) => !Number.isFinite(x);
  const hits: NonFiniteHit[] = [];
  const seen = new WeakSet<object>();

  const visit = (v: unknown, path: string, depth: number): void => {
    if (hits.length >= maxHits) return;
    if (typeof v === 'number') {
      if (bad(v)) hits.push({ path, value: v });
      return;
    }
    if (v === null || typeof v !== 'object') return;
    if (seen.has(v)) return;
    seen.add(v);
    if (ArrayBuffer.isView(v)) {
      if (v instanceof Float64Array || v instanceof Float32Array) {
        for (let i = 0; i < v.length; i++) {
          const x = v[i]!;
          if (bad(x)) {
            hits.push({ path: `${path}[${i}]`, value: x });
            if (hits.length >= maxHits) return;
          }
        }
      }
      // Integer typed arrays cannot hold NaN or Infinity.
      return;
    }
    if (depth >= maxDepth) return;
    if (Array.isArray(v)) {
      for (let i = 0; i < v.length; i++) visit(v[i], `${path}[${i}]`, depth + 1);
      return;
    }
    if (v instanceof Map) {
      for (const [k, x] of v) visit(x, `${path}.get(${String(k)})`, depth + 1);
      return;
    }
    if (v instanceof Set) {
      let i = 0;
      for (const x of v) visit(x, `${path}.values[${i++}]`, depth + 1);
      return;
    }
    if (v instanceof ArrayBuffer) return;
    const rec = v as Record<string, unknown>;
    for (const k of Object.keys(rec)) {
      const x = rec[k];
      if (typeof x === 'function') continue;
      visit(x, path === '' ? k : `${path}.${k}`, depth + 1);
    }
  };

  visit(root, name, 0);
  return hits;
}
