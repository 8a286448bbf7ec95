import type { BufferGeometry } from 'three';
import { CylinderGeometry } from 'three';
import { box, cylinder, merge, painted } from './part-geometry';
import { Palette } from './palette';

/**
 * Unit models of the scene's objects, facing +X. "Box" kinds are built in a unit cube
 * x, z in [-0.5, 0.5], y in [0, 1] and scaled per instance to the entity's length (2 halfLength),
 * height and width (2 halfWidth); "pole" kinds are built in metres and scaled only in height.
 */

/** A facade block: wall with a darker plinth and cornice. */
export function facadeGeometry(): BufferGeometry {
  return merge([
    box(1, 1, 1, 0xffffff, 0, 0.5, 0),
    box(1.01, 0.04, 1.01, 0xc8c8c8, 0, 0.02, 0),
    box(1.02, 0.02, 1.02, 0xe6e6e6, 0, 0.99, 0),
  ]);
}

/** A shop window: frame with glass on both long faces, a sill and an awning band. */
export function shopGeometry(): BufferGeometry {
  return merge([
    box(1, 1, 1, Palette.shopFrame, 0, 0.5, 0),
    box(0.92, 0.72, 1.02, Palette.shopWindow, 0, 0.5, 0),
    box(1.04, 0.08, 1.06, 0xd9d4c7, 0, 0.04, 0),
    box(1.06, 0.1, 1.1, 0x9c5b4a, 0, 0.95, 0),
  ]);
}

/**
 * A bus shelter: roof, back glass wall along its length, glass ends and four posts. Unit box;
 * the open side is local +Z, which is the entity's right (sim -y when the yaw is 0: the road
 * side of the built-in bus stop), the back wall on its left.
 */
export function shelterGeometry(): BufferGeometry {
  const post = 0.03;
  return merge([
    box(1.04, 0.04, 1.04, Palette.shelter, 0, 0.98, 0),
    box(0.98, 0.86, 0.04, Palette.shelterGlass, 0, 0.52, -0.47),
    box(0.02, 0.86, 0.7, Palette.shelterGlass, 0.49, 0.52, -0.1),
    box(0.02, 0.86, 0.7, Palette.shelterGlass, -0.49, 0.52, -0.1),
    box(post, 1, post, Palette.shelter, -0.48, 0.5, 0.48),
    box(post, 1, post, Palette.shelter, -0.48, 0.5, -0.48),
    box(post, 1, post, Palette.shelter, 0.48, 0.5, 0.48),
    box(post, 1, post, Palette.shelter, 0.48, 0.5, -0.48),
  ]);
}

/** A bench: seat, a backrest on its left (local -Z, like the shelter's back wall) and legs. Unit box. */
export function benchGeometry(): BufferGeometry {
  return merge([
    box(1, 0.12, 1, Palette.bench, 0, 0.94, 0),
    box(1, 0.9, 0.14, Palette.bench, 0, 1.45, -0.43),
    box(0.06, 0.9, 0.8, 0x4a4f55, 0.42, 0.45, 0),
    box(0.06, 0.9, 0.8, 0x4a4f55, -0.42, 0.45, 0),
  ]);
}

/** A timetable sign: pole and a plate at the top, in metres for a 2.5 m sign (scaled in height). */
export function signGeometry(): BufferGeometry {
  return merge([
    cylinder(0.04, 0.04, 1, 0x6a7077, 0, 0, 0, 8),
    box(0.06, 0.32, 0.55, Palette.sign, 0, 0.82, 0),
    box(0.07, 0.1, 0.3, 0xf0e6b8, 0, 0.92, 0),
  ]);
}

/** A bin: a cylinder of unit radius and height with a lid rim (scaled by radius and height). */
export function binGeometry(): BufferGeometry {
  return merge([cylinder(0.45, 0.4, 0.95, Palette.bin, 0, 0, 0, 12), cylinder(0.5, 0.5, 0.05, 0x3d4a40, 0, 0.95, 0, 12)]);
}

/** A street lamp in metres for unit height: pole and a lantern on top (symmetric, so any yaw reads). */
export function lampGeometry(): BufferGeometry {
  return merge([
    cylinder(0.02, 0.03, 0.94, Palette.lamp, 0, 0, 0, 6),
    cylinder(0.05, 0.03, 0.02, Palette.lamp, 0, 0.92, 0, 6),
    cylinder(0.06, 0.045, 0.05, Palette.lampLight, 0, 0.94, 0, 6),
    cylinder(0.015, 0.07, 0.015, Palette.lamp, 0, 0.99, 0, 6),
  ]);
}

/** A picket (bollard) in metres for unit height. */
export function picketGeometry(): BufferGeometry {
  return merge([
    cylinder(0.07, 0.075, 0.92, Palette.picket, 0, 0, 0, 8),
    cylinder(0.035, 0.07, 0.06, Palette.picket, 0, 0.92, 0, 8),
    cylinder(0.078, 0.078, 0.06, 0xd9c26b, 0, 0.74, 0, 8),
  ]);
}

/** A car: lower body (white: the instance colour paints it), cabin with glass, wheels. Unit box. */
export function carGeometry(): BufferGeometry {
  const wheel = 0x202226;
  return merge([
    box(1, 0.45, 1, 0xffffff, 0, 0.38, 0),
    box(0.55, 0.34, 0.9, 0xffffff, -0.06, 0.77, 0),
    box(0.57, 0.24, 0.92, Palette.carGlass, -0.06, 0.78, 0),
    box(0.05, 0.08, 0.18, 0xfff5cf, 0.5, 0.45, 0.3),
    box(0.05, 0.08, 0.18, 0xfff5cf, 0.5, 0.45, -0.3),
    painted(new CylinderGeometry(0.12, 0.12, 1.04, 10).rotateX(Math.PI / 2), wheel, 0.32, 0.12, 0),
    painted(new CylinderGeometry(0.12, 0.12, 1.04, 10).rotateX(Math.PI / 2), wheel, -0.32, 0.12, 0),
  ]);
}

/** A bus: body, window band, windscreen at the front (+X), roof and wheels. Unit box. */
export function busGeometry(): BufferGeometry {
  return merge([
    box(1, 0.82, 1, Palette.bus, 0, 0.47, 0),
    box(0.96, 0.3, 1.01, Palette.carGlass, -0.01, 0.68, 0),
    box(0.06, 0.34, 0.9, Palette.carGlass, 0.49, 0.66, 0),
    box(1.0, 0.04, 0.96, 0xe6e0cc, 0, 0.9, 0),
    box(0.06, 0.11, 1.02, 0x202226, 0.3, 0.055, 0),
    box(0.06, 0.11, 1.02, 0x202226, -0.3, 0.055, 0),
  ]);
}

/** A bus door panel (one leaf), unit box, drawn where the crowd system says a door is. */
export function busDoorGeometry(): BufferGeometry {
  return box(1, 1, 1, Palette.busDoor, 0, 0.5, 0);
}

/** A phone held in the hand, metres. */
export function phoneGeometry(): BufferGeometry {
  return box(0.08, 0.15, 0.01, Palette.phone, 0, 0.075, 0);
}

/** A bag, metres. */
export function bagGeometry(): BufferGeometry {
  return merge([box(0.3, 0.26, 0.12, Palette.bag, 0, 0.13, 0), box(0.16, 0.1, 0.02, 0x3e2c20, 0, 0.3, 0)]);
}
