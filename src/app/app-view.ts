import { Vector3 } from 'three';
import type { OverlayMode, PotentialTargetMark } from '../render/overlay-helper';
import type { CameraMode } from '../render/camera-rig';
import { OVERLAY_NAMES, SceneView, type FrameInput, type OverlayName } from '../render/scene-view';
import type { TileOrigins } from '../render/layout-view';
import { planTiles, tileOrigin, type TilePlan } from '../sim/scene/scene-tiling';
import { Flag } from '../sim/world/world';
import type { AppController, FrameSink } from './app-controller';
import { fillHelp } from './help-popover';
import { HumanoidPanel } from './humanoid-panel';
import { InspectorView } from './inspector-view';
import { MessageOverlay } from './message-overlay';
import type { ShellLayout } from './shell-layout';
import { StatsCounter } from './stats-counter';
import { Toolbar } from './toolbar';

/** Overlays switched on by `O` when none is on. */
const DEFAULT_OVERLAYS: readonly OverlayName[] = ['view-cones', 'proxemic-rings', 'attention-areas', 'potential-targets'];

/**
 * The browser view of the app: draws the controller's simulation with the three.js SceneView
 * after every frame, and runs the shell widgets (toolbar, counter, inspector, help, messages),
 * picking by click, overlay and camera modes. Reads the simulation only; every command goes
 * through the AppController.
 */
export class AppView implements FrameSink {
  readonly view: SceneView;
  readonly toolbar: Toolbar;
  readonly inspector: InspectorView;
  readonly counter: StatsCounter;
  readonly message: MessageOverlay;
  /** The face close-up on a rigged humanoid and the humanoids near the camera. */
  readonly humanoids: HumanoidPanel;
  private gazeMode: OverlayMode = 'all';
  private savedOverlays: Partial<Record<OverlayName, OverlayMode>> = {};
  private lastInspectorMs = -1;
  private readonly frameInput: FrameInput;
  private readonly marks: PotentialTargetMark[] = [];
  private readonly markPool: PotentialTargetMark[] = [];
  private downX = 0;
  private downY = 0;
  private readonly tmpV = new Vector3();
  /** Frames drawn (for tests waiting on a fresh frame). */
  frames = 0;
  /** Wall time of the last frame's view update and draw call submission, milliseconds. */
  renderMs = 0;
  /** Longest such time over the last ~2 seconds, milliseconds. */
  renderMsMax = 0;
  private renderWinStart = -1;
  private renderWinMax = 0;

  constructor(readonly app: AppController, readonly shell: ShellLayout, sceneLabels: { name: string; label: string }[]) {
    this.view = new SceneView(shell.canvas);
    this.message = new MessageOverlay(shell.viewport);
    this.humanoids = new HumanoidPanel(shell.viewport, this.view);
    this.counter = new StatsCounter(shell.counter);
    this.inspector = new InspectorView(shell.inspector, () => app.select(null));
    this.toolbar = new Toolbar(shell.toolbar, app, this, sceneLabels);
    fillHelp(shell.help, () => this.toggleHelp(false));
    this.frameInput = {
      world: app.sim.world,
      config: app.sim.config,
      selectedSlot: -1,
      reasons: app.reasons,
      potentialTargets: (slot) => this.potentialTargetsOf(slot),
    };
    this.onRestart();
    app.on('restart', () => this.onRestart());
    app.on('state', () => {
      this.toolbar.sync();
      this.lastInspectorMs = -1;
    });
    app.on('error', (e) => {
      this.message.show('The simulation stopped', [
        `An error was thrown in simulation step ${e.stepIndex} (t = ${e.time.toFixed(2)} s): ${e.message}`,
        'The picture shows the last good state. The trace recorded so far can still be exported.',
      ], [
        { label: 'Export trace so far', run: () => this.downloadTrace() },
        { label: 'Restart', run: () => { this.message.hide(); app.restart(); } },
      ]);
    });
    const canvas = shell.canvas;
    canvas.addEventListener('pointerdown', (e) => {
      this.downX = e.clientX;
      this.downY = e.clientY;
    });
    canvas.addEventListener('pointerup', (e) => {
      if (Math.hypot(e.clientX - this.downX, e.clientY - this.downY) > 5) return;
      this.pickAt(e.clientX, e.clientY);
    });
    const onResize = () => this.resize();
    window.addEventListener('resize', onResize);
    this.resize();
  }

