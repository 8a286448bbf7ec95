import { BoxGeometry, BufferGeometry, Color, CylinderGeometry, Float32BufferAttribute, SphereGeometry } from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

/**
 * Small builders for the stylised models: primitives translated into place and painted with a
 * per-vertex colour, merged into one geometry so that a multi-coloured model is still one
 * InstancedMesh (one draw call). Units are metres in the model's frame (+X forward, +Y up).
 */
export function painted(g: BufferGeometry, color: number, x = 0, y = 0, z = 0): BufferGeometry {
  const geo = g.index ? g.toNonIndexed() : g;
  if (geo !== g) g.dispose();
  geo.translate(x, y, z);
  const c = new Color(color);
  const n = geo.getAttribute('position').count;
  const colors = new Float32Array(n * 3);
  for (let i = 0; i < n; i++) {
    colors[i * 3] = c.r;
    colors[i * 3 + 1] = c.g;
    colors[i * 3 + 2] = c.b;
  }
  geo.setAttribute('color', new Float32BufferAttribute(colors, 3));
  // Merged parts need the same attribute set: drop uv (we use no textures).
  geo.deleteAttribute('uv');
  return geo;
}

/** A box of size (sx, sy, sz) whose centre is at (x, y, z), painted `color`. */
export function box(sx: number, sy: number, sz: number, color: number, x = 0, y = 0, z = 0): BufferGeometry {
  return painted(new BoxGeometry(sx, sy, sz), color, x, y, z);
}

/** A vertical cylinder of height h from y0 to y0 + h, painted `color`. */
export function cylinder(rTop: number, rBottom: number, h: number, color: number, x = 0, y0 = 0, z = 0, segments = 10): BufferGeometry {
  return painted(new CylinderGeometry(rTop, rBottom, h, segments), color, x, y0 + h / 2, z);
}

/** A sphere of radius r centred at (x, y, z), painted `color`. */
export function sphere(r: number, color: number, x = 0, y = 0, z = 0, w = 12, hSeg = 8): BufferGeometry {
  return painted(new SphereGeometry(r, w, hSeg), color, x, y, z);
}

/** Merges painted parts into one geometry (they must all come from `painted`). */
export function merge(parts: BufferGeometry[]): BufferGeometry {
  const g = mergeGeometries(parts, false);
  for (const p of parts) p.dispose();
  if (!g) throw new Error('part-geometry: could not merge parts (attribute sets differ)');
  g.computeBoundingSphere();
  return g;
}
