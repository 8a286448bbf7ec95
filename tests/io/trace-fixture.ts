import { defaultConfig } from '../../src/sim/config/defaults';
import type { Trace, TraceGaze } from '../../src/trace/trace-format';

/** A gaze record with defaults for the fields a test does not set. */
export function gazeRecord(p: Partial<TraceGaze> & Pick<TraceGaze, 'id' | 'agent' | 'start' | 'end'>): TraceGaze {
  return {
    situation: 'walking', plannedS: p.end - p.start, direction: 'ground', targetId: null, targetKind: null, targetType: 'ground',
    zone: null, area: null, distanceM: null, bearingDeg: null, farSide: false, reason: 'fallback', endCause: 'elapsed',
    choiceP: null, lookP: null, candidates: 0, targetPoint: [0, 0, 0], ...p,
  };
}

/**
 * A small hand-made street trace: subject 1 walks along +x at y = 0 (facing +x), subject 2
 * stands at (0, 5) facing -y; person 3 is a passer-by. Gazes of every kind of direction.
 */
export function fixtureTrace(): Trace {
  const config = defaultConfig();
  const gazes: TraceGaze[] = [
    gazeRecord({ id: 0, agent: 1, start: 0, end: 1.5, direction: 'ground', targetType: 'ground', targetPoint: [2.5, 0, 0] }),
    gazeRecord({ id: 1, agent: 1, start: 1.5, end: 2.25, direction: 'entity', targetId: 3, targetKind: 'person', targetType: 'oppositeGender', zone: 'public', area: 1, distanceM: 5, bearingDeg: 10, reason: 'choice', choiceP: 0.5, lookP: 0.8, candidates: 2, targetPoint: [6, 1, 1.62] }),
    gazeRecord({ id: 2, agent: 2, start: 0, end: 1, direction: 'left', targetType: 'left', targetPoint: [10, 5, 1.62] }),
    gazeRecord({ id: 3, agent: 2, start: 1, end: 2, direction: 'otherSide', targetType: 'otherSide', endCause: 'interrupted', targetPoint: [-12, 5, 1.62] }),
    gazeRecord({ id: 4, agent: 1, start: 2.25, end: 3, direction: 'entity', targetId: 9, targetKind: 'shop', targetType: 'shops', zone: 'social', area: 2, distanceM: 2, bearingDeg: 90, reason: 'choice', endCause: 'run-end', targetPoint: [3, 2, 1.5] }),
  ];
  return {
    format: 'idle-gaze-trace', version: 1, seed: config.seed, scene: config.scene, situation: 'walking', durationS: 3, stepHz: config.stepHz, config,
    people: [
      { uid: 1, kind: 'person', gender: 'female', subject: true, profile: { personality: 'extrovert', glanceStyle: 'short' }, bornS: 0, leftS: null },
      { uid: 2, kind: 'person', gender: 'male', subject: true, profile: { personality: 'introvert', glanceStyle: 'long' }, bornS: 0, leftS: null },
      { uid: 3, kind: 'person', gender: 'male', subject: false, profile: null, bornS: 0, leftS: 2.5 },
    ],
    gazes,
    blinks: [{ agent: 1, start: 1.45, end: 1.6, cause: 'gaze-shift' }],
    exposures: [{ agent: 1, time: 3, exposureS: { oppositeGender: 2, shops: 1 } }],
    tracks: {
      sampleHz: 1,
      subjects: [
        { agent: 1, t: [0, 1, 2, 3], x: [0, 1, 2, 3], y: [0, 0, 0, 0], bodyYaw: [0, 0, 0, 0], torsoYaw: [0, 0, 0, 0], headYaw: [0, 0.1, 0.2, 0.3], headPitch: [-0.3, -0.3, 0, 0], eyeYaw: [0, 0, 0, 0], eyePitch: [0, 0, 0, 0], lid: [0, 0, 1, 0] },
        { agent: 2, t: [0, 1, 2, 3], x: [0, 0, 0, 0], y: [5, 5, 5, 5], bodyYaw: [-Math.PI / 2, -1.5708, -1.5708, -1.5708].map((v) => Math.round(v * 1e4) / 1e4), torsoYaw: [0, 0, 0, 0], headYaw: [0, 0, 0, 0], headPitch: [0, 0, 0, 0], eyeYaw: [0, 0, 0, 0], eyePitch: [0, 0, 0, 0], lid: [0, 0, 0, 0] },
      ],
    },
  };
}
