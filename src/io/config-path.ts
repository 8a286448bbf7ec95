/**
 * Dotted paths into plain JSON configuration objects (`walking.table.cars.look`): read a value,
 * write one into a copy, list every leaf. Pure functions on plain data, shared by the panel,
 * the config docs and the share link.
 */

type Plain = { [k: string]: unknown };

/** True for a non-null, non-array object. */
export function isPlainObject(v: unknown): v is Plain {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

const FORBIDDEN = new Set(['__proto__', 'prototype', 'constructor']);

/** Splits a dotted path; rejects prototype-polluting segments. */
export function splitPath(path: string): string[] {
  const parts = path.split('.');
  for (const p of parts) if (p === '' || FORBIDDEN.has(p)) throw new Error(`invalid path segment '${p}' in '${path}'`);
  return parts;
}

/** Value at `path` in `root` (the root itself for ''), or undefined when any step is missing. */
export function getAt(root: unknown, path: string): unknown {
  if (path === '') return root;
  let v: unknown = root;
  for (const p of splitPath(path)) {
    if (!isPlainObject(v) || !Object.prototype.hasOwnProperty.call(v, p)) return undefined;
    v = v[p];
  }
  return v;
}

/** A deep copy of `root` with `value` written at `path` (missing objects on the way are created). */
export function setAt<T>(root: T, path: string, value: unknown): T {
  const parts = splitPath(path);
  const copy = JSON.parse(JSON.stringify(root)) as Plain;
  let o: Plain = copy;
  for (let i = 0; i < parts.length - 1; i++) {
    const k = parts[i]!;
    if (!isPlainObject(o[k])) o[k] = {};
    o = o[k] as Plain;
  }
  o[parts[parts.length - 1]!] = value;
  return copy as T;
}

/** Every leaf path of a plain JSON object in key order (a leaf is anything that is not a plain object). */
export function leafPaths(root: unknown, prefix = ''): string[] {
  const out: string[] = [];
  if (!isPlainObject(root)) return prefix === '' ? out : [prefix];
  for (const k of Object.keys(root)) {
    const p = prefix === '' ? k : `${prefix}.${k}`;
    if (isPlainObject(root[k])) out.push(...leafPaths(root[k], p));
    else out.push(p);
  }
  return out;
}
