import { BufferGeometry, Float32BufferAttribute, Mesh, MeshLambertMaterial, Color } from 'three';
import type { SceneDefinition } from '../sim/scene/scene-schema';
import { Palette } from './palette';

/** Where the copies ("tiles") of the scene's layout lie: origins in sim metres. */
export interface TileOrigins {
  count: number;
  origin(t: number, out: { x: number; y: number }): void;
}

/** Height of the sidewalks' top above the road, metres (the kerb). */
export const KERB_H = 0.12;
/** Height above which flat overlays are drawn, so they lie on top of the sidewalks, metres. */
export const OVERLAY_BASE_H = KERB_H + 0.01;

/**
 * The static ground of a scene from its JSON layout: ground, road with lane and edge markings,
 * raised sidewalks with kerbs, zebra crossings; one copy per tile of the run. All of it is
 * one merged mesh with vertex colours (one draw call), built once per restart.
 */
export class LayoutView {
  readonly object: Mesh;
  private readonly pos: number[] = [];
  private readonly nrm: number[] = [];
  private readonly col: number[] = [];

  constructor(scene: SceneDefinition, tiles: TileOrigins) {
    const o = { x: 0, y: 0 };
    const L = scene.layout;
    for (let t = 0; t < tiles.count; t++) {
      tiles.origin(t, o);
      const g = L.ground;
      const dx = o.x;
      const dy = o.y;
      this.flat(g.xMin + dx, g.xMax + dx, g.yMin + dy, g.yMax + dy, 0, Palette.ground);
      const r = L.road;
      this.flat(g.xMin + dx, g.xMax + dx, r.yMin + dy, r.yMax + dy, 0.004, Palette.road);
      // Edge lines just inside the kerbs.
      this.flat(g.xMin + dx, g.xMax + dx, r.yMin + 0.2 + dy, r.yMin + 0.32 + dy, 0.008, Palette.roadMarking);
      this.flat(g.xMin + dx, g.xMax + dx, r.yMax - 0.32 + dy, r.yMax - 0.2 + dy, 0.008, Palette.roadMarking);
      // Dashed lines between neighbouring lanes.
      const lanes = [...r.lanes].sort((a, b) => a.y - b.y);
      for (let i = 0; i + 1 < lanes.length; i++) {
        const ym = (lanes[i]!.y + lanes[i]!.halfWidthM + lanes[i + 1]!.y - lanes[i + 1]!.halfWidthM) / 2 + dy;
        for (let x = g.xMin; x + 3 <= g.xMax; x += 6) this.flat(x + dx, x + 3 + dx, ym - 0.07, ym + 0.07, 0.008, Palette.roadMarking);
      }
      for (const c of L.crossings) {
        for (let y = r.yMin + 0.4; y + 0.5 <= r.yMax - 0.3; y += 1) this.flat(c.xMin + dx, c.xMax + dx, y + dy, y + 0.5 + dy, 0.009, Palette.crossing);
      }
      for (const s of L.sidewalks) {
        const a = s.area;
        this.flat(a.xMin + dx, a.xMax + dx, a.yMin + dy, a.yMax + dy, KERB_H, Palette.sidewalk);
        // Kerb faces toward the road (the side of the sidewalk nearer the road band).
        const roadSideY = Math.abs(a.yMin - r.yMax) < Math.abs(a.yMax - r.yMin) ? a.yMin : a.yMax;
        this.kerb(a.xMin + dx, a.xMax + dx, roadSideY + dy, roadSideY === a.yMin ? -1 : 1);
        // A line of paving joints every 2 m along the sidewalk, so motion reads.
        for (let x = Math.ceil(a.xMin / 2) * 2; x < a.xMax; x += 2) this.flat(x - 0.02 + dx, x + 0.02 + dx, a.yMin + dy, a.yMax + dy, KERB_H + 0.002, Palette.curb);
      }
    }
    const geo = new BufferGeometry();
    geo.setAttribute('position', new Float32BufferAttribute(this.pos, 3));
    geo.setAttribute('normal', new Float32BufferAttribute(this.nrm, 3));
    geo.setAttribute('color', new Float32BufferAttribute(this.col, 3));
    geo.computeBoundingSphere();
    this.object = new Mesh(geo, new MeshLambertMaterial({ vertexColors: true }));
    this.object.name = 'layout';
    this.pos.length = 0;
    this.nrm.length = 0;
    this.col.length = 0;
  }

  /** A horizontal rectangle (sim x0..x1, y0..y1) at height h, facing up. */
  private flat(x0: number, x1: number, y0: number, y1: number, h: number, color: number): void {
    // three: (x, h, -y). Counter-clockwise seen from above (+Y up).
    const a = [x0, h, -y0];
    const b = [x1, h, -y0];
    const c = [x1, h, -y1];
    const d = [x0, h, -y1];
    this.quad(a, b, c, d, [0, 1, 0], color);
  }

  /** The vertical face of a kerb along y = yEdge, facing sim -y (side -1) or +y (side +1). */
  private kerb(x0: number, x1: number, yEdge: number, side: number): void {
    const z = -yEdge;
    const a = [x0, 0, z];
    const b = [x1, 0, z];
    const c = [x1, KERB_H, z];
    const d = [x0, KERB_H, z];
    if (side < 0) this.quad(a, b, c, d, [0, 0, 1], Palette.curb);
    else this.quad(b, a, d, c, [0, 0, -1], Palette.curb);
  }

  private quad(a: number[], b: number[], c: number[], d: number[], n: number[], color: number): void {
    const col = new Color(color);
    for (const v of [a, b, c, a, c, d]) {
      this.pos.push(v[0]!, v[1]!, v[2]!);
      this.nrm.push(n[0]!, n[1]!, n[2]!);
      this.col.push(col.r, col.g, col.b);
    }
  }

  dispose(): void {
    this.object.geometry.dispose();
    (this.object.material as MeshLambertMaterial).dispose();
  }
}
