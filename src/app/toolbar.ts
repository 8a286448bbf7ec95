import type { OverlayMode } from '../render/overlay-helper';
import { CAMERA_MODES, type CameraMode } from '../render/camera-rig';
import { OVERLAY_NAMES, type OverlayName } from '../render/scene-view';
import type { AppController } from './app-controller';
import { el } from './dom';

/** What the toolbar drives besides the controller (the view's overlays and camera). */
export interface ToolbarTarget {
  setOverlay(name: OverlayName, mode: OverlayMode): void;
  overlayMode(name: OverlayName): OverlayMode;
  setGazeLines(mode: OverlayMode): void;
  gazeLinesMode(): OverlayMode;
  setCameraMode(mode: CameraMode): void;
  cameraMode(): CameraMode;
  toggleHelp(): void;
}

export const OVERLAY_LABELS: Record<OverlayName, string> = {
  'view-cones': 'View cones',
  'proxemic-rings': 'Proxemic rings',
  'blind-cones': 'Blind cones',
  'attention-areas': 'Attention areas',
  'potential-targets': 'Potential targets',
};

export const TIME_SCALES = [0.25, 0.5, 1, 2, 4] as const;

function select<T extends string>(id: string, label: string, options: readonly { value: T; text: string }[], onChange: (v: T) => void): HTMLSelectElement {
  const s = el('select', { id, title: label, attrs: { 'aria-label': label } });
  for (const o of options) s.appendChild(el('option', { text: o.text, attrs: { value: o.value } }));
  s.addEventListener('change', () => onChange(s.value as T));
  return s;
}

const MODE_OPTIONS: readonly { value: OverlayMode; text: string }[] = [
  { value: 'off', text: 'off' },
  { value: 'selected', text: 'selected' },
  { value: 'all', text: 'all' },
];

/**
 * The toolbar: scene, pause/play, step, time scale, one selector per overlay (off / selected /
 * all subjects), gaze lines, camera mode and help. `sync()` refreshes it from the state.
 */
export class Toolbar {
  private readonly sceneSel: HTMLSelectElement;
  private readonly playBtn: HTMLButtonElement;
  private readonly scaleSel: HTMLSelectElement;
  private readonly overlaySel = new Map<OverlayName, HTMLSelectElement>();
  private readonly gazeSel: HTMLSelectElement;
  private readonly camSel: HTMLSelectElement;

  constructor(parent: HTMLElement, private readonly app: AppController, private readonly target: ToolbarTarget, sceneLabels: { name: string; label: string }[]) {
    this.sceneSel = select('scene-select', 'Scene', sceneLabels.map((s) => ({ value: s.name, text: s.label })), (v) => app.setScene(v));
    this.playBtn = el('button', { id: 'play-pause', text: 'Pause', title: 'Pause or play (Space)', attrs: { type: 'button' } });
    this.playBtn.addEventListener('click', () => app.togglePause());
    const stepBtn = el('button', { id: 'step', text: 'Step', title: 'Single step (. or N)', attrs: { type: 'button' } });
    stepBtn.addEventListener('click', () => app.stepOnce());
    this.scaleSel = select('time-scale', 'Time scale', TIME_SCALES.map((s) => ({ value: String(s), text: `${s}×` })), (v) => app.setTimeScale(Number(v)));
    const group = (label: string, ...children: HTMLElement[]) => el('label', { className: 'tool-group' }, [el('span', { text: label }), ...children]);
    parent.append(group('Scene', this.sceneSel), this.playBtn, stepBtn, group('Speed', this.scaleSel));
    this.gazeSel = select('overlay-gaze-lines', 'Gaze lines', MODE_OPTIONS, (v) => target.setGazeLines(v));
    parent.appendChild(group('Gaze', this.gazeSel));
    for (const name of OVERLAY_NAMES) {
      const s = select(`overlay-${name}`, OVERLAY_LABELS[name], MODE_OPTIONS, (v) => target.setOverlay(name, v));
      this.overlaySel.set(name, s);
      parent.appendChild(group(OVERLAY_LABELS[name], s));
    }
    this.camSel = select('camera-mode', 'Camera', CAMERA_MODES.map((m) => ({ value: m, text: m })), (v) => target.setCameraMode(v));
    parent.appendChild(group('Camera', this.camSel));
    const helpBtn = el('button', { id: 'help-button', text: '?', title: 'Keyboard shortcuts (?)', attrs: { type: 'button' } });
    helpBtn.addEventListener('click', () => target.toggleHelp());
    parent.appendChild(helpBtn);
    this.sync();
  }

  sync(): void {
    this.sceneSel.value = this.app.scene.name;
    this.playBtn.textContent = this.app.paused ? 'Play' : 'Pause';
    this.playBtn.setAttribute('aria-pressed', String(this.app.paused));
    this.scaleSel.value = String(this.app.timeScale);
    for (const [name, s] of this.overlaySel) s.value = this.target.overlayMode(name);
    this.gazeSel.value = this.target.gazeLinesMode();
    this.camSel.value = this.target.cameraMode();
  }
}
