import { describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import type { GazeEvent } from '../../src/sim/events/gaze-event';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { Kind } from '../../src/sim/world/entity-kind';
import { Flag } from '../../src/sim/world/world';
import { durationProblems, perceivableProblems } from './sim-checks';

/**
 * The independent checks used by the property and soak tests must themselves be able to fail:
 * a target in the blind cone and out of view, a wrong zone, a duration above its row's maximum.
 */
function gaze(over: Partial<GazeEvent>): GazeEvent {
  return {
    id: 1, agent: 1, situation: 'walking', start: 0, end: 1, plannedS: 1, direction: 'entity', targetId: 2, targetKind: 'person',
    targetType: 'sameGender', zone: 'public', area: 1, distanceM: 5, bearingDeg: 0, farSide: false, reason: 'choice', endCause: 'elapsed',
    choiceP: 1, lookP: 1, candidates: 1, targetPoint: [5, 0, 1.6], ...over,
  };
}

function worldWithPair(targetX: number, targetY: number) {
  const cfg = defaultConfig();
  cfg.crowd.subjects = 0;
  const sim = new Simulation(cfg, getScene('street'));
  const w = sim.world;
  for (let s = 0; s < w.count; s++) if (w.isActive(s)) w.remove(s);
  const a = w.add({ kind: Kind.person, x: 0, y: 0, yaw: 0, flags: Flag.subject }, 0);
  const b = w.add({ kind: Kind.person, x: targetX, y: targetY }, 0);
  return { sim, a: w.uid[a]!, b: w.uid[b]! };
}

describe('the independent perception and duration checks', () => {
  it('accept a target straight ahead in the public zone, in the central view', () => {
    const { sim, a, b } = worldWithPair(5, 0);
    expect(perceivableProblems(sim, gaze({ agent: a, targetId: b, distanceM: 5, bearingDeg: 0, zone: 'public', area: 1 }))).toEqual([]);
  });

  it('refuse a target behind the subject in the public blind cone and outside the view', () => {
    const { sim, a, b } = worldWithPair(-5, 0);
    const p = perceivableProblems(sim, gaze({ agent: a, targetId: b, distanceM: 5, bearingDeg: 180, zone: 'public', area: 3 }));
    expect(p.join('\n')).toMatch(/not perceivable/);
  });

  it('refuse a wrong zone, distance, bearing or area', () => {
    const { sim, a, b } = worldWithPair(5, 0);
    const p = perceivableProblems(sim, gaze({ agent: a, targetId: b, distanceM: 4, bearingDeg: 30, zone: 'social', area: 2 })).join('\n');
    expect(p).toMatch(/distanceM 4/);
    expect(p).toMatch(/zone social but/);
    expect(p).toMatch(/bearingDeg 30/);
    expect(p).toMatch(/area 2 but/);
  });

  it('refuse a target beyond the perception range', () => {
    const { sim, a, b } = worldWithPair(30, 0);
    expect(perceivableProblems(sim, gaze({ agent: a, targetId: b, distanceM: 30, zone: 'extra' })).join('\n')).toMatch(/beyond the perception range/);
  });

  it('refuse durations outside the row, and elapsed gazes that overran their plan by more than one step', () => {
    const cfg = defaultConfig();
    const dt = 1 / 60;
    expect(durationProblems(gaze({ plannedS: 1, start: 0, end: 1 }), cfg, dt)).toEqual([]);
    expect(durationProblems(gaze({ plannedS: 2, start: 0, end: 2 }), cfg, dt).join('\n')).toMatch(/planned 2 s outside walking\.table\.sameGender \[0\.24, 1\.24\]/);
    expect(durationProblems(gaze({ plannedS: 1, start: 0, end: 1.2 }), cfg, dt).join('\n')).toMatch(/more than one step/);
    expect(durationProblems(gaze({ targetId: null, direction: 'ground', targetType: 'ground', plannedS: 3, start: 0, end: 3 }), cfg, dt).join('\n')).toMatch(/walking\.fallback\.durations\.ground/);
  });
});
