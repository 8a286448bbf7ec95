/**
 * Mapping from simulation coordinates to three.js coordinates.
 *
 * The simulation's ground is the (x, y) plane in metres with height h; yaw is counter-clockwise
 * from +x seen from above. three.js is y-up and right-handed, so the ground is (x, -z):
 * sim (x, y, h) -> three (x, h, -y), and a rotation of `yaw` about three's +Y axis turns +X
 * toward -Z, which is sim +y: sim yaw maps to `rotation.y = yaw` unchanged.
 * Every model in src/render is built facing +X (its "forward"), +Y up, -Z to its left.
 */
export const simToThreeX = (x: number): number => x;
export const simToThreeZ = (y: number): number => -y;
/** Inverse of the ground mapping: three z -> sim y. */
export const threeZToSimY = (z: number): number => -z;

/**
 * Writes into `out` (column-major 4x4, at `offset`) the matrix T(x, h, z) * Ry(yaw) * Rz(pitch) * S(sx, sy, sz):
 * a part placed at three position (x, h, z), turned by yaw about the vertical (sim yaw), tilted by
 * pitch about its own left-right axis (positive pitch raises +X toward +Y), then scaled.
 * Written by hand so the per-frame update of thousands of instances allocates nothing.
 */
export function writeYawPitchMatrix(
  out: Float32Array | number[],
  offset: number,
  x: number,
  h: number,
  z: number,
  yaw: number,
  pitch: number,
  sx: number,
  sy: number,
  sz: number,
): void {
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  const cp = Math.cos(pitch);
  const sp = Math.sin(pitch);
  // Column 0 (local +X), column 1 (local +Y), column 2 (local +Z), column 3 translation.
  out[offset] = c * cp * sx;
  out[offset + 1] = sp * sx;
  out[offset + 2] = -s * cp * sx;
  out[offset + 3] = 0;
  out[offset + 4] = -c * sp * sy;
  out[offset + 5] = cp * sy;
  out[offset + 6] = s * sp * sy;
  out[offset + 7] = 0;
  out[offset + 8] = s * sz;
  out[offset + 9] = 0;
  out[offset + 10] = c * sz;
  out[offset + 11] = 0;
  out[offset + 12] = x;
  out[offset + 13] = h;
  out[offset + 14] = z;
  out[offset + 15] = 1;
}

/** A matrix that hides an instance (zero scale), for slots drawn as nothing. */
export function writeHiddenMatrix(out: Float32Array | number[], offset: number): void {
  for (let i = 0; i < 16; i++) out[offset + i] = 0;
}
