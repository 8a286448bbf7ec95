import { configWith } from '../sim/config/defaults';
import { getScene } from '../sim/scene/scene-registry';
import { Simulation } from '../sim/simulation';
import type { NeighbourIndex } from '../sim/spatial/neighbour-index';
import { Flag } from '../sim/world/world';

/**
 * The whole simulation as a benchmark workload: a real {@link Simulation} of a built-in scene
 * (default the street) with `subjects` subjects, everything on (crowd motion, neighbour index,
 * idle gaze at each situation's update frequency staggered across steps, realisation), stepped
 * at 60 Hz. It knows nothing of the systems inside: whatever Simulation does is what is timed.
 */
export class FullWorkload {
  readonly sim: Simulation;
  readonly scene: string;

  constructor(subjects: number, seed: number, options: { scene?: string; index?: NeighbourIndex; scale?: number } = {}) {
    if (!Number.isInteger(subjects) || subjects < 0) throw new RangeError(`subjects = ${subjects}; expected a whole number >= 0`);
    this.scene = options.scene ?? 'street';
    const crowd: { subjects: number; scale?: number } = { subjects };
    if (options.scale !== undefined) crowd.scale = options.scale;
    const cfg = configWith({ seed, scene: this.scene, crowd });
    this.sim = new Simulation(cfg, getScene(this.scene), options.index ? { index: options.index } : {});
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
