import { CrowdHumanoids } from '../render/humanoid/crowd-humanoids';
import { builtInCharacter, type DrivenCharacter } from '../render/humanoid/driven-character';
import { FaceView } from '../render/humanoid/face-view';
import { loadCharacterFile } from '../render/humanoid/character-file';
import type { SceneView } from '../render/scene-view';
import type { World } from '../sim/world/world';
import { el } from './dom';

/** Size of the face close-up, CSS pixels. */
const FACE_W = 240;
const FACE_H = 200;

/**
 * The rigged-humanoid corner of the viewport: the face close-up of the selected subject on the
 * built-in humanoid or on the user's own GLB/VRM (file input), and the switch that puts the
 * built-in humanoid on every subject near the camera (src/render/humanoid). Reads the world only.
 */
export class HumanoidPanel {
  readonly root: HTMLElement;
  readonly face: FaceView;
  readonly crowd = new CrowdHumanoids();
  readonly status: HTMLElement;
  readonly nearToggle: HTMLInputElement;
  readonly fileInput: HTMLInputElement;
  private readonly faceBox: HTMLElement;
  private readonly hint: HTMLElement;
  private builtIn: DrivenCharacter | null = null;
  private user: DrivenCharacter | null = null;
  private builtInGender = -1;
  private mask = new Uint8Array(0);
  private lastMs = -1;
  /** Frames the face view drew (for tests waiting on a fresh one). */
  faceFrames = 0;

  constructor(parent: HTMLElement, private readonly view: SceneView) {
    const canvas = el('canvas', { id: 'face-canvas', attrs: { 'aria-label': 'Face of the selected subject', width: String(FACE_W), height: String(FACE_H) } });
    this.hint = el('p', { className: 'humanoid-hint', text: 'Click a subject to see its face on a rigged humanoid.' });
    this.status = el('p', { id: 'character-status', className: 'humanoid-status', attrs: { 'aria-live': 'polite' } });
    this.nearToggle = el('input', { id: 'humanoids-near', attrs: { type: 'checkbox' } });
    this.fileInput = el('input', { id: 'character-file', attrs: { type: 'file', accept: '.glb,.vrm,model/gltf-binary' } });
    const builtInBtn = el('button', { id: 'character-builtin', text: 'Built-in', title: 'Back to the built-in humanoid', attrs: { type: 'button' } });
    this.faceBox = el('div', { id: 'face-box', className: 'hidden' }, [canvas]);
    this.root = el('section', { id: 'humanoid-box', attrs: { 'aria-label': 'Rigged humanoid' } }, [
      el('h2', { text: 'Face' }),
      this.faceBox,
      this.hint,
      el('label', { className: 'humanoid-row', title: 'The built-in rigged humanoid for up to 8 subjects nearest the camera' }, [this.nearToggle, ' Humanoids near the camera']),
      el('div', { className: 'humanoid-row' }, [
        el('label', { className: 'file-button', title: 'Your own character (GLB, or VRM 0.x / 1.0), driven as the selected subject' }, ['Load GLB/VRM…', this.fileInput]),
        builtInBtn,
      ]),
      this.status,
    ]);
    parent.appendChild(this.root);
    this.face = new FaceView(canvas);
    this.face.resize(FACE_W, FACE_H);
    view.scene.add(this.crowd.group);
    this.nearToggle.addEventListener('change', () => (this.crowd.enabled = this.nearToggle.checked));
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) void this.loadFile(f.name, f.arrayBuffer());
      this.fileInput.value = '';
    });
    builtInBtn.addEventListener('click', () => this.useBuiltIn());
    this.setStatus('built-in humanoid');
  }

  /** Loads the user's character; on failure the current one stays and the status says why. */
  async loadFile(name: string, data: Promise<ArrayBuffer> | ArrayBuffer): Promise<boolean> {
    this.setStatus(`loading ${name}…`);
    try {
      const c = await loadCharacterFile(name, await data);
      this.user?.dispose();
      this.user = c;
      this.face.setCharacter(c);
      this.setStatus(c.label);
      return true;
    } catch (e) {
      this.setStatus(`not loaded: ${e instanceof Error ? e.message : String(e)}`, true);
      return false;
    }
  }

  useBuiltIn(): void {
    this.user?.dispose();
    this.user = null;
    this.builtInGender = -1;
    this.setStatus('built-in humanoid');
  }

  private setStatus(text: string, error = false): void {
    this.status.textContent = `Character: ${text}`;
    this.status.classList.toggle('error', error);
  }

  /** Before the scene is drawn: humanoids on the subjects near the camera, their block figures hidden. */
  beforeRender(world: World): void {
    if (!this.crowd.enabled && this.view.people.hidden === null) return;
    this.mask = this.crowd.update(world, this.view.rig.camera, this.view.people.seatedHeightM, this.mask);
    this.view.people.hidden = this.crowd.enabled ? this.mask : null;
  }

  /** After the scene: the face close-up of the selected person (a person of the world), or the hint. */
  afterRender(world: World, selectedSlot: number): void {
    const now = performance.now();
    const dt = this.lastMs < 0 ? 0 : Math.min(0.1, (now - this.lastMs) / 1000);
    this.lastMs = now;
    const show = selectedSlot >= 0 && world.isActive(selectedSlot);
    this.faceBox.classList.toggle('hidden', !show);
    this.hint.classList.toggle('hidden', show);
    if (!show) return;
    if (!this.user) {
      const g = world.gender[selectedSlot]!;
      if (g !== this.builtInGender) {
        this.builtIn?.dispose();
        this.builtIn = builtInCharacter(g);
        this.builtInGender = g;
      }
      if (this.face.character !== this.builtIn) this.face.setCharacter(this.builtIn);
    }
    this.face.render(world, selectedSlot, this.view.people.seatedHeightM, dt);
    this.faceFrames++;
  }

  dispose(): void {
    this.face.dispose();
    this.crowd.dispose();
    this.builtIn?.dispose();
    this.user?.dispose();
  }
}
