import type { Vector3 } from 'three';
import type { GroundVector } from '../host-entities';

/**
 * Between three.js (y up) and the library's ground frame: sim (x, y) on the ground and height h
 * are three (x, h, -y), and a facing (radians, counter-clockwise from +x seen from above) is a
 * rotation about three's +Y. Characters face +Z by default (glTF's convention).
 */

/** The library's ground point of a three.js position (its height is `v.y`). */
export function groundOf(v: Vector3, out: GroundVector = { x: 0, y: 0 }): GroundVector {
  out.x = v.x;
  out.y = -v.z;
  return out;
}

/** The three.js position of ground point `p` at height `h`, into `out`. */
export function toThree(p: GroundVector, h: number, out: Vector3): Vector3 {
  return out.set(p.x, h, -p.y);
}

/** Facing (library) of a character whose `rotation.y` is `rotationY` and that faces `forward` (+Z by default) at rotation 0. */
export function facingOf(rotationY: number, forward: { x: number; z: number } = { x: 0, z: 1 }): number {
  return rotationY + Math.atan2(-forward.z, forward.x);
}

/** The `rotation.y` that makes a character facing `forward` at rotation 0 face `facing` (library radians). */
export function rotationYOf(facing: number, forward: { x: number; z: number } = { x: 0, z: 1 }): number {
  return facing - Math.atan2(-forward.z, forward.x);
}