  /** Rebuilds the static layout for the controller's (new) scene and tiles. */
  private onRestart(): void {
    const sim = this.app.sim;
    const scene = this.app.scene;
    const crowd = sim.crowd as unknown as { layout?: { plan?: TilePlan }; agents?: { door?: Float64Array } };
    const agents = crowd.agents;
    this.view.busDoors.doorOpening = (slot) => {
      const d = agents?.door;
      return d && slot < d.length ? d[slot]! : null;
    };
    const plan = crowd.layout?.plan ?? planTiles(scene, sim.config.crowd.scale, sim.config.crowd.subjects ?? scene.defaultSubjects);
    const tiles: TileOrigins = { count: plan.tiles, origin: (t, out) => tileOrigin(plan, t, out) };
    this.view.setScene(scene, tiles, this.focusPoint());
    this.frameInput.world = sim.world;
    this.setCameraMode('orbit');
    this.toolbar.sync();
    this.message.hide();
  }

  /** Where the camera looks at first: the middle of the subjects (tile 0), else the near kerb. */
  private focusPoint(): { x: number; y: number } {
    const w = this.app.sim.world;
    let sx = 0;
    let sy = 0;
    let n = 0;
    for (let i = 0; i < w.count && n < 64; i++) {
      if (!w.isActive(i) || !w.has(i, Flag.subject)) continue;
      sx += w.posX[i]!;
      sy += w.posY[i]!;
      n++;
    }
    const scene = this.app.scene;
    if (scene.situation === 'walking') {
      // Walking subjects spread along the whole stretch: look at its middle, on their sidewalk.
      const g = scene.layout.ground;
      return { x: Math.max(g.xMin, Math.min(g.xMax, n > 0 ? sx / n : (g.xMin + g.xMax) / 2)), y: n > 0 ? sy / n : scene.layout.road.yMax + 1 };
    }
    return n > 0 ? { x: sx / n, y: sy / n } : { x: 0, y: scene.layout.road.yMax + 1 };
  }

  resize(): void {
    const r = this.shell.viewport.getBoundingClientRect();
    this.view.resize(Math.max(1, Math.floor(r.width)), Math.max(1, Math.floor(r.height)));
  }

  /** FrameSink: draw the current state (after a crash: only the camera moves, the layers keep the last good state). */
  frame(app: AppController): void {
    const f = this.frameInput;
    f.world = app.sim.world;
    f.config = app.sim.config;
    f.selectedSlot = app.selectedSlot();
    if (app.selectedUid !== null && f.selectedSlot < 0) app.select(null);
    const t0 = performance.now();
    this.humanoids.beforeRender(f.world);
    this.view.render(f, app.crashed === null);
    this.humanoids.afterRender(f.world, f.selectedSlot);
    this.frames++;
    const now = performance.now();
    this.renderMs = now - t0;
    this.renderWinMax = Math.max(this.renderWinMax, this.renderMs);
    if (this.renderWinStart < 0 || now - this.renderWinStart > 2000) {
      this.renderMsMax = this.renderWinMax;
      this.renderWinMax = this.renderMs;
      this.renderWinStart = now;
    }
    this.renderMsMax = Math.max(this.renderMsMax, this.renderMs);
    this.counter.update(app, this.view.stats, now);
    if (this.lastInspectorMs < 0 || now - this.lastInspectorMs > 250) {
      this.lastInspectorMs = now;
      this.inspector.update(app);
    }
  }

  /** Selects the person under the client point (or deselects on a miss). Returns the uid or null. */
  pickAt(clientX: number, clientY: number): number | null {
    const r = this.shell.canvas.getBoundingClientRect();
    const nx = ((clientX - r.left) / r.width) * 2 - 1;
    const ny = -((clientY - r.top) / r.height) * 2 + 1;
    const w = this.app.sim.world;
    const slot = this.view.picker.pick(w, this.view.rig.camera, nx, ny);
    const uid = slot >= 0 ? w.uid[slot]! : null;
    this.app.select(uid);
    this.lastInspectorMs = -1;
    return uid;
  }

