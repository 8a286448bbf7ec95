import { Plane, Raycaster, Vector2, Vector3, type Camera } from 'three';
import { Flag, type World } from '../sim/world/world';

/** Furthest a click may land from a person's centre and still pick them, metres. */
export const PICK_RADIUS_M = 0.6;

/**
 * The person nearest to the ground point (x, y) (sim metres) within `radiusM`, or -1: a cheap
 * proxy for picking (a linear scan over the world's positions; no per-person meshes).
 */
export function nearestPersonSlot(world: World, x: number, y: number, radiusM = PICK_RADIUS_M): number {
  let best = -1;
  let bestD2 = radiusM * radiusM;
  const need = Flag.active | Flag.person;
  for (let i = 0; i < world.count; i++) {
    if ((world.flags[i]! & need) !== need) continue;
    const dx = world.posX[i]! - x;
    const dy = world.posY[i]! - y;
    const d2 = dx * dx + dy * dy;
    if (d2 <= bestD2) {
      bestD2 = d2;
      best = i;
    }
  }
  return best;
}

/**
 * Picks people under the pointer: casts the camera ray through the pointer onto horizontal
 * planes at a few body heights (feet, hips, chest) and keeps the nearest person to any hit, so a
 * click on the torso or the feet both work from an oblique camera. Scratch objects are reused.
 */
export class PersonPicker {
  private readonly ray = new Raycaster();
  private readonly ndc = new Vector2();
  private readonly hit = new Vector3();
  private readonly plane = new Plane(new Vector3(0, 1, 0), 0);
  private static readonly HEIGHTS = [0, 0.9, 1.3];

  /** Slot of the picked person, or -1. `ndcX`, `ndcY` are normalised device coordinates (-1..1). */
  pick(world: World, camera: Camera, ndcX: number, ndcY: number): number {
    this.ndc.set(ndcX, ndcY);
    this.ray.setFromCamera(this.ndc, camera);
    let best = -1;
    let bestD = Infinity;
    for (const h of PersonPicker.HEIGHTS) {
      this.plane.constant = -h;
      if (!this.ray.ray.intersectPlane(this.plane, this.hit)) continue;
      const slot = nearestPersonSlot(world, this.hit.x, -this.hit.z);
      if (slot < 0) continue;
      const dx = world.posX[slot]! - this.hit.x;
      const dy = world.posY[slot]! + this.hit.z;
      const d = dx * dx + dy * dy;
      if (d < bestD) {
        bestD = d;
        best = slot;
      }
    }
    return best;
  }

  /** The ground point (sim x, y) under the pointer, or null if the ray misses the ground. */
  groundPoint(camera: Camera, ndcX: number, ndcY: number, out: { x: number; y: number }): { x: number; y: number } | null {
    this.ndc.set(ndcX, ndcY);
    this.ray.setFromCamera(this.ndc, camera);
    this.plane.constant = 0;
    if (!this.ray.ray.intersectPlane(this.plane, this.hit)) return null;
    out.x = this.hit.x;
    out.y = -this.hit.z;
    return out;
  }
}
