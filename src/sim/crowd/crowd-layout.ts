import { DEG } from '../math/det-math';
import type { SceneDefinition, SceneSpot } from '../scene/scene-schema';
import { planTiles, tileOrigin, type TilePlan } from '../scene/scene-tiling';
import { PointFlag } from './crowd-agents';

/** A waiting place in tile coordinates: position (m), facing (rad), sitting or not, what is carried. */
export interface Spot {
  x: number;
  y: number;
  yaw: number;
  sit: boolean;
  carry: 'none' | 'phone' | 'bag';
}

/** A route compiled for one direction: points in tile coordinates and per-point flags. */
export interface CompiledRoute {
  xs: Float64Array;
  ys: Float64Array;
  flags: Uint8Array;
  widthM: number;
}

/**
 * The scene compiled once for a run: the tile plan and origins, routes for both directions, the
 * spot table of a tile (subject spots, then the overflow grid, then the other waiting people's
 * spots), lanes and crossings. Everything is in tile coordinates (metres); add the tile's origin
 * for world coordinates. Read-only after construction.
 */
export class CrowdLayout {
  readonly plan: TilePlan;
  readonly originX: Float64Array;
  readonly originY: Float64Array;
  /** Route r walked forward is routes[2r], backward routes[2r + 1]. */
  readonly routes: CompiledRoute[];
  readonly routeIndex: Map<string, number>;
  /** Flow f walks routes[flowRoute[f]]. */
  readonly flowRoute: Int32Array;
  readonly spots: Spot[];
  /** Spots [0, subjectSpots) are for subjects in order of use; [othersStart, spots.length) for others first. */
  readonly subjectSpots: number;
  readonly othersStart: number;
  /** Lanes: y (tile), direction, half width. */
  readonly laneY: Float64Array;
  readonly laneDir: Int8Array;
  readonly laneHalfW: Float64Array;
  readonly laneIndex: Map<string, number>;
  readonly crossXMin: Float64Array;
  readonly crossXMax: Float64Array;

  constructor(readonly scene: SceneDefinition, scale: number, subjects: number) {
    this.plan = planTiles(scene, scale, subjects);
    const T = this.plan.tiles;
    this.originX = new Float64Array(T);
    this.originY = new Float64Array(T);
    const o = { x: 0, y: 0 };
    for (let t = 0; t < T; t++) { tileOrigin(this.plan, t, o); this.originX[t] = o.x; this.originY[t] = o.y; }

    this.routes = [];
    this.routeIndex = new Map();
    scene.routes.forEach((r, i) => {
      this.routeIndex.set(r.id, i);
      const n = r.points.length;
      const fx = new Float64Array(n), fy = new Float64Array(n), ff = new Uint8Array(n);
      const bx = new Float64Array(n), by = new Float64Array(n), bf = new Uint8Array(n);
      for (let k = 0; k < n; k++) {
        fx[k] = r.points[k]![0]; fy[k] = r.points[k]![1];
        bx[k] = r.points[n - 1 - k]![0]; by[k] = r.points[n - 1 - k]![1];
      }
      // Waiting before segment k -> k+1 forward is waiting before segment n-2-k -> n-1-k backward.
      for (const k of r.crossAt) { ff[k] = PointFlag.crossWait; bf[n - 2 - k] = PointFlag.crossWait; }
      this.routes.push({ xs: fx, ys: fy, flags: ff, widthM: r.widthM }, { xs: bx, ys: by, flags: bf, widthM: r.widthM });
    });
    this.flowRoute = new Int32Array(scene.pedestrians.flows.map((f) => 2 * this.routeIndex.get(f.route)! + (f.reverse ? 1 : 0)));

    const toSpot = (s: SceneSpot): Spot => ({ x: s.x, y: s.y, yaw: s.yawDeg * DEG, sit: s.posture === 'sit', carry: s.carry });
    this.spots = (scene.subjects.spots ?? []).map(toSpot);
    const ov = scene.subjects.overflow;
    if (ov) {
      for (const a of ov.areas) {
        const nx = Math.floor((a.xMax - a.xMin) / ov.spacingM), ny = Math.floor((a.yMax - a.yMin) / ov.spacingM);
        for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
          this.spots.push({ x: a.xMin + (i + 0.5) * ov.spacingM, y: a.yMin + (j + 0.5) * ov.spacingM, yaw: ov.yawDeg * DEG, sit: false, carry: 'none' });
        }
      }
    }
    this.subjectSpots = this.spots.length;
    this.othersStart = this.spots.length;
    for (const s of scene.others?.spots ?? []) this.spots.push(toSpot(s));

    const lanes = scene.layout.road.lanes;
    this.laneIndex = new Map(lanes.map((l, i) => [l.id, i]));
    this.laneY = new Float64Array(lanes.map((l) => l.y));
    this.laneDir = new Int8Array(lanes.map((l) => l.direction));
    this.laneHalfW = new Float64Array(lanes.map((l) => l.halfWidthM));
    this.crossXMin = new Float64Array(scene.layout.crossings.map((c) => c.xMin));
    this.crossXMax = new Float64Array(scene.layout.crossings.map((c) => c.xMax));
  }

  /** True if tile point (x, y) lies in the scene's far-side region. */
  inFarSide(x: number, y: number): boolean {
    const f = this.scene.layout.farSide;
    return x >= f.xMin && x <= f.xMax && y >= f.yMin && y <= f.yMax;
  }

  /** Index of the crossing containing tile x, or -1. */
  crossingAt(x: number): number {
    for (let i = 0; i < this.crossXMin.length; i++) if (x >= this.crossXMin[i]! && x <= this.crossXMax[i]!) return i;
    return -1;
  }
}
