import { describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import { EventBus } from '../../src/sim/events/event-bus';
import type { GazeEvent } from '../../src/sim/events/gaze-event';
import { Flag, World } from '../../src/sim/world/world';
import { Gender, Kind } from '../../src/sim/world/entity-kind';
import { parseTraceNdjson } from '../../src/trace/ndjson-reader';
import { TraceRecorder, type RecordableSim } from '../../src/trace/trace-recorder';
import { serializeTrace } from '../../src/trace/trace-io';
import { validateTrace } from '../../src/trace/validate-trace';

/**
 * A stand-in for Simulation that the test drives by hand: a world with one subject walking along
 * +x at 1 m/s and a passer-by that leaves, events emitted at known times.
 */
class FakeSim implements RecordableSim {
  world = new World(8);
  config = defaultConfig();
  time = 0;
  stepIndex = 0;
  ctx = { scene: { name: 'street', situation: 'walking' as const } };
  events = new EventBus();
  gaze = { profileOf: (uid: number) => (uid === 1 ? { personality: 'introvert', glanceStyle: 'long', extra: 1 } : null) };
  subject: number;
  constructor() {
    this.subject = this.world.add({ kind: Kind.person, x: 0, y: 0, gender: Gender.female, flags: Flag.subject | Flag.moving }, 0);
  }
  on(l: Parameters<RecordableSim['on']>[0]) {
    return this.events.on(l);
  }
  step(): void {
    this.stepIndex++;
    this.time = this.stepIndex / this.config.stepHz;
    this.world.posX[this.subject] = this.time * 1.0000001;
    this.world.headYaw[this.subject] = Math.PI / 7;
    this.world.lid[this.subject] = 0.12345;
  }
}

function gazeEvent(id: number, start: number, end: number): GazeEvent {
  return {
    id, agent: 1, situation: 'walking', start, end, plannedS: end - start, direction: 'entity', targetId: 2, targetKind: 'person',
    targetType: 'sameGender', zone: 'social', area: 1, distanceM: 2.123456, bearingDeg: 10.987654, farSide: false, reason: 'choice',
    endCause: null, choiceP: 0.3333333333, lookP: 0.8, candidates: 3, targetPoint: [1.23456, 2.34567, 1.62],
  };
}

/** Runs the scripted scenario for 2 s; `rec` is created after the subject exists (as in Simulation). */
function script(sim: FakeSim, rec: TraceRecorder): void {
  for (let i = 0; i < 120; i++) {
    sim.step();
    if (sim.stepIndex === 6) {
      const slot = sim.world.add({ kind: Kind.person, x: 3, y: 1, gender: Gender.male, flags: Flag.moving }, sim.time);
      sim.events.emit({ type: 'spawn', uid: sim.world.uid[slot]!, slot, time: sim.time });
    }
    if (sim.stepIndex === 12) sim.events.emit({ type: 'gaze-start', gaze: gazeEvent(0, sim.time, sim.time + 0.5) });
    if (sim.stepIndex === 30) {
      const g = gazeEvent(0, 0.2, 0.5);
      g.endCause = 'elapsed';
      sim.events.emit({ type: 'presence', agent: 1, key: 'sameGender', start: 0.2, end: 0.5000004 });
      // A presence interval of a gaze the recorder never saw start is left out.
      sim.events.emit({ type: 'presence', agent: 1, key: 'cars', start: 0.1, end: 0.5 });
      sim.events.emit({ type: 'gaze-end', gaze: g });
      sim.events.emit({ type: 'blink', blink: { agent: 1, start: 0.46, end: 0.61, cause: 'gaze-shift' } });
      sim.events.emit({ type: 'gaze-start', gaze: gazeEvent(1, 0.5, 3) });
    }
    if (sim.stepIndex === 90) {
      const slot = sim.world.slotOf(2);
      sim.events.emit({ type: 'despawn', uid: 2, slot, time: sim.time });
      sim.world.remove(slot);
    }
    rec.sample();
  }
  sim.events.emit({ type: 'exposure', agent: 1, time: 2, exposureS: { shops: 1.3333333, cars: 0.5 } });
}

describe('TraceRecorder', () => {
  it('records people, gazes, blinks, exposures and tracks at sampleHz, rounded', () => {
    const sim = new FakeSim();
    const rec = new TraceRecorder(sim);
    script(sim, rec);
    const t = rec.toTrace();
    expect(validateTrace(t).ok).toBe(true);
    expect(t.durationS).toBe(2);
    expect(t.people).toEqual([
      { uid: 1, kind: 'person', gender: 'female', subject: true, profile: { personality: 'introvert', glanceStyle: 'long' }, bornS: 0, leftS: null },
      { uid: 2, kind: 'person', gender: 'male', subject: false, profile: null, bornS: 0.1, leftS: 1.5 },
    ]);
    // One ended gaze and one still open at toTrace (kept with endCause null).
    expect(t.gazes.map((g) => [g.id, g.endCause])).toEqual([[0, 'elapsed'], [1, null]]);
    expect(t.gazes[0]!.distanceM).toBe(2.123);
    expect(t.gazes[0]!.bearingDeg).toBe(10.99);
    expect(t.gazes[0]!.choiceP).toBe(0.333333);
    expect(t.gazes[0]!.targetPoint).toEqual([1.235, 2.346, 1.62]);
    expect(t.blinks).toEqual([{ agent: 1, start: 0.46, end: 0.61, cause: 'gaze-shift' }]);
    expect(t.exposures).toEqual([{ agent: 1, time: 2, exposureS: { cars: 0.5, shops: 1.3333 } }]);
    expect(t.presence).toEqual([{ agent: 1, type: 'sameGender', start: 0.2, end: 0.5 }]);
    // 10 Hz over 2 s: the initial sample plus 20.
    const tr = t.tracks.subjects[0]!;
    expect(t.tracks.subjects).toHaveLength(1);
    expect(tr.t).toHaveLength(21);
    expect(tr.t.slice(0, 4)).toEqual([0, 0.1, 0.2, 0.3]);
    expect(tr.x[10]).toBe(1);
    expect(tr.headYaw[5]).toBe(0.4488);
    expect(tr.lid[5]).toBe(0.123);
  });

  it('samples at sampleHz when it does not divide stepHz (7 Hz at 60 Hz: 7 samples per second)', () => {
    const sim = new FakeSim();
    sim.config.trace.sampleHz = 7;
    const rec = new TraceRecorder(sim);
    script(sim, rec);
    expect(rec.toTrace().tracks.subjects[0]!.t).toHaveLength(15);
  });

  it('records no tracks when config.trace.tracks is false', () => {
    const sim = new FakeSim();
    sim.config.trace.tracks = false;
    const rec = new TraceRecorder(sim);
    script(sim, rec);
    const t = rec.toTrace();
    expect(t.tracks.subjects).toEqual([]);
    expect(t.tracks.sampleHz).toBe(0);
  });

  it('gives a subject still present at the end its profile even without tracks (drawn after it was registered)', () => {
    const sim = new FakeSim();
    sim.config.trace.tracks = false;
    const known = sim.gaze.profileOf;
    // The behaviour draws the profile at its first update, after the recorder registered the subject.
    sim.gaze = { profileOf: (uid: number) => (sim.stepIndex > 3 ? known(uid) : null) };
    const rec = new TraceRecorder(sim);
    script(sim, rec);
    const subject = rec.toTrace().people.find((p) => p.subject)!;
    expect(subject.leftS).toBeNull();
    expect(subject.profile).toEqual({ personality: 'introvert', glanceStyle: 'long' });
  });

  it('a recorder attached mid-run (a new segment after a live edit) leaves out gazes that started before it', () => {
    const sim = new FakeSim();
    for (let i = 0; i < 30; i++) sim.step();
    sim.events.emit({ type: 'gaze-start', gaze: gazeEvent(7, sim.time, sim.time + 2) });
    const rec = new TraceRecorder(sim);
    for (let i = 0; i < 30; i++) sim.step();
    const old = gazeEvent(7, 0.5, 1.0);
    old.endCause = 'elapsed';
    sim.events.emit({ type: 'presence', agent: 1, key: 'shops', start: 0.5, end: 1.0 });
    sim.events.emit({ type: 'gaze-end', gaze: old });
    sim.events.emit({ type: 'gaze-start', gaze: gazeEvent(8, sim.time, sim.time + 1) });
    const fresh = gazeEvent(8, 1.0, 1.5);
    fresh.endCause = 'elapsed';
    sim.events.emit({ type: 'presence', agent: 1, key: 'cars', start: 1.0, end: 1.5 });
    sim.events.emit({ type: 'gaze-end', gaze: fresh });
    expect(rec.toTrace().gazes.map((g) => g.id)).toEqual([8]);
    // Presence intervals likewise: only those of gazes it saw start.
    expect(rec.toTrace().presence!.map((x) => x.type)).toEqual(['cars']);
  });

  it('the same script gives the same bytes', () => {
    const a = new FakeSim();
    const ra = new TraceRecorder(a);
    script(a, ra);
    const b = new FakeSim();
    const rb = new TraceRecorder(b);
    script(b, rb);
    expect(serializeTrace(ra.toTrace())).toBe(serializeTrace(rb.toTrace()));
  });

  it('streaming to a sink gives the same trace as recording in memory, in small track chunks', () => {
    const a = new FakeSim();
    const ra = new TraceRecorder(a);
    script(a, ra);
    const lines: string[] = [];
    const b = new FakeSim();
    const rb = new TraceRecorder(b, { sink: (s) => lines.push(s), trackChunkSamples: 4 });
    script(b, rb);
    rb.end();
    const text = lines.join('');
    expect(lines.filter((l) => l.startsWith('{"kind":"track"') || l.includes('"kind":"track"')).length).toBe(6);
    expect(parseTraceNdjson(text)).toEqual(ra.toTrace());
    expect(() => rb.toTrace()).toThrow(/streaming/);
  });
});
