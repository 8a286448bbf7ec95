import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { AngularProfile } from '../../../src/sim/realisation/angular-profile';

const DT = 1 / 60;

describe('AngularProfile', () => {
  it('never moves more than peak * dt in a step and never leaves the segment to the goal', () => {
    const pr = new AngularProfile();
    const ang = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(ang, ang, ang, ang, ang, ang, fc.double({ min: 0.01, max: 10, noNaN: true }), fc.double({ min: 0.1, max: 500, noNaN: true }), (x, y, vx, vy, gx, gy, peak, accel) => {
        pr.step(x, y, vx * 5, vy * 5, gx, gy, peak, accel, DT);
        const moved = Math.hypot(pr.x - x, pr.y - y);
        expect(moved).toBeLessThanOrEqual(peak * DT * (1 + 1e-12) + 1e-15);
        expect(pr.moved).toBeCloseTo(moved, 12);
        // On the segment from (x, y) to the goal: distances add up.
        const d0 = Math.hypot(gx - x, gy - y);
        const d1 = Math.hypot(gx - pr.x, gy - pr.y);
        expect(moved + d1).toBeCloseTo(d0, 9);
        expect(Math.hypot(pr.vx, pr.vy)).toBeLessThanOrEqual(peak * (1 + 1e-12));
      }),
      { seed: 42, numRuns: 2000 },
    );
  });

  it('reaches a static goal with a bell-shaped speed profile: accelerates, cruises at the peak, brakes', () => {
    const pr = new AngularProfile();
    let x = 0, vx = 0;
    const peak = 1.7, accel = 10, goal = 1.2; // 100 deg/s, about 570 deg/s^2, about 69 degrees
    const speeds: number[] = [];
    for (let i = 0; i < 200 && x !== goal; i++) {
      pr.step(x, 0, vx, 0, goal, 0, peak, accel, DT);
      speeds.push((pr.x - x) / DT);
      x = pr.x; vx = pr.vx;
    }
    expect(x).toBe(goal);
    const top = Math.max(...speeds);
    expect(top).toBeCloseTo(peak, 9);
    const iTop = speeds.indexOf(top);
    // Rising to the peak, then falling toward the end.
    for (let i = 1; i <= iTop; i++) expect(speeds[i]!).toBeGreaterThanOrEqual(speeds[i - 1]! - 1e-9);
    expect(speeds[0]!).toBeLessThan(peak / 2);
    expect(speeds[speeds.length - 2]!).toBeLessThan(peak / 2);
    // Time about distance / peak + peak / accel (trapezoid), to a few steps.
    expect(speeds.length * DT).toBeCloseTo(goal / peak + peak / accel, 1);
  });

  it('pursues a goal moving at constant speed with a small steady lag', () => {
    const pr = new AngularProfile();
    let x = 0, vx = 0;
    const w = 0.8; // rad/s, below the peak
    let lag = 0;
    for (let i = 1; i <= 180; i++) {
      const goal = 0.3 + w * i * DT;
      pr.step(x, 0, vx, 0, goal, 0, 1.7, 10, DT);
      x = pr.x; vx = pr.vx;
      if (i > 120) lag = Math.max(lag, goal - x);
    }
    expect(lag).toBeLessThan(0.05);
    expect(vx).toBeCloseTo(w, 1);
  });
});
