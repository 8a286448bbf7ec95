import { formatPath, showValue as show, valueAt } from '../config/validate-config';
import { sceneSchema, type SceneDefinition } from './scene-schema';

/** One problem found in a scene file: where (a JSON path such as `layout.objects[3].lengthM`), the value, and what was expected. */
export interface SceneIssue {
  path: string;
  value: unknown;
  message: string;
}

/** A scene file that failed validation; `issues` lists every problem. Nothing of it was loaded. */
export class SceneError extends Error {
  constructor(readonly sceneName: string, readonly issues: SceneIssue[]) {
    super(`Invalid scene ${sceneName}:\n${issues.map((i) => `  - ${i.message}`).join('\n')}`);
    this.name = 'SceneError';
  }
}


/**
 * Validates parsed JSON as a scene. Never throws; on failure every issue names the field path,
 * the value found and what was expected.
 */
export function validateScene(json: unknown): { ok: true; value: SceneDefinition } | { ok: false; issues: SceneIssue[] } {
  // Work on a private deep copy so that the result shares nothing with the caller's object.
  let copy: unknown;
  try {
    copy = JSON.parse(JSON.stringify(json)) as unknown;
  } catch {
    return { ok: false, issues: [{ path: '(root)', value: json, message: '(root): not plain JSON data; expected a scene object' }] };
  }
  const r = sceneSchema.safeParse(copy);
  if (r.success) return { ok: true, value: r.data };
  const issues = r.error.issues.map((iss) => {
    const value = valueAt(copy, iss.path);
    const path = formatPath(iss.path);
    return { path, value, message: `${path}: got ${show(value)}; ${iss.message}` };
  });
  return { ok: false, issues };
}

/**
 * Loads a scene from parsed JSON (a file's contents after JSON.parse): validates it completely and
 * returns a fresh object, or throws a SceneError listing every problem; nothing is half-loaded.
 */
export function loadScene(json: unknown): SceneDefinition {
  const r = validateScene(json);
  if (!r.ok) {
    const name = json !== null && typeof json === 'object' && typeof (json as { name?: unknown }).name === 'string' ? (json as { name: string }).name : '(unnamed)';
    throw new SceneError(name, r.issues);
  }
  return r.value;
}
