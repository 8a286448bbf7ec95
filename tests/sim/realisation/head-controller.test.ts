import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { DEG } from '../../../src/sim/math/det-math';
import { AngularProfile } from '../../../src/sim/realisation/angular-profile';
import { HeadController } from '../../../src/sim/realisation/head-controller';
import { realisationParams } from '../../../src/sim/realisation/realisation-params';

const paramsWith = (alignment: number) => realisationParams(configWith({ realisation: { head: { alignment } } }));

describe('HeadController.goal (Pejsa et al. 2015 head alignment)', () => {
  const h = new HeadController(new AngularProfile());

  it('with alignment 0 turns only as far as the eyes (35 degrees) cannot reach', () => {
    const p = paramsWith(0);
    h.goal(20 * DEG, 0, p);
    expect(h.goalYaw).toBe(0);
    h.goal(-60 * DEG, 0, p);
    expect(h.goalYaw / DEG).toBeCloseTo(-25, 9);
    h.goal(0, -40 * DEG, p);
    expect(h.goalPitch / DEG).toBeCloseTo(-15, 9); // eyes 25 down
    h.goal(0, 30 * DEG, p);
    expect(h.goalPitch / DEG).toBeCloseTo(10, 9); // eyes 20 up
  });

  it('with alignment 1 faces the target, within the head range', () => {
    const p = paramsWith(1);
    h.goal(20 * DEG, -10 * DEG, p);
    expect(h.goalYaw / DEG).toBeCloseTo(20, 9);
    expect(h.goalPitch / DEG).toBeCloseTo(-10, 9);
    h.goal(150 * DEG, -80 * DEG, p);
    expect(h.goalYaw / DEG).toBeCloseTo(90, 9);
    expect(h.goalPitch / DEG).toBeCloseTo(-45, 9);
  });

  it('with the default alignment takes the minimum plus half the rest', () => {
    const p = realisationParams(configWith({}));
    expect(p.headAlignment).toBe(0.5);
    h.goal(60 * DEG, 0, p);
    expect(h.goalYaw / DEG).toBeCloseTo(25 + 0.5 * 35, 9);
    h.goal(-10 * DEG, 0, p);
    expect(h.goalYaw / DEG).toBeCloseTo(-5, 9);
  });
});
