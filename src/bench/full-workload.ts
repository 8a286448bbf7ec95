import { configWith } from '../sim/config/defaults';
import { getScene } from '../sim/scene/scene-registry';
import { planTiles } from '../sim/scene/scene-tiling';
import { Simulation } from '../sim/simulation';
import type { NeighbourIndex } from '../sim/spatial/neighbour-index';
import { Flag } from '../sim/world/world';
import { simThreadOptions } from '../node/sim-thread';

/**
 * The whole simulation as a benchmark workload: a real {@link Simulation} of a built-in scene
 * (default the street) with `subjects` subjects, everything on (crowd motion, neighbour index,
 * idle gaze at each situation's update frequency staggered across steps, realisation), stepped
 * at 60 Hz. It knows nothing of the systems inside: whatever Simulation does is what is timed.
 */
export class FullWorkload {
  readonly sim: Simulation;
  readonly scene: string;

  /** `threads` 2: part of each step's perception and realisation on a second core (SimThread); 1 (default): one thread. */
  constructor(subjects: number, seed: number, options: { scene?: string; index?: NeighbourIndex; scale?: number; threads?: 1 | 2 } = {}) {
    if (!Number.isInteger(subjects) || subjects < 0) throw new RangeError(`subjects = ${subjects}; expected a whole number >= 0`);
    this.scene = options.scene ?? 'street';
    const crowd: { subjects: number; scale?: number } = { subjects };
    if (options.scale !== undefined) crowd.scale = options.scale;
    const cfg = configWith({ seed, scene: this.scene, crowd });
    this.sim = new Simulation(cfg, getScene(this.scene), {
      ...(options.index ? { index: options.index } : {}),
      ...(options.threads === 2 ? simThreadOptions() : {}),
    });
  }

  /**
   * Subjects to ask for so that the scene's planned crowd (subjects plus passers-by plus waiting
   * others, as the tiling plans them at `scale`) is as close as possible to `people`: the issue
   * sizes the full workload in people, while scenes are sized by subjects (the street plans about
   * 0.75 passers-by per subject). A binary search over the tile plan, which builds no world.
   */
  static subjectsForPeople(people: number, sceneName = 'street', scale = 1): number {
    if (!Number.isInteger(people) || people < 0) throw new RangeError(`people = ${people}; expected a whole number >= 0`);
    const scene = getScene(sceneName);
    const planned = (subjects: number): number => {
      const p = planTiles(scene, scale, subjects);
      let n = 0;
      for (const v of p.subjectsPerTile) n += v;
      for (const v of p.flowCounts) n += v;
      for (const v of p.othersPerTile) n += v;
      return n;
    };
    let lo = 0;
    let hi = people;
    while (lo < hi) {
      const mid = Math.floor((lo + hi) / 2);
      if (planned(mid) < people) lo = mid + 1;
      else hi = mid;
    }
    // lo: fewest subjects reaching `people`; one fewer may be closer.
    if (lo > 0 && people - planned(lo - 1) < planned(lo) - people) return lo - 1;
    return lo;
  }

  /** Stops the second thread, if any. */
  dispose(): void {
    this.sim.dispose();
  }

  /** One 60 Hz step of everything. */
  step(): void {
    this.sim.step();
  }

  /** Live people in the world now (subjects and everyone else), and how many are subjects. */
  people(): { people: number; subjects: number; entities: number } {
    const w = this.sim.world;
    let people = 0;
    let subjects = 0;
    let entities = 0;
    for (let i = 0; i < w.count; i++) {
      const f = w.flags[i]!;
      if ((f & Flag.active) === 0) continue;
      entities++;
      if ((f & Flag.person) !== 0) people++;
      if ((f & Flag.subject) !== 0) subjects++;
    }
    return { people, subjects, entities };
  }
}
