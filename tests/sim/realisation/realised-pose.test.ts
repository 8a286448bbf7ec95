import { describe, expect, it } from 'vitest';
import { DEG } from '../../../src/sim/math/det-math';
import { isMidBlink, newRealisedPose, readRealisedPose } from '../../../src/sim/realisation/realised-pose';
import { World } from '../../../src/sim/world/world';

describe('readRealisedPose', () => {
  it('reads the realised angles in degrees, with the line of sight in the world', () => {
    const w = new World(4);
    const s = w.add({ kind: 0, x: 0, y: 0, yaw: 170 * DEG }, 0);
    w.torsoYaw[s] = 10 * DEG; w.headYaw[s] = 20 * DEG; w.headPitch[s] = -15 * DEG;
    w.eyeYaw[s] = 5 * DEG; w.eyePitch[s] = -5 * DEG; w.lid[s] = 0.4;
    const out = newRealisedPose();
    expect(readRealisedPose(w, s, out)).toBe(out);
    expect(out.torsoYawDeg).toBeCloseTo(10, 9);
    expect(out.headYawDeg).toBeCloseTo(20, 9);
    expect(out.headPitchDeg).toBeCloseTo(-15, 9);
    expect(out.eyeYawDeg).toBeCloseTo(5, 9);
    expect(out.eyePitchDeg).toBeCloseTo(-5, 9);
    expect(out.gazeWorldYawDeg).toBeCloseTo(-155, 9); // 205 wrapped
    expect(out.gazePitchDeg).toBeCloseTo(-20, 9);
    expect(isMidBlink(w, s)).toBe(true);
    w.lid[s] = 0;
    expect(isMidBlink(w, s)).toBe(false);
  });
});
