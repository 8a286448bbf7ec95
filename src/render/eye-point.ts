import type { World } from '../sim/world/world';
import { EYE_FWD, EYE_UP, NECK_H, fitFigure, type FigureFit } from './person-figure-geometry';

const FIT: FigureFit = { scale: 1, dh: 0, seated: false };

/** A reusable (x, h, z) three.js point. */
export interface MutablePoint3 {
  x: number;
  y: number;
  z: number;
}

/**
 * The midpoint between a person's eyes in three.js coordinates (x, h, -y), from the body, torso
 * and head yaw and the head pitch, matching the figure drawn by PeopleView (seated when the
 * person is `seatedHeightM` tall). Writes into `out`.
 */
export function eyeCentre(world: World, slot: number, seatedHeightM: number, out: MutablePoint3): MutablePoint3 {
  const f = fitFigure(world.height[slot]!, seatedHeightM, FIT);
  const s = f.scale;
  const hy = world.headWorldYaw(slot);
  const hp = world.headPitch[slot]!;
  const a = EYE_FWD * s;
  const b = EYE_UP * s;
  const c = Math.cos(hy);
  const sn = Math.sin(hy);
  const cp = Math.cos(hp);
  const sp = Math.sin(hp);
  out.x = world.posX[slot]! + c * cp * a - c * sp * b;
  out.y = NECK_H * s + f.dh + sp * a + cp * b;
  out.z = -world.posY[slot]! - sn * cp * a + sn * sp * b;
  return out;
}
