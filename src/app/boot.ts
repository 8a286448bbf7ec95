import { configWith } from '../sim/config/defaults';
import { getScene, sceneNames } from '../sim/scene/scene-registry';
import { Flag } from '../sim/world/world';
import { AppController } from './app-controller';
import { AppView } from './app-view';
import { el } from './dom';
import { bindShortcuts } from './keyboard-shortcuts';
import { buildShell, type ShellLayout } from './shell-layout';
import { installFailedHook, installTestHook } from './test-hooks';
import { parseUrlOptions } from './url-options';
import { webglAvailable } from './webgl-support';

/** What the panel (src/ui) gets when the app has started: the controller and the shell's containers. */
export interface StartedApp {
  app: AppController;
  view: AppView;
  shell: ShellLayout;
}

/**
 * Starts the browser app in `root`: reads the link's options (?scene=..., see url-options.ts),
 * checks WebGL (a clear message instead of a blank page when it is missing), builds the shell,
 * creates the controller (default scene: street) and the view, binds the shortcuts, installs the
 * test hook, and starts the loop. Returns null when the app cannot start.
 */
export function bootApp(root: HTMLElement, search: string): StartedApp | null {
  const names = sceneNames();
  const opts = parseUrlOptions(search, names);
  const gl = webglAvailable();
  if (!gl.ok) {
    root.appendChild(
      el('div', { id: 'webgl-error', className: 'fatal', attrs: { role: 'alert' } }, [
        el('h1', { text: 'This sandbox needs WebGL' }),
        el('p', { text: `The 3D view cannot start: ${gl.reason}.` }),
        el('p', { text: 'Enable hardware acceleration (or WebGL) in the browser settings, or try another browser. The simulation itself also runs headless: npm run sim.' }),
      ]),
    );
    installFailedHook(`webgl unavailable: ${gl.reason}`);
    return null;
  }
  const shell = buildShell(root);
  const patch: Record<string, unknown> = { scene: opts.scene ?? 'street' };
  if (opts.seed !== null) patch.seed = opts.seed;
  if (opts.scale !== null || opts.subjects !== null) {
    patch.crowd = { ...(opts.scale !== null ? { scale: opts.scale } : {}), ...(opts.subjects !== null ? { subjects: opts.subjects } : {}) };
  }
  const config = configWith(patch);
  const app = new AppController(config, { trace: opts.trace ?? 'auto' });
  const labels = names.map((n) => ({ name: n, label: getScene(n).label }));
  const view = new AppView(app, shell, labels);
  app.sink = view;
  for (const [name, mode] of Object.entries(opts.overlays)) view.setOverlay(name as keyof typeof opts.overlays, mode);
  if (opts.speed !== null) app.setTimeScale(opts.speed);
  if (opts.paused) app.setPaused(true);
  if (opts.problems.length > 0) view.notice(opts.problems.join(' · '));
  else if (app.trace.offReason) view.notice(app.trace.offReason);
  bindShortcuts(app, view, names);
  let resolveReady!: () => void;
  const ready = new Promise<void>((r) => (resolveReady = r));
  const firstFrame = () => {
    if (view.frames > 0) {
      if (opts.selectFirst) {
        const w = app.sim.world;
        for (let i = 0; i < w.count; i++) if (w.isActive(i) && w.has(i, Flag.subject)) { app.select(w.uid[i]!); break; }
      }
      resolveReady();
    } else requestAnimationFrame(firstFrame);
  };
  installTestHook(app, view, ready);
  app.start();
  requestAnimationFrame(firstFrame);
  return { app, view, shell };
}
