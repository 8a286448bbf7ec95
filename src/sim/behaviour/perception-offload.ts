import type { PerceivedSet, PerceptionParams } from '../attention/potential-targets';
import type { World } from '../world/world';

/**
 * Another thread that perceives for some of a step's behaviour ticks while the behaviour runs the
 * others (issue 8: the second core). A tick's perception (the neighbour query and `perceive`)
 * reads only the world: positions, velocities, facings, realised head yaws, flags, owners, none of
 * which a behaviour writes during its update; so a tick that takes its perceived set from here
 * decides exactly as if it had perceived itself, and the run is the same to the bit. The node
 * implementation is src/node/sim-thread.ts; without one, every tick perceives itself.
 */
export interface PerceptionOffload {
  /**
   * Starts perceiving, against `world` as it is now and with `params`, for the subjects in slots
   * `slots[0..n)` (ascending): job j is slot slots[j]. False if it cannot (nothing started).
   */
  start(world: World, params: PerceptionParams, slots: Int32Array, n: number): boolean;
  /** Job `j`'s perceived set into `out`, waiting for it; false if there is none (the caller perceives itself). */
  take(j: number, out: PerceivedSet): boolean;
  /** Waits until the started jobs are done, so that nothing reads the world after the behaviour's update. */
  finish(): void;
  /** Stops the thread (later starts return false). */
  dispose(): void;
}
