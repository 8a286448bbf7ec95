import { describe, expect, it } from 'vitest';
import { lastAtOrBefore, ReplaySource } from '../../../src/ui/replay/replay-source';
import { fixtureTrace } from '../../io/trace-fixture';

describe('ReplaySource: poses from tracks, current gaze from gaze events', () => {
  const src = new ReplaySource(fixtureTrace());

  it('interpolates positions between samples and is exact at the samples', () => {
    expect(src.poseAt(1, 1)!.x).toBe(1);
    expect(src.poseAt(1, 1.5)!.x).toBeCloseTo(1.5, 12);
    expect(src.poseAt(1, 2.25)!.headYaw).toBeCloseTo(0.225, 12);
    expect(src.poseAt(1, 2.5)!.lid).toBeCloseTo(0.5, 12);
  });

  it('a subject is present from its first to its last sample only', () => {
    expect(src.poseAt(1, -0.1)).toBeNull();
    expect(src.poseAt(1, 3.01)).toBeNull();
    expect(src.posesAt(3).map((p) => p.uid)).toEqual([1, 2]);
    expect(src.poseAt(99, 1)).toBeNull();
  });

  it('the current gaze is the one with start <= t < end', () => {
    expect(src.gazeAt(1, 0)!.id).toBe(0);
    expect(src.gazeAt(1, 1.49)!.id).toBe(0);
    expect(src.gazeAt(1, 1.5)!.id).toBe(1);
    expect(src.gazeAt(1, 2.9)!.id).toBe(4);
    expect(src.gazeAt(1, 3)).toBeNull();
    expect(src.gazeAt(2, 1.2)!.direction).toBe('otherSide');
    expect(src.poseAt(2, 0.5)!.gaze!.direction).toBe('left');
  });

  it('angles interpolate the short way round', () => {
    const t = fixtureTrace();
    t.tracks.subjects[0]!.bodyYaw = [3.1, -3.1, 0, 0];
    const s = new ReplaySource(t);
    const mid = s.poseAt(1, 0.5)!.bodyYaw;
    expect(Math.abs(Math.abs(mid) - Math.PI)).toBeLessThan(0.01);
  });

  it('duration covers the trace', () => {
    expect(src.durationS).toBe(3);
    expect(lastAtOrBefore([0, 1, 2], 1.5)).toBe(1);
    expect(lastAtOrBefore([0, 1, 2], -1)).toBe(-1);
    expect(lastAtOrBefore([], 1)).toBe(-1);
  });
});