  /** Client (CSS pixel) coordinates where a person's chest is drawn, or null if off screen (for tests). */
  screenPointOf(uid: number): { x: number; y: number } | null {
    const slot = this.app.slotOf(uid);
    if (slot < 0) return null;
    const w = this.app.sim.world;
    const v = this.tmpV.set(w.posX[slot]!, w.height[slot]! * 0.55, -w.posY[slot]!).project(this.view.rig.camera);
    if (v.z > 1 || Math.abs(v.x) > 1 || Math.abs(v.y) > 1) return null;
    const r = this.shell.canvas.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  private potentialTargetsOf(slot: number): readonly PotentialTargetMark[] | null {
    const w = this.app.sim.world;
    const info = this.app.inspect(w.uid[slot]!);
    if (!info) return null;
    this.marks.length = 0;
    let k = 0;
    for (const t of info.targets) {
      if (!t.potential) continue;
      const s = this.app.slotOf(t.uid);
      if (s < 0) continue;
      const m = this.markPool[k] ?? (this.markPool[k] = { slot: 0, area: 0 });
      m.slot = s;
      m.area = t.area;
      this.marks.push(m);
      k++;
    }
    return this.marks;
  }

  // ------------------------------------------------------------ ToolbarTarget / ShortcutTarget

  setOverlay(name: OverlayName, mode: OverlayMode): void {
    this.view.overlays[name].mode = mode;
    this.toolbar?.sync();
  }

  overlayMode(name: OverlayName): OverlayMode {
    return this.view.overlays[name].mode;
  }

  setGazeLines(mode: OverlayMode): void {
    this.gazeMode = mode;
    this.view.gazeLines.mode = mode;
    this.view.targetHighlight.enabled = mode !== 'off';
    this.toolbar?.sync();
  }

  gazeLinesMode(): OverlayMode {
    return this.gazeMode;
  }

  setCameraMode(mode: CameraMode): void {
    this.view.rig.setMode(mode);
    this.toolbar?.sync();
  }

  cameraMode(): CameraMode {
    return this.view.rig.mode;
  }

  toggleCameraMode(mode: 'follow' | 'first-person'): void {
    this.setCameraMode(this.view.rig.mode === mode ? 'orbit' : mode);
  }

  /** O: all overlays off (remembering them), or back on (the remembered set, else a default set). */
  toggleOverlays(): void {
    const on = OVERLAY_NAMES.filter((n) => this.view.overlays[n].mode !== 'off');
    if (on.length > 0) {
      this.savedOverlays = {};
      for (const n of on) {
        this.savedOverlays[n] = this.view.overlays[n].mode;
        this.view.overlays[n].mode = 'off';
      }
    } else {
      const saved = Object.keys(this.savedOverlays).length > 0 ? this.savedOverlays : null;
      const mode: OverlayMode = this.app.selectedUid !== null ? 'selected' : 'all';
      for (const n of OVERLAY_NAMES) {
        const m = saved ? saved[n] : DEFAULT_OVERLAYS.includes(n) ? mode : undefined;
        if (m) this.view.overlays[n].mode = m;
      }
    }
    this.toolbar.sync();
  }

  escape(): void {
    if (!this.shell.help.classList.contains('hidden')) {
      this.toggleHelp(false);
      return;
    }
    this.setCameraMode('orbit');
    this.app.select(null);
  }

  toggleHelp(show?: boolean): void {
    const hidden = this.shell.help.classList.contains('hidden');
    const next = show ?? hidden;
    this.shell.help.classList.toggle('hidden', !next);
  }

  /** Saves the trace so far as a JSON file (download link from a Blob). */
  downloadTrace(): void {
    const trace = this.app.trace.exportTrace();
    if (!trace) {
      this.notice(this.app.trace.offReason ?? 'no trace recorded');
      return;
    }
    const blob = new Blob([JSON.stringify(trace)], { type: 'application/json' });
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = `trace-${this.app.scene.name}-seed${this.app.config.seed}-t${Math.round(this.app.sim.time)}.json`;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  /** Shows a short notice line under the toolbar. */
  notice(text: string): void {
    this.shell.notices.textContent = text;
  }
}
