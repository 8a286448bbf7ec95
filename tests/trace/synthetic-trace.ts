import { defaultConfig } from '../../src/sim/config/defaults';
import type { Trace, TraceGaze, TracePerson } from '../../src/trace/trace-format';

/** A gaze record with defaults for the fields a test does not care about. */
export function gaze(p: Partial<TraceGaze> & Pick<TraceGaze, 'id' | 'agent' | 'start' | 'end'>): TraceGaze {
  return {
    situation: 'walking',
    plannedS: p.end - p.start,
    direction: 'ground',
    targetId: null,
    targetKind: null,
    targetType: 'ground',
    zone: null,
    area: null,
    distanceM: null,
    bearingDeg: null,
    farSide: false,
    reason: 'fallback',
    endCause: 'elapsed',
    choiceP: null,
    lookP: null,
    candidates: 0,
    targetPoint: [0, 0, 0],
    ...p,
  };
}

/** A subject person record. */
export function subject(uid: number, extra: Partial<TracePerson> = {}): TracePerson {
  return { uid, kind: 'person', gender: uid % 2 ? 'female' : 'male', subject: true, profile: { personality: 'extrovert', glanceStyle: 'short' }, bornS: 0, leftS: null, ...extra };
}

/**
 * A small hand-built trace of the street scene: two subjects, a few gazes of every kind, blinks,
 * an exposure summary and short tracks. Every number is exactly representable after rounding.
 */
export function syntheticTrace(): Trace {
  const config = defaultConfig();
  const people: TracePerson[] = [subject(1), subject(2, { profile: { personality: 'introvert', glanceStyle: 'long' } }), { uid: 3, kind: 'person', gender: 'male', subject: false, profile: null, bornS: 0.5, leftS: 3.25 }];
  const gazes: TraceGaze[] = [
    gaze({ id: 0, agent: 1, start: 0, end: 1.5 }),
    gaze({ id: 1, agent: 2, start: 0, end: 0.75, direction: 'entity', targetId: 3, targetKind: 'person', targetType: 'oppositeGender', distanceM: 4.25, bearingDeg: 12.5, area: 1, zone: 'public', reason: 'choice', choiceP: 0.25, lookP: 0.8, candidates: 4, targetPoint: [1.5, 2.25, 1.62] }),
    gaze({ id: 2, agent: 1, start: 1.5, end: 2.25, direction: 'entity', targetId: 10, targetKind: 'shop', targetType: 'shops', distanceM: 2.5, bearingDeg: -80, area: 2, zone: 'social', reason: 'choice', choiceP: 0.5, lookP: 0.8, candidates: 3 }),
    gaze({ id: 3, agent: 2, start: 0.75, end: 2, direction: 'otherSide', targetType: 'otherSide', endCause: 'interrupted' }),
    gaze({ id: 4, agent: 1, start: 2.25, end: 3, direction: 'ahead', targetType: 'ahead', endCause: 'run-end' }),
  ];
  return {
    format: 'idle-gaze-trace',
    version: 1,
    seed: config.seed,
    scene: config.scene,
    situation: 'walking',
    durationS: 3,
    stepHz: config.stepHz,
    config,
    people,
    gazes,
    blinks: [{ agent: 1, start: 1.45, end: 1.6, cause: 'gaze-shift' }, { agent: 2, start: 2.5, end: 2.7, cause: 'spontaneous' }],
    exposures: [{ agent: 1, time: 3, exposureS: { cars: 1.25, shops: 3 } }],
    tracks: {
      sampleHz: 2,
      subjects: [1, 2].map((agent) => ({
        agent,
        t: [0, 0.5, 1],
        x: [0, 0.7, 1.4],
        y: [agent, agent, agent],
        bodyYaw: [0, 0, 0.1],
        torsoYaw: [0, 0.01, 0.02],
        headYaw: [0, -0.2, -0.4],
        headPitch: [0, -0.1, -0.3],
        eyeYaw: [0, 0.1, 0],
        eyePitch: [0, 0, -0.05],
        lid: [0, 1, 0],
      })),
    },
  };
}
