import workloadJson from '../../data/bench/perception-workload.json';
import { defaultConfig } from '../sim/config/defaults';
import { dcos, dsin } from '../sim/math/det-math';
import { RngStreams, type Rng } from '../sim/random/rng-streams';
import { BruteForceIndex } from '../sim/spatial/brute-force-index';
import { NeighbourBuffer, type NeighbourIndex } from '../sim/spatial/neighbour-index';
import { UniformGrid } from '../sim/spatial/uniform-grid';
import { Flag, World } from '../sim/world/world';
import { classifyPair, PairThresholds, PAIR_CLASSES } from './pair-classification';
import { PerceptionKernel } from './perception-kernel';

/**
 * The standard perception workload of issue 8, so that any crowd library can be measured on the
 * same work: N agents placed uniformly at random in a square at 0.1 agents per m^2, walking at
 * 1.3 m/s with a slowly wandering heading (wrapping at the edges). Each step every agent finds
 * every other agent within the public zone's outer radius (7.6 m), classifies it by proxemic zone,
 * drops those in the social (90 deg) and public (150 deg) blind cones behind it, and classifies
 * the rest as central (+-30 deg), peripheral (+-100 deg) or outside the view.
 *
 * Zone radii, blind cones and view angles come from data/defaults.json (the model's perception);
 * density, speed and wander are the workload definition.
 */
export interface PerceptionWorkloadParams {
  /** Agents per square metre. */
  densityPerM2: number;
  /** Walking speed, m/s. */
  speedMps: number;
  /** Largest wander turn rate, rad/s; each agent redraws its rate uniformly in +-this once per `wanderPeriodS`. */
  wanderTurnRadS: number;
  /** Seconds between turn-rate draws of one agent (staggered across agents). */
  wanderPeriodS: number;
  /** Step, seconds. */
  dt: number;
  /** Proxemic zone outer radii, metres: intimate, personal, social, public. */
  intimateM: number;
  personalM: number;
  socialM: number;
  publicM: number;
  /** Blind cones behind the agent, full angles in degrees, for the social and the public zone. */
  socialBlindDeg: number;
  publicBlindDeg: number;
  /** Central and peripheral view, full angles in degrees. */
  centralDeg: number;
  peripheralDeg: number;
}

/**
 * The workload (data/bench/perception-workload.json: density, speed, wander) with the
 * model's default perception (data/defaults.json: zones, blind cones, view).
 */
export function standardPerceptionParams(): PerceptionWorkloadParams {
  const p = defaultConfig().perception;
  const wl = workloadJson;
  return {
    densityPerM2: wl.densityPerM2,
    speedMps: wl.speedMps,
    wanderTurnRadS: wl.wanderTurnRadS,
    wanderPeriodS: wl.wanderPeriodS,
    dt: 1 / wl.stepHz,
    intimateM: p.zones.intimateM,
    personalM: p.zones.personalM,
    socialM: p.zones.socialM,
    publicM: p.zones.publicM,
    socialBlindDeg: p.blindCones.socialDeg,
    publicBlindDeg: p.blindCones.publicDeg,
    centralDeg: p.view.centralDeg,
    peripheralDeg: p.view.peripheralDeg,
  };
}

/**
 * One instance of the workload: a World of N people and their wander state, with three ways to
 * run the perception step over the same state:
 * - `perceiveGrid`: the fast path, a {@link UniformGrid} and a tight kernel over its cell-ordered
 *   copies (contiguous rows of cells, squared distances, no allocation);
 * - `perceiveIndex`: the generic path any system would use, `NeighbourIndex.query` then classify;
 * - `perceiveReference`: the plain O(n^2) reference ({@link BruteForceIndex}) then classify.
 * Each fills `counts` (per agent slot, PAIR_CLASSES counters) and returns the surviving pairs.
 */
export class PerceptionWorkload {
  readonly world: World;
  readonly params: PerceptionWorkloadParams;
  readonly thresholds: PairThresholds;
  readonly n: number;
  /** Edge of the square, metres. */
  readonly sideM: number;
  readonly grid: UniformGrid;
  /** Facing unit vector of each agent (slot). */
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  /** Current turn rate (rad/s), and the per-step rotation (cos, sin) it gives. */
  private readonly turn: Float64Array;
  private readonly rotC: Float64Array;
  private readonly rotS: Float64Array;
  /** counts[slot * PAIR_CLASSES + code]: the last perception step's classified pairs of each agent. */
  readonly counts: Int32Array;
  stepIndex = 0;
  private readonly wander: Rng;
  private readonly periodSteps: number;
  private readonly buffer = new NeighbourBuffer(256);
  private readonly reference = new BruteForceIndex();
  private readonly kernel: PerceptionKernel;

