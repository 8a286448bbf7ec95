import { describe, expect, it } from 'vitest';
import { DEG, dcos, dsin } from '../../../src/sim/math/det-math';
import { GazeDirection } from '../../../src/sim/realisation/gaze-direction';
import { GazeMode, World } from '../../../src/sim/world/world';

function person(yawDeg: number) {
  const w = new World(4);
  const s = w.add({ kind: 0, x: 2, y: -1, yaw: yawDeg * DEG }, 0);
  return { w, s };
}

function aim(w: World, s: number, mode: number, bearingWorldDeg: number, dist: number, h: number) {
  w.gazeMode[s] = mode;
  w.gazePointX[s] = w.posX[s]! + dist * dcos(bearingWorldDeg * DEG);
  w.gazePointY[s] = w.posY[s]! + dist * dsin(bearingWorldDeg * DEG);
  w.gazePointH[s] = h;
}

describe('GazeDirection', () => {
  const g = new GazeDirection();

  it('gives the yaw of the gaze point relative to the body facing (positive left) and its pitch from the eyes', () => {
    const { w, s } = person(30);
    aim(w, s, GazeMode.entity, 100, 4, w.lookH[s]! - 4 * Math.tan(20 * DEG));
    g.compute(w, s, 0);
    expect(g.yaw / DEG).toBeCloseTo(70, 6);
    expect(g.pitch / DEG).toBeCloseTo(-20, 6);
    aim(w, s, GazeMode.entity, -40, 4, w.lookH[s]!);
    g.compute(w, s, 0);
    expect(g.yaw / DEG).toBeCloseTo(-70, 6);
    expect(g.pitch).toBeCloseTo(0, 12);
  });

  it('looks ahead and level for mode none, wherever the gaze point is', () => {
    const { w, s } = person(30);
    aim(w, s, GazeMode.none, 170, 4, 0);
    g.compute(w, s, 1);
    expect(g.yaw).toBe(0);
    expect(g.pitch).toBe(0);
  });

  it('keeps every idle mode level at most, but lets the random baseline look up', () => {
    const { w, s } = person(0);
    for (const mode of [GazeMode.entity, GazeMode.ground, GazeMode.ahead, GazeMode.left, GazeMode.right, GazeMode.otherSide]) {
      aim(w, s, mode, 45, 3, 6);
      g.compute(w, s, 0);
      expect(g.pitch).toBe(0);
      expect(g.yaw / DEG).toBeCloseTo(45, 6);
    }
    aim(w, s, GazeMode.random, 45, 3, w.lookH[s]! + 3);
    g.compute(w, s, 0);
    expect(g.pitch / DEG).toBeCloseTo(45, 6);
  });

  it('takes a target nearly behind on the side the gaze is already on, and others directly', () => {
    const { w, s } = person(0);
    aim(w, s, GazeMode.entity, -175, 5, w.lookH[s]!);
    g.compute(w, s, 120 * DEG);
    expect(g.yaw / DEG).toBeCloseTo(185, 6);
    g.compute(w, s, -120 * DEG);
    expect(g.yaw / DEG).toBeCloseTo(-175, 6);
    // Not behind: never unwrapped, whatever the current gaze.
    aim(w, s, GazeMode.entity, -100, 5, w.lookH[s]!);
    g.compute(w, s, 170 * DEG);
    expect(g.yaw / DEG).toBeCloseTo(-100, 6);
  });
});
