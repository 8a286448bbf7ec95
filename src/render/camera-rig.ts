import { PerspectiveCamera, Vector3 } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { World } from '../sim/world/world';
import { eyeCentre, type MutablePoint3 } from './eye-point';

/** Camera modes: free orbit, orbit that follows the selected person, first person from their eyes. */
export type CameraMode = 'orbit' | 'follow' | 'first-person';
export const CAMERA_MODES: readonly CameraMode[] = ['orbit', 'follow', 'first-person'];

/**
 * The viewer's camera: OrbitControls for the free view; `follow` moves the orbit target with the
 * selected person (keeping the camera's offset); `first-person` puts the camera at the midpoint of
 * the selected person's eyes looking along the head's facing (yaw and pitch), i.e. what the
 * subject's head points at. Without a selection, follow and first person behave as orbit.
 */
export class CameraRig {
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  mode: CameraMode = 'orbit';
  /** Height of seated people (see PeopleView.seatedHeightM). */
  seatedHeightM = -1;
  private readonly eye: MutablePoint3 = { x: 0, y: 0, z: 0 };
  private readonly tmp = new Vector3();
  private readonly lastTarget = new Vector3();
  private savedPosition = new Vector3();
  private savedTarget = new Vector3();
  private inFirstPerson = false;

  constructor(dom: HTMLElement, aspect: number) {
    this.camera = new PerspectiveCamera(50, aspect, 0.05, 600);
    this.controls = new OrbitControls(this.camera, dom);
    this.controls.enableDamping = false;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.screenSpacePanning = false;
  }

  /**
   * Frames the sim ground point (x, y) from the camera point (cx, cy) at height `h` (metres):
   * the scenes put the camera over the road looking along the street, so facades never block it.
   */
  frame(x: number, y: number, cx: number, cy: number, h: number): void {
    this.controls.target.set(x, 0.8, -y);
    this.camera.position.set(cx, h, -cy);
    this.camera.lookAt(this.controls.target);
    this.controls.update();
    this.lastTarget.copy(this.controls.target);
  }

  setMode(mode: CameraMode): void {
    if (mode === this.mode) return;
    if (this.inFirstPerson && mode !== 'first-person') this.leaveFirstPerson();
    this.mode = mode;
  }

  /** Called once per frame after the world changed. `slot` is the selected person or -1. */
  update(world: World, slot: number): void {
    const has = slot >= 0 && world.isActive(slot);
    if (this.mode === 'first-person' && has) {
      if (!this.inFirstPerson) {
        this.savedPosition.copy(this.camera.position);
        this.savedTarget.copy(this.controls.target);
        this.inFirstPerson = true;
        this.controls.enabled = false;
      }
      eyeCentre(world, slot, this.seatedHeightM, this.eye);
      const yaw = world.headWorldYaw(slot);
      const pitch = world.headPitch[slot]!;
      // Slightly in front of the eyes so the camera is outside the head.
      const fx = Math.cos(yaw) * Math.cos(pitch);
      const fy = Math.sin(pitch);
      const fz = -Math.sin(yaw) * Math.cos(pitch);
      this.camera.position.set(this.eye.x + fx * 0.06, this.eye.y + fy * 0.06, this.eye.z + fz * 0.06);
      this.tmp.set(this.eye.x + fx * 10, this.eye.y + fy * 10, this.eye.z + fz * 10);
      this.camera.up.set(0, 1, 0);
      this.camera.lookAt(this.tmp);
      return;
    }
    if (this.inFirstPerson) this.leaveFirstPerson();
    if (this.mode === 'follow' && has) {
      this.tmp.set(world.posX[slot]!, 0.9, -world.posY[slot]!);
      const dx = this.tmp.x - this.controls.target.x;
      const dy = this.tmp.y - this.controls.target.y;
      const dz = this.tmp.z - this.controls.target.z;
      this.controls.target.copy(this.tmp);
      this.camera.position.x += dx;
      this.camera.position.y += dy;
      this.camera.position.z += dz;
    }
    this.controls.update();
  }

  private leaveFirstPerson(): void {
    this.inFirstPerson = false;
    this.controls.enabled = true;
    this.camera.position.copy(this.savedPosition);
    this.controls.target.copy(this.savedTarget);
    this.controls.update();
  }

  resize(aspect: number): void {
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
  }

  dispose(): void {
    this.controls.dispose();
  }
}
