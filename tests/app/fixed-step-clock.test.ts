import { describe, expect, it } from 'vitest';
import { FixedStepClock } from '../../src/app/fixed-step-clock';

const limits = { dtS: 1 / 60, maxFrameS: 0.1, maxStepsPerFrame: 8, budgetMs: 10 };

describe('FixedStepClock', () => {
  it('pays out one step per 60 Hz frame at time scale 1, keeping the fraction', () => {
    const c = new FixedStepClock(limits);
    let steps = 0;
    for (let i = 0; i < 600; i++) {
      const g = c.beginFrame(1 / 60, 1);
      steps += g;
      c.endFrame(g);
    }
    // 10 s of frames give 600 steps (floating-point fractions never lose or gain a whole step).
    expect(Math.abs(steps - 600)).toBeLessThanOrEqual(1);
    expect(c.behind).toBe(false);
  });

  it('scales with the time scale (2x: two steps a frame; 0.5x: one every other frame)', () => {
    const c = new FixedStepClock(limits);
    const grants: number[] = [];
    for (let i = 0; i < 4; i++) {
      const g = c.beginFrame(1 / 60, 2);
      grants.push(g);
      c.endFrame(g);
    }
    expect(grants).toEqual([2, 2, 2, 2]);
    const h = new FixedStepClock(limits);
    let total = 0;
    for (let i = 0; i < 60; i++) {
      const g = h.beginFrame(1 / 60, 0.5);
      total += g;
      h.endFrame(g);
    }
    expect(total).toBeGreaterThanOrEqual(29);
    expect(total).toBeLessThanOrEqual(30);
  });

  it('a hidden tab (a 30 s frame) never makes the simulation jump: the frame is clamped to maxFrameS', () => {
    const c = new FixedStepClock(limits);
    const g = c.beginFrame(30, 1);
    // 0.1 s clamp -> 6 steps, not 1800.
    expect(g).toBe(6);
    c.endFrame(g);
    expect(c.beginFrame(1 / 60, 1)).toBe(1);
  });

  it('caps the steps of one frame and drops the excess instead of building a backlog', () => {
    const c = new FixedStepClock({ ...limits, maxStepsPerFrame: 3 });
    const g = c.beginFrame(0.1, 1);
    expect(g).toBe(3);
    c.endFrame(g);
    expect(c.behind).toBe(true);
    // The next ordinary frame asks for one step again, not for the 3 dropped ones.
    expect(c.beginFrame(1 / 60, 1)).toBe(1);
  });

  it('when the frame budget stops stepping early, the rest is dropped and the speed ratio says so', () => {
    const c = new FixedStepClock(limits);
    for (let i = 0; i < 60; i++) {
      const g = c.beginFrame(1 / 30, 1);
      expect(g).toBe(2);
      // Only one of the two granted steps fits the budget.
      c.endFrame(1);
    }
    expect(c.behind).toBe(true);
    expect(c.takeSpeedRatio()).toBeCloseTo(0.5, 6);
    // After the call the window restarts.
    expect(c.takeSpeedRatio()).toBe(1);
  });
});
