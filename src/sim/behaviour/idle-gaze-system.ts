import type { SimContext, SimSystem } from '../sim-context';

/** PLACEHOLDER (issue #2 owns this file): the paper's idle-gaze behaviours for every subject. */
export class IdleGazeSystem implements SimSystem {
  constructor(_ctx: SimContext) {}
  update(_ctx: SimContext): void {}
  /** Ends all open gazes (reason run-end) so that observers see complete events. */
  finish(_ctx: SimContext): void {}
}
