import type { SceneDefinition } from '../scene/scene-schema';

/**
 * Where people may stand, in tile coordinates: the sidewalks and the crossings (axis-aligned
 * rectangles), shrunk by a person's radius so that the whole body stays off the road. `project`
 * moves a point that left them back to the nearest allowed point.
 */
export class WalkableArea {
  readonly n: number;
  readonly xMin: Float64Array;
  readonly xMax: Float64Array;
  readonly yMin: Float64Array;
  readonly yMax: Float64Array;
  /** Road band (tile y, metres) and crossings (tile x ranges), unshrunk, for checks. */
  readonly roadYMin: number;
  readonly roadYMax: number;

  constructor(scene: SceneDefinition, radiusM: number) {
    const L = scene.layout;
    const rects: [number, number, number, number][] = [];
    for (const s of L.sidewalks) {
      const a = s.area;
      // Shrink only away from the road: the ends of a sidewalk are where people enter and leave.
      rects.push([a.xMin, a.xMax, a.yMin + radiusM, a.yMax - radiusM]);
    }
    for (const c of L.crossings) rects.push([c.xMin + radiusM, c.xMax - radiusM, L.road.yMin - radiusM - 0.01, L.road.yMax + radiusM + 0.01]);
    this.n = rects.length;
    this.xMin = new Float64Array(rects.map((r) => r[0]));
    this.xMax = new Float64Array(rects.map((r) => r[1]));
    this.yMin = new Float64Array(rects.map((r) => r[2]));
    this.yMax = new Float64Array(rects.map((r) => r[3]));
    this.roadYMin = L.road.yMin;
    this.roadYMax = L.road.yMax;
  }

  /** True if tile point (x, y) is inside an allowed rectangle. */
  contains(x: number, y: number): boolean {
    for (let i = 0; i < this.n; i++) if (x >= this.xMin[i]! && x <= this.xMax[i]! && y >= this.yMin[i]! && y <= this.yMax[i]!) return true;
    return false;
  }

  /** As `contains` for the tile point (p[0], p[1]) (no numbers passed: V8 boxes them). */
  containsAt(p: Float64Array): boolean {
    const x = p[0]!, y = p[1]!;
    for (let i = 0; i < this.n; i++) if (x >= this.xMin[i]! && x <= this.xMax[i]! && y >= this.yMin[i]! && y <= this.yMax[i]!) return true;
    return false;
  }

  /** Moves the tile point (p[0], p[1]) to the nearest allowed point, in place (as `project`). */
  projectAt(p: Float64Array): void {
    const x = p[0]!, y = p[1]!;
    let best = Infinity, bx = x, by = y;
    for (let i = 0; i < this.n; i++) {
      const px = x < this.xMin[i]! ? this.xMin[i]! : x > this.xMax[i]! ? this.xMax[i]! : x;
      const py = y < this.yMin[i]! ? this.yMin[i]! : y > this.yMax[i]! ? this.yMax[i]! : y;
      const d = (px - x) * (px - x) + (py - y) * (py - y);
      if (d === 0) return;
      if (d < best) { best = d; bx = px; by = py; }
    }
    p[0] = bx; p[1] = by;
  }

  /** Moves tile point (x, y) to the nearest allowed point; writes out[0], out[1]. */
  project(x: number, y: number, out: Float64Array): void {
    let best = Infinity;
    out[0] = x; out[1] = y;
    for (let i = 0; i < this.n; i++) {
      const px = x < this.xMin[i]! ? this.xMin[i]! : x > this.xMax[i]! ? this.xMax[i]! : x;
      const py = y < this.yMin[i]! ? this.yMin[i]! : y > this.yMax[i]! ? this.yMax[i]! : y;
      const d = (px - x) * (px - x) + (py - y) * (py - y);
      if (d === 0) { out[0] = x; out[1] = y; return; }
      if (d < best) { best = d; out[0] = px; out[1] = py; }
    }
  }
}
