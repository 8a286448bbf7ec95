import { Color, type BufferGeometry } from 'three';
import { box, cylinder, merge, sphere } from './part-geometry';
import { Palette } from './palette';

/**
 * The stylised person, in metres for a 1.75 m tall figure facing +X (instances are scaled by
 * height / 1.75). Parts are separate geometries because they turn separately: legs with the
 * body, torso with the torso yaw, head (pivot at the neck) with head yaw and pitch, eyes with
 * the eye direction, lids with the head. Genders differ in shape (dress vs trousers, long vs
 * short hair) and in colour (set per instance).
 */
export const FIGURE_HEIGHT_M = 1.75;
/** Height of the hips (top of the legs), metres. */
export const HIP_H = 0.92;
/** Height of the neck pivot, metres. */
export const NECK_H = 1.47;
/** Eye centre in the head frame (pivot at the neck): forward, up, and half the spacing, metres. */
export const EYE_FWD = 0.095;
export const EYE_UP = 0.155;
export const EYE_HALF_SPACING = 0.045;

/**
 * Level of detail of the figure: `high` for ordinary crowds, `low` (a few boxes and coarse
 * spheres, about a sixth of the triangles) for very large crowds, where fill and vertex cost
 * decide the frame rate. The parts and their frames are the same, so only geometries swap.
 */
export type FigureDetail = 'high' | 'low';

/** Female legs: a dress-like cone, painted in the female leg colour. */
export function femaleLegsGeometry(detail: FigureDetail = 'high'): BufferGeometry {
  const n = detail === 'high' ? 10 : 5;
  return merge([
    cylinder(0.15, 0.26, 0.62, Palette.femaleLegs, 0, 0.3, 0, n),
    cylinder(0.05, 0.05, 0.3, 0xd6a585, 0, 0, 0.08, detail === 'high' ? 6 : 3),
    cylinder(0.05, 0.05, 0.3, 0xd6a585, 0, 0, -0.08, detail === 'high' ? 6 : 3),
  ]);
}

/** Male legs: two straight legs and hips (trousers). */
export function maleLegsGeometry(detail: FigureDetail = 'high'): BufferGeometry {
  if (detail === 'low') return merge([box(0.14, 0.92, 0.34, Palette.maleLegs, 0, 0.46, 0)]);
  return merge([
    cylinder(0.075, 0.065, 0.86, Palette.maleLegs, 0, 0, 0.09, 8),
    cylinder(0.075, 0.065, 0.86, Palette.maleLegs, 0, 0, -0.09, 8),
    box(0.2, 0.12, 0.36, Palette.maleLegs, 0, 0.86, 0),
    box(0.26, 0.06, 0.12, 0x2b2f35, 0.04, 0.03, 0.09),
    box(0.26, 0.06, 0.12, 0x2b2f35, 0.04, 0.03, -0.09),
  ]);
}

/** Height of the seat for seated people (hips), metres. */
export const SEAT_H = 0.45;

/** Seated legs (either gender; white so the instance colour paints them): thighs forward, shins down. */
export function seatedLegsGeometry(): BufferGeometry {
  return merge([
    box(0.46, 0.14, 0.15, 0xffffff, 0.2, SEAT_H + 0.02, 0.09),
    box(0.46, 0.14, 0.15, 0xffffff, 0.2, SEAT_H + 0.02, -0.09),
    box(0.12, SEAT_H, 0.12, 0xffffff, 0.4, SEAT_H / 2, 0.09),
    box(0.12, SEAT_H, 0.12, 0xffffff, 0.4, SEAT_H / 2, -0.09),
    box(0.22, 0.06, 0.11, 0x2b2f35, 0.46, 0.03, 0.09),
    box(0.22, 0.06, 0.11, 0x2b2f35, 0.46, 0.03, -0.09),
  ]);
}

