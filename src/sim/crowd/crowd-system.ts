import type { SimContext, SimSystem } from '../sim-context';

/** PLACEHOLDER (issue #3 owns this file): spawns the scene's entities and moves the crowd. */
export class CrowdSystem implements SimSystem {
  constructor(_ctx: SimContext) {}
  /** Creates the scene's static objects and initial crowd at time 0. */
  init(_ctx: SimContext): void {}
  update(_ctx: SimContext): void {}
}
