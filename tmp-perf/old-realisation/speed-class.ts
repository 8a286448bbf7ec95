import type { SimConfig } from '../../src/sim/config/config-schema';
import type { Situation } from '../../src/sim/events/gaze-event';
import { pickWeighted, type Rng } from '../../src/sim/random/rng-streams';

/** Speed classes as stored in `World.speedClass` (the paper annotated movements as slow, neutral or fast). */
export const SpeedClass = { slow: 0, neutral: 1, fast: 2 } as const;

const weights = new Float64Array(3);

/**
 * Draws a person's movement speed class (0 slow, 1 neutral, 2 fast) from the situation's mix
 * (`realisation.speedClassMix.waiting|walking`). Drawn once per person when it is first seen.
 */
export function drawSpeedClass(rng: Rng, cfg: SimConfig, situation: Situation): number {
  const mix = cfg.realisation.speedClassMix[situation];
  weights[0] = mix.slow;
  weights[1] = mix.neutral;
  weights[2] = mix.fast;
  const k = pickWeighted(rng, weights, 3);
  return k < 0 ? SpeedClass.neutral : k;
}
