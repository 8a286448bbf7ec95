import type { FallbackConfig } from '../config/config-schema';
import { pickWeighted, type Rng } from '../random/rng-streams';
import { GazeMode } from '../world/world';
import type { StratifiedRng } from './stratified-draws';

/**
 * The fallback gaze (paper, Section 4): when no target is picked, or the look at the picked one
 * is declined, the subject looks in a direction relative to itself. The directions are ground
 * (pitched down), ahead, left, right (level) and the other side of the street; never up, up-left
 * or up-right (paper, Study 2, observation 4), so no such direction exists here at all.
 */
export const FALLBACK_MODES: readonly number[] = [GazeMode.ground, GazeMode.ahead, GazeMode.left, GazeMode.right, GazeMode.otherSide];

const weights = new Float64Array(5);

/**
 * Picks a fallback direction (a GazeMode code). After a declined look (gaze aversion) the ground
 * comes first with probability `groundOnDecline` (paper, Study 2, observation 2); otherwise the
 * direction is drawn by the configured relative weights. `strat`, if given, supplies both draws
 * instead (key `keyBase` the ground-on-decline draw, `keyBase + 1` the direction pick), with `rng`
 * as its shadow, so `rng` advances the same either way (see StratifiedRng).
 */
export function chooseFallback(rng: Rng, f: FallbackConfig, declined: boolean, strat: StratifiedRng | null = null, keyBase = 0): number {
  let src: Rng = rng;
  if (strat !== null) {
    strat.shadow = rng;
    strat.key = keyBase;
    src = strat;
  }
  if (declined && src.next() < f.groundOnDecline) return GazeMode.ground;
  if (strat !== null) strat.key = keyBase + 1;
  const w = f.weights;
  weights[0] = w.ground;
  weights[1] = w.ahead;
  weights[2] = w.left;
  weights[3] = w.right;
  weights[4] = w.otherSide;
  const i = pickWeighted(src, weights, 5);
  return FALLBACK_MODES[i < 0 ? 1 : i]!;
}

/** Duration range (seconds) of a fallback direction: the ground's (Table 2: 0.5-2.5 s walking) or the others'. */
export function fallbackDurations(f: FallbackConfig, mode: number): FallbackConfig['durations']['ground'] {
  return mode === GazeMode.ground ? f.durations.ground : f.durations.other;
}
