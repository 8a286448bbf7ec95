import busstopJson from '../../../data/scenes/busstop.json';
import metroJson from '../../../data/scenes/metro.json';
import streetJson from '../../../data/scenes/street.json';
import { loadScene } from './scene-loader';
import type { SceneDefinition } from './scene-schema';

/**
 * The scenes, one per file of data/scenes (docs/scenes.md says how to make one): imported
 * statically (works in node through tsx and vitest, and in the browser through vite), so a new
 * file takes one line here; tests/sim/scene/scene-registry.test.ts fails for a file not listed.
 * Each is validated once at import time; callers get a fresh copy so that no one can change the
 * registry's scenes. The order is that of the app's scene list (keys 1, 2, 3, ...).
 */
const BUILT_IN: readonly SceneDefinition[] = [loadScene(busstopJson), loadScene(streetJson), loadScene(metroJson)];

/** Names of the built-in scenes, in a fixed order. */
export function sceneNames(): string[] {
  return BUILT_IN.map((s) => s.name);
}

/** A fresh copy of the built-in scene `name`; throws an Error naming the known scenes if there is none. */
export function getScene(name: string): SceneDefinition {
  for (const s of BUILT_IN) if (s.name === name) return JSON.parse(JSON.stringify(s)) as SceneDefinition;
  throw new Error(`Unknown scene "${name}"; expected one of: ${sceneNames().join(', ')}`);
}
