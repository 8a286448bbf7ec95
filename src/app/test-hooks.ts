import { Flag } from '../sim/world/world';
import type { AppController } from './app-controller';
import type { AppView } from './app-view';

/**
 * The read-only hook the end-to-end tests (and curious users in the console) use:
 * `window.__idleGaze`. Data only, no code evaluation:
 * - `app`: the AppController (commands such as `app.restart(cfg)` and `app.select(uid)` go through it);
 * - `view`: the AppView (overlay and camera modes, picking; `view.humanoids`: the face close-up and the humanoids near the camera);
 * - `ready`: resolves once the first frame has been drawn (rejects if the app could not start);
 * - `stats()`: { drawCalls, triangles, people, subjects, fps, simMs, simFrameMs, simMsMax, stepsPerFrameMax, renderMs, renderMsMax, behind, speedRatio,
 *   time, stepIndex, frames, paused, crashed, selectedUid, scene };
 * - `subjects()`: uids of the live subjects, ascending slot order;
 * - `screenPointOf(uid)`: client pixel point of a person's chest, or null off screen;
 * - `framesDrawn()`: number of frames drawn so far;
 * - `drawnLayers()`: names of the objects drawn in the last frame (one draw call each);
 * - `layerNames()`: names of every drawable object, drawn or not (a fixed set).
 */
export interface IdleGazeTestHook {
  app: AppController | null;
  view: AppView | null;
  ready: Promise<void>;
  error: string | null;
  stats(): Record<string, number | boolean | string | null>;
  subjects(): number[];
  screenPointOf(uid: number): { x: number; y: number } | null;
  framesDrawn(): number;
  drawnLayers(): string[];
  layerNames(): string[];
}

declare global {
  interface Window {
    __idleGaze?: IdleGazeTestHook;
  }
}

/** Installs `window.__idleGaze` for a started app. */
export function installTestHook(app: AppController, view: AppView, ready: Promise<void>): IdleGazeTestHook {
  const hook: IdleGazeTestHook = {
    app,
    view,
    ready,
    error: null,
    stats: () => ({
      drawCalls: view.view.stats.drawCalls,
      triangles: view.view.stats.triangles,
      people: view.view.stats.people,
      subjects: app.subjectCount(),
      fps: app.stats.fps,
      simMs: app.stats.simMs,
      simFrameMs: app.stats.simFrameMs,
      simMsMax: app.stats.simMsMax,
      stepsPerFrameMax: app.stats.stepsPerFrameMax,
      renderMs: view.renderMs,
      renderMsMax: view.renderMsMax,
      behind: app.stats.behind,
      speedRatio: app.stats.speedRatio,
      time: app.sim.time,
      stepIndex: app.sim.stepIndex,
      frames: view.frames,
      paused: app.paused,
      crashed: app.crashed ? app.crashed.message : null,
      selectedUid: app.selectedUid,
      scene: app.scene.name,
    }),
    subjects: () => {
      const w = app.sim.world;
      const out: number[] = [];
      for (let i = 0; i < w.count; i++) if ((w.flags[i]! & (Flag.active | Flag.subject)) === (Flag.active | Flag.subject)) out.push(w.uid[i]!);
      return out;
    },
    screenPointOf: (uid) => view.screenPointOf(uid),
    framesDrawn: () => view.frames,
    drawnLayers: () => view.view.drawnLayers(),
    layerNames: () => view.view.layerNames(),
  };
  window.__idleGaze = hook;
  return hook;
}

/** Installs a hook for an app that could not start (for example without WebGL): `ready` rejects. */
export function installFailedHook(reason: string): void {
  const ready = Promise.reject(new Error(reason));
  ready.catch(() => undefined);
  window.__idleGaze = {
    app: null,
    view: null,
    ready,
    error: reason,
    stats: () => ({ error: reason }),
    subjects: () => [],
    screenPointOf: () => null,
    framesDrawn: () => 0,
    drawnLayers: () => [],
    layerNames: () => [],
  };
}
