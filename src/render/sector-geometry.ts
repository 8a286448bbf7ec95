import { BufferGeometry, Float32BufferAttribute } from 'three';

let shared: BufferGeometry | null = null;

/**
 * The one unit geometry every flat overlay shares (view cones, proxemic rings, blind cones,
 * attention areas): a polar strip whose `position.x` is the angle fraction u in [-1, 1] and
 * `position.y` the radius fraction v in [0, 1]. The sector vertex shader turns (u, v) into a
 * ground point from per-instance radii and half-angle, so one geometry draws any sector, ring
 * or disc, and changing a configuration angle only changes a number (the three.js helper idea
 * of "unit geometry, rescaled in update()").
 */
export function unitSectorGeometry(): BufferGeometry {
  if (shared) return shared;
  const angular = 96;
  const radial = 2;
  const pos: number[] = [];
  const index: number[] = [];
  for (let j = 0; j <= radial; j++) {
    for (let i = 0; i <= angular; i++) pos.push(-1 + (2 * i) / angular, j / radial, 0);
  }
  const row = angular + 1;
  for (let j = 0; j < radial; j++) {
    for (let i = 0; i < angular; i++) {
      const a = j * row + i;
      const b = a + 1;
      const c = a + row;
      const d = c + 1;
      index.push(a, c, b, b, c, d);
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(pos, 3));
  g.setIndex(index);
  shared = g;
  return g;
}
