import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { DEG } from '../../../src/sim/math/det-math';
import { AngularProfile } from '../../../src/sim/realisation/angular-profile';
import { realisationParams } from '../../../src/sim/realisation/realisation-params';
import { TorsoController } from '../../../src/sim/realisation/torso-controller';

describe('TorsoController.goal', () => {
  const t = new TorsoController(new AngularProfile());
  const p = realisationParams(configWith({})); // threshold 45, minGazeS 1.5, range 45, reach of head + eyes 125

  it('takes the part beyond the threshold for large, lasting gazes, within its range', () => {
    expect(t.goal(70 * DEG, 2, 0, p) / DEG).toBeCloseTo(25, 9);
    expect(t.goal(-120 * DEG, 2, 0, p) / DEG).toBeCloseTo(-45, 9);
  });

  it('stays where it is for large but short glances, and relaxes to the body facing for gazes within the threshold', () => {
    expect(t.goal(100 * DEG, 1, 10 * DEG, p) / DEG).toBeCloseTo(10, 9);
    expect(t.goal(30 * DEG, 5, 10 * DEG, p)).toBe(0);
    expect(t.goal(30 * DEG, 0.5, -10 * DEG, p)).toBe(0);
  });

  it('always turns far enough for head and eyes to reach the target', () => {
    // Twisted -20 degrees, a short glance at 115 degrees: 115 - 125 = -10 is the least torso that reaches it.
    expect(t.goal(115 * DEG, 0.5, -20 * DEG, p) / DEG).toBeCloseTo(-10, 9);
    // Straight behind, even briefly: the torso goes to its limit.
    expect(t.goal(180 * DEG, 0.5, 0, p) / DEG).toBeCloseTo(45, 9);
  });
});
