import type { SimContext, SimSystem } from '../sim-context';

/** PLACEHOLDER (issue #4 owns this file): eyes, head, torso and lids of every person. */
export class RealisationSystem implements SimSystem {
  constructor(_ctx: SimContext) {}
  update(_ctx: SimContext): void {}
}