  constructor(n: number, seed: number, options: { params?: PerceptionWorkloadParams; cellSizeM?: number } = {}) {
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`agents = ${n}; expected a whole number >= 1`);
    const p = options.params ?? standardPerceptionParams();
    this.params = p;
    this.thresholds = new PairThresholds(p);
    this.n = n;
    this.sideM = Math.sqrt(n / p.densityPerM2);
    // Half the public radius (5 x 5 cells cover it), a hair more so that rounding never needs a 7 x 7 block.
    this.grid = new UniformGrid({ cellSizeM: options.cellSizeM ?? (p.publicM / 2) * 1.0001 });
    this.world = new World(n);
    this.fx = new Float64Array(n);
    this.fy = new Float64Array(n);
    this.turn = new Float64Array(n);
    this.rotC = new Float64Array(n);
    this.rotS = new Float64Array(n);
    this.counts = new Int32Array(n * PAIR_CLASSES);
    this.kernel = new PerceptionKernel(this.thresholds);
    this.periodSteps = Math.max(1, Math.round(p.wanderPeriodS / p.dt));
    const streams = new RngStreams(seed);
    const place = streams.stream('bench:perception:place');
    this.wander = streams.stream('bench:perception:wander');
    for (let i = 0; i < n; i++) {
      const x = place.next() * this.sideM;
      const y = place.next() * this.sideM;
      const yaw = (place.next() * 2 - 1) * Math.PI;
      const slot = this.world.add({ kind: 0, x, y, yaw, prefSpeed: p.speedMps, flags: Flag.moving }, 0);
      this.fx[slot] = dcos(yaw);
      this.fy[slot] = dsin(yaw);
      this.drawTurn(slot);
    }
  }

  private drawTurn(i: number): void {
    const p = this.params;
    const w = (this.wander.next() * 2 - 1) * p.wanderTurnRadS;
    this.turn[i] = w;
    this.rotC[i] = dcos(w * p.dt);
    this.rotS[i] = dsin(w * p.dt);
  }

  /**
   * Moves every agent one step: heading turns by its rate (a rotation of the facing vector, exact
   * trig resynchronised from the yaw once a period), position advances, edges wrap. Staggered:
   * agent i redraws its turn rate when (step + i) is a multiple of the period.
   */
  move(): void {
    const w = this.world;
    const p = this.params;
    const { posX, posY, bodyYaw } = w;
    const { fx, fy, turn, rotC, rotS } = this;
    const step = p.speedMps * p.dt;
    const side = this.sideM;
    const period = this.periodSteps;
    const s = ++this.stepIndex;
    for (let i = 0; i < this.n; i++) {
      const yaw = bodyYaw[i]! + turn[i]! * p.dt;
      bodyYaw[i] = yaw;
      if ((s + i) % period === 0) {
        fx[i] = dcos(yaw);
        fy[i] = dsin(yaw);
        this.drawTurn(i);
      } else {
        const c = rotC[i]!;
        const sn = rotS[i]!;
        const ox = fx[i]!;
        const oy = fy[i]!;
        fx[i] = ox * c - oy * sn;
        fy[i] = ox * sn + oy * c;
      }
      let x = posX[i]! + fx[i]! * step;
      let y = posY[i]! + fy[i]! * step;
      if (x < 0) x += side; else if (x >= side) x -= side;
      if (y < 0) y += side; else if (y >= side) y -= side;
      posX[i] = x;
      posY[i] = y;
    }
  }

  /** Fast path: rebuilds the grid, then runs the all-pairs kernel . */
  perceiveGrid(): number {
    this.grid.rebuild(this.world);
    return this.kernel.run(this.grid, this.fx, this.fy, this.counts);
  }

  /** Generic path: `index.query` around each agent (ascending neighbours), then classify. */
  perceiveIndex(index: NeighbourIndex = this.grid): number {
    const w = this.world;
    index.rebuild(w);
    return this.classifyAll(index);
  }

  /** The plain O(n^2) reference: the brute-force index, then the same classification. */
  perceiveReference(): number {
    this.reference.rebuild(this.world);
    return this.classifyAll(this.reference);
  }

  private classifyAll(index: NeighbourIndex): number {
    const w = this.world;
    const { posX, posY } = w;
    const counts = this.counts;
    counts.fill(0);
    const t = this.thresholds;
    const out = this.buffer;
    const r = this.params.publicM;
    const classes = PAIR_CLASSES;
    const classify = classifyPair;
    let pairs = 0;
    for (let i = 0; i < this.n; i++) {
      const x = posX[i]!;
      const y = posY[i]!;
      index.query(w, x, y, r, i, out);
      const ids = out.ids;
      const ffx = this.fx[i]!;
      const ffy = this.fy[i]!;
      const base = i * classes;
      for (let q = 0; q < out.count; q++) {
        const j = ids[q]!;
        const dx = posX[j]! - x;
        const dy = posY[j]! - y;
        const code = classify(t, dx, dy, dx * dx + dy * dy, ffx, ffy);
        if (code >= 0) {
          counts[base + code]!++;
          pairs++;
        }
      }
    }
    return pairs;
  }
}
