import type { SimConfig } from '../config/config-schema';
import type { PerceivedSet } from '../attention/potential-targets';
import type { Rng } from '../random/rng-streams';

/**
 * Watchfulness (paper, Section 4: "the avatars are always attentive to changes in surrounding
 * potential targets ... even during a gaze shift"): at each behaviour tick during a gaze, a NEW
 * potential target (an entity not perceived at all at the previous tick: it just appeared) that
 * lies in a higher-priority attention area than the current target's, or in a closer proxemic zone,
 * may cut the gaze short once it has lasted `minGazeS` seconds, with `interruptProbability`.
 */
export type WatchfulnessConfig = SimConfig['watchfulness'];

/** Area and zone used for a gaze at a direction (no entity): any entity is of higher priority and closer. */
export const DIRECTION_AREA = 4;
export const DIRECTION_ZONE = 5;

/**
 * Index in `set` of the newcomer that could interrupt the current gaze, or -1. `prev` holds the
 * previous tick's perceived entities as (slot, uid) pairs in ascending slot order, `prevCount`
 * pairs; `set` is in ascending slot order too, so one merge walk finds the newcomers. Among them
 * the one in the best area wins, then the closest zone, then the lowest slot. Only eligible
 * entries (`set.eligible`, i.e. potential and not in memory) count. No random draw.
 */
export function findInterrupter(set: PerceivedSet, prev: Int32Array, prevCount: number, curArea: number, curZone: number, w: WatchfulnessConfig): number {
  if (!w.enabled || (!w.higherArea && !w.closerZone)) return -1;
  let best = -1;
  let j = 0;
  for (let i = 0; i < set.count; i++) {
    if (set.eligible[i] !== 1) continue;
    const a = set.area[i]!;
    const z = set.zone[i]!;
    const qualifies = (w.higherArea && a < curArea) || (w.closerZone && z < curZone);
    if (!qualifies) continue;
    // Only a qualifying entry needs to know whether it is new: the merge walk (both lists
    // ascending by slot) advances only as far as the last of them.
    const slot = set.slot[i]!;
    while (j < prevCount && prev[2 * j]! < slot) j++;
    const isNew = !(j < prevCount && prev[2 * j] === slot && prev[2 * j + 1] === set.uid[i]);
    if (!isNew) continue;
    if (best < 0 || a < set.area[best]! || (a === set.area[best] && z < set.zone[best]!)) best = i;
  }
  return best;
}

/** Whether a found newcomer interrupts a gaze that has lasted `elapsedS` seconds: after minGazeS, with interruptProbability (one draw, only then). */
export function interrupts(rng: Rng, elapsedS: number, w: WatchfulnessConfig): boolean {
  if (elapsedS < w.minGazeS) return false;
  return rng.next() < w.interruptProbability;
}
