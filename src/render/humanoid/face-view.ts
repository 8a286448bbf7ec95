import { Color, DirectionalLight, HemisphereLight, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import type { GazeAngles } from '../../lib/three';
import type { World } from '../../sim/world/world';
import { Palette } from '../palette';
import { readRealisedAngles } from '../../lib/gaze-pose';
import type { DrivenCharacter } from './driven-character';

/** Distance of the face camera in front of the eyes, metres, and its vertical field of view, degrees. */
const FACE_DISTANCE_M = 0.55;
const FACE_FOV_DEG = 28;
/** Standing height a seated subject's character is shown at, metres (the close-up frames the face only). */
const STANDING_M = 1.7;

/**
 * A close-up of the selected subject's face on a rigged character (the built-in humanoid or the
 * user's GLB/VRM): its own small canvas, scene and camera; the character stands facing the camera
 * and takes the subject's realised torso, head, eye and lid angles every frame, so its eyes,
 * head turns and blinks are seen from the front. `render` draws it; it reads the world only.
 */
export class FaceView {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(FACE_FOV_DEG, 1, 0.05, 20);
  character: DrivenCharacter | null = null;
  private readonly pose: GazeAngles = { torsoYaw: 0, headYaw: 0, headPitch: 0, eyeYaw: 0, eyePitch: 0, lid: 0 };
  private readonly v = new Vector3();
  private eyeH = 1.6;

  constructor(readonly canvas: HTMLCanvasElement) {
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio || 1));
    this.scene.background = new Color(Palette.background);
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.6, 2.5, 2);
    this.scene.add(new HemisphereLight(0xf4f6f8, 0x9a9484, 2.2), sun);
  }

  /** Shows `c` (the previous character is taken out, not disposed). */
  setCharacter(c: DrivenCharacter | null): void {
    if (this.character) this.scene.remove(this.character.root);
    this.character = c;
    if (c) {
      c.root.position.set(0, 0, 0);
      c.root.rotation.set(0, Math.atan2(c.forward.x, c.forward.z), 0);
      this.scene.add(c.root);
    }
  }

  resize(width: number, height: number): void {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
  }

  /** Poses the character as the person in `slot` (scaled to its standing height) and draws; `dtS` for the model's own update. */
  render(world: World, slot: number, seatedHeightM: number, dtS: number): void {
    const c = this.character;
    if (!c) return;
    const seated = Math.abs(world.height[slot]! - seatedHeightM) < 0.005;
    const h = seated ? STANDING_M : world.height[slot]!;
    c.root.scale.setScalar(h / c.heightM);
    c.rig.apply(readRealisedAngles(world, slot, this.pose));
    c.tick(dtS);
    // Frame the face: the eyes' height when the model has eyes, else 0.13 m below the top.
    c.root.updateMatrixWorld(true);
    this.eyeH = c.eyes ? c.eyes[0].getWorldPosition(this.v).y : h - 0.13;
    this.camera.position.set(0, this.eyeH + 0.02, FACE_DISTANCE_M);
    this.camera.lookAt(0, this.eyeH - 0.03, 0);
    this.renderer.render(this.scene, this.camera);
  }

  /** Where the character's eyes are drawn, canvas pixels (for tests), or null without eyes. */
  eyePoints(): { x: number; y: number }[] | null {
    const eyes = this.character?.eyes;
    if (!eyes) return null;
    return eyes.map((e) => {
      e.getWorldPosition(this.v).project(this.camera);
      return { x: ((this.v.x + 1) / 2) * this.canvas.width, y: ((1 - this.v.y) / 2) * this.canvas.height };
    });
  }

  dispose(): void {
    this.setCharacter(null);
    this.renderer.dispose();
  }
}
