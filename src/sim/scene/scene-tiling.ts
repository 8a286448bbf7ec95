import type { SceneDefinition } from './scene-schema';

/**
 * How a run lays the scene out when one copy of it (a "tile") has too little room for the crowd
 * asked for. Tiles are identical copies of the layout placed on a grid of `cols` columns, `pitchX`
 * and `pitchY` metres apart (ground extent plus the scene's gap): parallel streets, each with its
 * own subjects, crowd and traffic; nobody crosses from one tile to another.
 *
 * - Non-subject counts (flows, other waiting people) and car rates are the scene's times
 *   `crowd.scale`. If that exceeds `pedestrians.maxPerTile`, it is spread over `ambientTiles`
 *   tiles so no tile holds more than its room; every tile gets the same density.
 * - Subjects: a waiting tile holds as many as its spots plus its overflow grid; a walking tile
 *   `subjects.maxPerTile` at a time. More subjects add tiles (each with the ambient density above).
 * - Buses keep their timetable in every tile (one stop per tile).
 */
export interface TilePlan {
  tiles: number;
  cols: number;
  pitchX: number;
  pitchY: number;
  /** Tiles the ambient crowd alone needs. */
  ambientTiles: number;
  /** Subjects of each tile (they sum to the subjects asked for). */
  subjectsPerTile: Int32Array;
  /** People per flow in each tile: index tile * flows + flow. */
  flowCounts: Int32Array;
  /** Non-subject waiting people in each tile. */
  othersPerTile: Int32Array;
  /** Car arrivals per minute per lane of one tile, index = the scene's car-lane entry. */
  carRatePerMin: Float64Array;
  /** Waiting spots one tile offers to subjects (spots plus overflow grid). */
  subjectRoom: number;
}

/** Number of standing spots an overflow area grid gives (spacing `s` metres, inset by s/2). */
export function overflowGridCount(area: { xMin: number; xMax: number; yMin: number; yMax: number }, s: number): number {
  const nx = Math.floor((area.xMax - area.xMin) / s);
  const ny = Math.floor((area.yMax - area.yMin) / s);
  return Math.max(0, nx) * Math.max(0, ny);
}

/** Share `total` out over `n` parts as evenly as possible (the first parts get the remainder). */
function share(total: number, n: number, i: number): number {
  const base = Math.floor(total / n);
  return base + (i < total - base * n ? 1 : 0);
}

/** Plans the tiles for `subjects` subjects and crowd scale `scale` (see TilePlan). */
export function planTiles(scene: SceneDefinition, scale: number, subjects: number): TilePlan {
  const flows = scene.pedestrians.flows;
  const flowTotals = flows.map((f) => Math.round(f.count * scale));
  const othersTotal = Math.round((scene.others?.spots.length ?? 0) * scale);
  const ambient = flowTotals.reduce((a, b) => a + b, 0) + othersTotal;
  const ambientTiles = Math.max(1, Math.ceil(ambient / scene.pedestrians.maxPerTile));

  let subjectRoom: number;
  if (scene.situation === 'waiting') {
    const o = scene.subjects.overflow;
    subjectRoom = (scene.subjects.spots?.length ?? 0) + (o ? o.areas.reduce((a, r) => a + overflowGridCount(r, o.spacingM), 0) : 0);
  } else {
    subjectRoom = scene.subjects.maxPerTile ?? 1;
  }
  const subjectTiles = subjects > 0 ? Math.ceil(subjects / Math.max(1, subjectRoom)) : 1;
  const tiles = Math.max(ambientTiles, subjectTiles, 1);
  const cols = Math.ceil(Math.sqrt(tiles));
  const g = scene.layout.ground;
  const pitchX = g.xMax - g.xMin + scene.tiling.gapM;
  const pitchY = g.yMax - g.yMin + scene.tiling.gapM;

  const subjectsPerTile = new Int32Array(tiles);
  for (let t = 0; t < tiles; t++) subjectsPerTile[t] = share(subjects, tiles, t);
  const flowCounts = new Int32Array(tiles * flows.length);
  const othersPerTile = new Int32Array(tiles);
  // The remainders of successive flows go to successive tiles (round robin), so that no tile
  // collects one extra person from every flow and the per-tile totals differ by at most one.
  const offset = new Int32Array(flows.length + 1);
  for (let f = 0; f < flows.length; f++) offset[f + 1] = (offset[f]! + flowTotals[f]!) % ambientTiles;
  for (let t = 0; t < tiles; t++) {
    // Tiles beyond those the ambient crowd needs repeat its per-tile density.
    const a = t % ambientTiles;
    for (let f = 0; f < flows.length; f++) flowCounts[t * flows.length + f] = share(flowTotals[f]!, ambientTiles, (a - offset[f]! + ambientTiles) % ambientTiles);
    othersPerTile[t] = share(othersTotal, ambientTiles, (a - offset[flows.length]! + ambientTiles) % ambientTiles);
  }
  const lanes = scene.vehicles.cars.lanes;
  const carRatePerMin = new Float64Array(lanes.length);
  for (let i = 0; i < lanes.length; i++) carRatePerMin[i] = (lanes[i]!.ratePerMin * scale) / ambientTiles;
  return { tiles, cols, pitchX, pitchY, ambientTiles, subjectsPerTile, flowCounts, othersPerTile, carRatePerMin, subjectRoom };
}

/** Origin (x, y offset, metres) of tile `t` in a plan. */
export function tileOrigin(plan: TilePlan, t: number, out: { x: number; y: number }): void {
  out.x = (t % plan.cols) * plan.pitchX;
  out.y = Math.floor(t / plan.cols) * plan.pitchY;
}
