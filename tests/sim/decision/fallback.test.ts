import { describe, expect, it } from 'vitest';
import { chooseFallback, fallbackDurations, FALLBACK_MODES } from '../../../src/sim/decision/fallback';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { GazeMode } from '../../../src/sim/world/world';
import { addPerson, gazeEvents, harness } from '../behaviour/gaze-test-world';

describe('fallback gaze: a direction relative to the subject, never up (paper, Study 2)', () => {
  const f = configWith({}).walking.fallback;

  it('the only directions are ground, ahead, left, right and other side', () => {
    expect([...FALLBACK_MODES].sort()).toEqual([GazeMode.ground, GazeMode.ahead, GazeMode.left, GazeMode.right, GazeMode.otherSide].sort());
    const rng = new RngStreams(1).stream('x');
    const seen = new Set<number>();
    for (let k = 0; k < 5000; k++) {
      seen.add(chooseFallback(rng, f, false));
      seen.add(chooseFallback(rng, f, true));
    }
    expect([...seen].sort()).toEqual([...FALLBACK_MODES].sort());
  });

  it('without a declined look, directions follow the configured weights (chi-square, 4 dof, alpha 0.001: 18.467)', () => {
    const rng = new RngStreams(2).stream('x');
    const n = 20000;
    const counts = new Map<number, number>();
    for (let k = 0; k < n; k++) {
      const m = chooseFallback(rng, f, false);
      counts.set(m, (counts.get(m) ?? 0) + 1);
    }
    const w = f.weights;
    const weights = [w.ground, w.ahead, w.left, w.right, w.otherSide];
    const total = weights.reduce((a, b) => a + b, 0);
    let x2 = 0;
    FALLBACK_MODES.forEach((m, i) => {
      const e = (weights[i]! / total) * n;
      x2 += ((counts.get(m) ?? 0) - e) ** 2 / e;
    });
    expect(x2).toBeLessThan(18.467);
  });

  it('after a declined look the ground comes first with probability groundOnDecline, plus its share of the rest', () => {
    const rng = new RngStreams(3).stream('x');
    const n = 20000;
    let ground = 0;
    for (let k = 0; k < n; k++) if (chooseFallback(rng, f, true) === GazeMode.ground) ground++;
    const w = f.weights;
    const pGround = f.groundOnDecline + (1 - f.groundOnDecline) * (w.ground / (w.ground + w.ahead + w.left + w.right + w.otherSide));
    expect(Math.abs(ground / n - pGround)).toBeLessThan(4 * Math.sqrt((pGround * (1 - pGround)) / n));
  });

  it('ground gazes use the ground durations (Table 2: 0.5-2.5 s), the others their own range', () => {
    const g = configWith({ walking: { fallback: { durations: { other: { minS: 0.2, maxS: 0.4, avgS: 0.3 } } } } }).walking.fallback;
    expect(fallbackDurations(g, GazeMode.ground)).toEqual({ minS: 0.5, maxS: 2.5, avgS: 1.5 });
    expect(fallbackDurations(g, GazeMode.left)).toEqual({ minS: 0.2, maxS: 0.4, avgS: 0.3 });
  });

  it('in the running behaviour, fallback gaze points are never above eye height: ground pitches down, the others are level', () => {
    const h = harness('walking', { seed: 5 });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true, vx: 1.2 });
    const eyeH = w.lookH[s]!;
    let maxH = -Infinity;
    h.run(120, () => {
      if (w.gazeMode[s] !== GazeMode.none) maxH = Math.max(maxH, w.gazePointH[s]!);
    });
    const starts = gazeEvents(h.events).filter((e) => e.type === 'gaze-start');
    expect(starts.length).toBeGreaterThan(50);
    const seen = new Set<string>();
    for (const e of starts) {
      seen.add(e.gaze.direction);
      expect(e.gaze.reason).toBe('fallback');
      expect(e.gaze.targetPoint[2]).toBe(e.gaze.direction === 'ground' ? 0 : eyeH);
    }
    expect([...seen].sort()).toEqual(['ahead', 'ground', 'left', 'otherSide', 'right']);
    expect(maxH).toBeLessThanOrEqual(eyeH);
  });
});
