import { describe, expect, it } from 'vitest';
import type { SimEvent } from '../../src/sim/events/gaze-event';
import { RngStreams } from '../../src/sim/random/rng-streams';
import { Flag } from '../../src/sim/world/world';
import { addObject, addPerson, harness } from './behaviour/gaze-test-world';

/**
 * A 60 s street with a hand-driven crowd (the test's own seeded spawner, independent of the
 * crowd system): subjects and pedestrians enter at both ends, walk through and leave; a car passes.
 * Returns every event the gaze behaviour emitted.
 */
function runStreet(seed: number, opts: { situation?: 'walking' | 'waiting' } = {}): SimEvent[] {
  const h = harness(opts.situation ?? 'walking', { seed, crowd: { ambientGaze: 'model' } });
  const w = h.ctx.world;
  const spawn = new RngStreams(seed).stream('test:spawner');
  for (let i = 0; i < 8; i++) addObject(w, 'shop', i * 5, 3);
  for (let i = 0; i < 5; i++) addObject(w, 'lamp', i * 8, -1.5);
  h.run(60, (hh) => {
    const t = hh.ctx.time;
    if (spawn.next() < 0.02) {
      const east = spawn.next() < 0.5;
      const subject = spawn.next() < 0.3;
      addPerson(w, east ? 40 : -5, -1 + 2 * spawn.next(), { subject, vx: east ? -1.3 : 1.3, yaw: east ? Math.PI : 0, gender: spawn.next() < 0.5 ? 'male' : 'female' }, t);
    }
    if (spawn.next() < 0.005) addObject(w, 'car', 60, -4, { vx: -9 }, t);
    for (let i = 0; i < w.count; i++) {
      if (w.isActive(i) && w.has(i, Flag.moving) && (w.posX[i]! < -10 || w.posX[i]! > 65)) w.remove(i);
    }
  });
  h.finish();
  return h.events;
}

describe('determinism', () => {
  it('two runs with the same seed give identical event lists', () => {
    const a = runStreet(11);
    const b = runStreet(11);
    expect(a.filter((e) => e.type === 'gaze-start').length).toBeGreaterThan(30);
    expect(b).toEqual(a);
  });
  it('the waiting behaviour is deterministic too', () => {
    expect(runStreet(5, { situation: 'waiting' })).toEqual(runStreet(5, { situation: 'waiting' }));
  });
  it('a different seed gives a different event list', () => {
    expect(runStreet(12)).not.toEqual(runStreet(11));
  });
  it('adding an agent far away does not change the others\' draws (independent streams per agent)', () => {
    // Everyone is created at t = 0; the extra subject comes last, so no other uid (stream name) changes.
    // Stratified decision sampling (walking.sampling) shares one run-level stream over the subjects by
    // design, so this property is that of independent sampling.
    const scene = (extra: boolean): SimEvent[] => {
      const h = harness('walking', { seed: 21, walking: { sampling: 'independent' } });
      const w = h.ctx.world;
      for (let i = 0; i < 8; i++) addObject(w, 'shop', i * 5, 3);
      for (let i = 0; i < 3; i++) addPerson(w, i * 3, 0, { subject: true, vx: 1.3 });
      for (let i = 0; i < 10; i++) addPerson(w, 10 + i * 4, -1, { vx: -1.2, yaw: Math.PI, gender: i % 2 ? 'male' : 'female' });
      if (extra) addPerson(w, 5000, 5000, { subject: true });
      h.run(30);
      h.finish();
      return h.events;
    };
    const base = scene(false);
    const more = scene(true);
    const farUid = 22;
    const others = more.filter((e) => !('gaze' in e && e.gaze.agent === farUid) && !(e.type === 'exposure' && e.agent === farUid));
    expect(others.length).toBeLessThan(more.length);
    // Gaze ids are sequential over all subjects, so compare without them.
    const noId = (ev: SimEvent[]) => ev.map((e) => ('gaze' in e ? { ...e, gaze: { ...e.gaze, id: 0 } } : e));
    expect(noId(others)).toEqual(noId(base));
  });
});