/** Torso with arms, from the hips (y = 0) up to the shoulders; white so the instance colour shows. */
export function torsoGeometry(detail: FigureDetail = 'high'): BufferGeometry {
  if (detail === 'low') return merge([box(0.24, 0.56, 0.42, 0xffffff, 0, 0.28, 0), box(0.1, 0.56, 0.6, 0xffffff, 0, 0.24, 0)]);
  return merge([
    box(0.24, 0.56, 0.42, 0xffffff, 0, 0.28, 0),
    cylinder(0.055, 0.05, 0.58, 0xffffff, 0, -0.04, 0.26, 6),
    cylinder(0.055, 0.05, 0.58, 0xffffff, 0, -0.04, -0.26, 6),
  ]);
}

/**
 * Head with the pivot at the neck (y = 0): neck, face, a nose that makes the facing readable,
 * and hair (long for `female`). Skin parts are white: the instance colour gives the skin tone.
 */
export function headGeometry(female: boolean, detail: FigureDetail = 'high'): BufferGeometry {
  const hair = female ? 0x5a3b2a : 0x3a2e26;
  if (detail === 'low') {
    const low = [
      box(0.2, 0.21, 0.19, 0xffffff, 0.005, 0.13, 0),
      box(0.05, 0.045, 0.034, 0xffffff, 0.115, 0.118, 0),
      box(0.19, 0.08, 0.21, hair, -0.015, 0.255, 0),
      box(0.05, 0.2, 0.21, hair, -0.085, 0.16, 0),
    ];
    if (female) low.push(box(0.06, 0.2, 0.2, hair, -0.1, 0.03, 0));
    return merge(low);
  }
  const [w, h] = [10, 7];
  const parts = [
    cylinder(0.05, 0.055, 0.06, 0xffffff, 0, -0.01, 0, detail === 'high' ? 8 : 4),
    sphere(0.115, 0xffffff, 0, 0.135, 0, w, h),
    box(0.05, 0.045, 0.034, 0xffffff, 0.115, 0.118, 0),
    sphere(0.12, hair, -0.025, 0.152, 0, w, h),
  ];
  if (female) parts.push(box(0.09, 0.22, 0.22, hair, -0.08, 0.06, 0));
  return merge(parts);
}

/** One eye: a white ball with a dark pupil on its +X side, centred on the origin. */
export function eyeGeometry(detail: FigureDetail = 'high'): BufferGeometry {
  if (detail === 'low') {
    // One box, its front (+X) face painted as the pupil: 12 triangles.
    const g = box(0.045, 0.04, 0.04, Palette.eyeWhite);
    const col = g.getAttribute('color');
    const dark = new Color(Palette.pupil);
    for (let i = 0; i < 6; i++) col.setXYZ(i, dark.r, dark.g, dark.b);
    return merge([g]);
  }
  return merge([sphere(0.028, Palette.eyeWhite, 0, 0, 0, 7, 5), sphere(0.0145, Palette.pupil, 0.02, 0, 0, 5, 3)]);
}

/**
 * Both lids of one eye as a thin plate in front of it, centred on the eye's height: instances
 * scale it vertically by the closure (0 open: nothing, 1 closed: covers the eye), so the upper
 * and lower lids meet in the middle. White: the instance colour gives the skin tone.
 */
export function lidGeometry(): BufferGeometry {
  return box(0.014, 0.066, 0.068, 0xffffff, 0.026, 0, 0);
}

/** Figure height (top of the head) of a seated person drawn at scale 1, metres. */
export const SEATED_FIGURE_H = FIGURE_HEIGHT_M - (HIP_H - SEAT_H);

/** How a figure is fitted to a person: uniform scale, vertical shift of the upper body (m), seated or not. */
export interface FigureFit {
  scale: number;
  dh: number;
  seated: boolean;
}

/**
 * Fits the figure to a person's height: a person exactly `seatedHeightM` tall (the crowd's
 * seated height) is drawn sitting, hips at the seat; anyone else standing, scaled to height.
 */
export function fitFigure(heightM: number, seatedHeightM: number, out: FigureFit): FigureFit {
  out.seated = Math.abs(heightM - seatedHeightM) < 0.005;
  out.scale = heightM / (out.seated ? SEATED_FIGURE_H : FIGURE_HEIGHT_M);
  out.dh = out.seated ? -(HIP_H - SEAT_H) * out.scale : 0;
  return out;
}
