import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { drawSpeedClass, SpeedClass } from '../../../src/sim/realisation/speed-class';

describe('drawSpeedClass', () => {
  it('uses the mix of the given situation', () => {
    const cfg = configWith({ realisation: { speedClassMix: { waiting: { slow: 1, neutral: 0, fast: 0 }, walking: { slow: 0, neutral: 0, fast: 1 } } } });
    const rng = new RngStreams(1).stream('sc');
    for (let i = 0; i < 50; i++) {
      expect(drawSpeedClass(rng, cfg, 'waiting')).toBe(SpeedClass.slow);
      expect(drawSpeedClass(rng, cfg, 'walking')).toBe(SpeedClass.fast);
    }
  });
});
