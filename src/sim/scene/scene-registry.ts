import busstopJson from '../../../data/scenes/busstop.json';
import streetJson from '../../../data/scenes/street.json';
import { loadScene } from './scene-loader';
import type { SceneDefinition } from './scene-schema';

/**
 * The built-in scenes, imported statically from data/scenes/*.json (works in node through tsx
 * and vitest, and in the browser through vite). Each is validated once at import time; callers get
 * a fresh copy so that no one can change the registry's scenes. Reading scene files from disk is
 * for src/cli (node fs does not belong in src/sim): parse the file, then call `loadScene`.
 */
const BUILT_IN: readonly SceneDefinition[] = [loadScene(busstopJson), loadScene(streetJson)];

/** Names of the built-in scenes, in a fixed order. */
export function sceneNames(): string[] {
  return BUILT_IN.map((s) => s.name);
}

/** A fresh copy of the built-in scene `name`; throws an Error naming the known scenes if there is none. */
export function getScene(name: string): SceneDefinition {
  for (const s of BUILT_IN) if (s.name === name) return JSON.parse(JSON.stringify(s)) as SceneDefinition;
  throw new Error(`Unknown scene "${name}"; expected one of: ${sceneNames().join(', ')}`);
}
