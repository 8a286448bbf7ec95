import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import type { GazeEvent, SimEvent } from '../../../src/sim/events/gaze-event';
import { GazeMode } from '../../../src/sim/world/world';
import { addObject, addPerson, gazeEvents, harness, type GazeHarness } from './gaze-test-world';
import { IdleGazeSystem } from '../../../src/sim/behaviour/idle-gaze-system';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { runAndRecord } from '../../../src/trace/run-and-record';
import { serializeTrace } from '../../../src/trace/trace-io';

/** A street: a walking subject (female) heading +x, shops along its left, people and a car coming toward it. */
function street(patch: unknown = {}, sceneExtra: Record<string, unknown> = {}): { h: GazeHarness; s: number } {
  const h = harness('walking', patch, sceneExtra);
  const w = h.ctx.world;
  const s = addPerson(w, 0, 0, { subject: true, vx: 1.3, gender: 'female' });
  for (let i = 0; i < 10; i++) addObject(w, 'shop', i * 4, 3);
  for (let i = 0; i < 6; i++) addObject(w, 'lamp', 2 + i * 6, -1.5);
  for (let i = 0; i < 6; i++) addPerson(w, 6 + i * 5, i % 2 === 0 ? 1 : -0.8, { vx: -1.2, yaw: Math.PI, gender: i % 2 === 0 ? 'male' : 'female' });
  addObject(w, 'car', 40, -4, { vx: -8 });
  return { h, s };
}
/**
 * Runs `fn` with IdleGazeSystem's tick skip on (counted) or off (every tick perceives), and
 * returns how many ticks skipped their perception.
 */
function withTickSkip(skip: boolean, fn: () => void): number {
  const proto = IdleGazeSystem.prototype as unknown as { perceptionUnread: (...a: unknown[]) => boolean };
  const unread = proto.perceptionUnread;
  let skipped = 0;
  proto.perceptionUnread = skip
    ? function (this: unknown, ...a: unknown[]) {
      const r = unread.apply(this, a);
      if (r) skipped++;
      return r;
    }
    : () => false;
  try {
    fn();
  } finally {
    proto.perceptionUnread = unread;
  }
  return skipped;
}
const ends = (ev: SimEvent[]) => gazeEvents(ev).filter((e) => e.type === 'gaze-end').map((e) => e.gaze);
const starts = (ev: SimEvent[]) => gazeEvents(ev).filter((e) => e.type === 'gaze-start').map((e) => e.gaze);

describe('IdleGazeSystem: the paper\'s idle-gaze behaviour for every subject', () => {
  it('hands listeners copies: a kept gaze event (and an inspection) is not changed by the gazes after it', () => {
    const { h, s } = street({ seed: 4 });
    h.run(1);
    const inspected = h.gaze.inspect(h.ctx, s)!.gaze!;
    const inspectedJson = JSON.stringify(inspected);
    const kept: { gaze: GazeEvent; json: string }[] = [];
    h.ctx.events.on((e) => { if (e.type === 'gaze-start' || e.type === 'gaze-end') kept.push({ gaze: e.gaze, json: JSON.stringify(e.gaze) }); });
    h.run(30);
    h.finish();
    expect(kept.length).toBeGreaterThan(40);
    for (const k of kept) expect(JSON.stringify(k.gaze)).toBe(k.json);
    expect(new Set(kept.map((k) => k.gaze)).size).toBe(kept.length);
    expect(JSON.stringify(inspected)).toBe(inspectedJson);
  });

  it('every gaze-start has one gaze-end with the same id, fields filled, in time order, back to back at most', () => {
    const { h } = street({ seed: 3, profiles: { personality: { extrovert: { personLookScale: 1 }, introvert: { personLookScale: 1 } } } });
    h.run(25);
    h.finish();
    const st = starts(h.events);
    const en = ends(h.events);
    expect(st.length).toBeGreaterThan(10);
    expect(en.map((g) => g.id)).toEqual(st.map((g) => g.id));
    const table = configWith({}).walking.table;
    for (let i = 0; i < en.length; i++) {
      const g = en[i]!;
      expect(g.situation).toBe('walking');
      expect(g.end).toBeGreaterThanOrEqual(g.start);
      expect(g.endCause).not.toBeNull();
      if (i > 0) expect(g.start).toBeGreaterThanOrEqual(en[i - 1]!.end);
      expect(g.targetPoint).toHaveLength(3);
      if (g.direction === 'entity') {
        expect(g.targetId).not.toBeNull();
        expect(g.targetKind).not.toBeNull();
        expect(g.zone).not.toBeNull();
        expect([1, 2, 3]).toContain(g.area);
        expect(g.distanceM).toBeGreaterThanOrEqual(0);
        expect(typeof g.bearingDeg).toBe('number');
        if (g.reason === 'choice') {
          expect(g.choiceP).toBeGreaterThan(0);
          expect(g.choiceP).toBeLessThanOrEqual(1);
          expect(g.lookP).toBe(table[g.targetType as keyof typeof table].look);
        }
        const row = table[g.targetType as keyof typeof table];
        expect(g.plannedS).toBeGreaterThanOrEqual(row.minS);
        expect(g.plannedS).toBeLessThanOrEqual(row.maxS);
        if (g.endCause === 'elapsed') expect(g.end - g.start).toBeCloseTo(g.plannedS, 9);
      } else {
        expect(g.targetId).toBeNull();
        expect(g.reason).toBe('fallback');
        expect(g.targetType).toBe(g.direction);
      }
    }
    const types = new Set(en.map((g) => g.targetType));
    expect(types.has('shops')).toBe(true);
    expect(types.has('ground')).toBe(true);
  });

  it('bearing is from the body facing in degrees, positive to the left; distance in metres', () => {
    const h = harness('waiting', { waiting: { table: { social: { object: { look: 1 } } } } });
    const w = h.ctx.world;
    addPerson(w, 0, 0, { subject: true, yaw: Math.PI / 2 }); // facing +y
    addObject(w, 'lamp', -2, 2); // 45 degrees to its left
    h.run(1.1);
    const g = starts(h.events)[0]!;
    expect(g.targetType).toBe('social.object');
    expect(g.bearingDeg).toBeCloseTo(45, 6);
    expect(g.distanceM).toBeCloseTo(Math.SQRT2 * 2, 12);
    expect(g.choiceP).toBe(1);
    expect(g.farSide).toBe(false);
  });

  it('behaviour ticks run at the situation\'s update frequency, staggered per agent (waiting 1 Hz, walking 4 Hz)', () => {
    for (const [situation, hz] of [['waiting', 1], ['walking', 4]] as const) {
      const h = harness(situation, { seed: 9 });
      const w = h.ctx.world;
      const a = addPerson(w, 0, 0, { subject: true });
      const b = addPerson(w, 50, 0, { subject: true });
      const ticks = new Map<number, number[]>([[a, []], [b, []]]);
      h.run(8, (hh) => {
        for (const s of [a, b]) {
          const t = hh.gaze.inspect(hh.ctx, s)?.nextTickS;
          const list = ticks.get(s)!;
          if (t !== undefined && list[list.length - 1] !== t) list.push(t);
        }
      });
      for (const s of [a, b]) {
        const list = ticks.get(s)!;
        expect(list.length).toBeGreaterThanOrEqual(8 * hz - 1);
        for (let i = 1; i < list.length; i++) expect(list[i]! - list[i - 1]!).toBeCloseTo(1 / hz, 9);
      }
      const phase = (s: number) => ticks.get(s)![0]! % (1 / hz);
      expect(phase(a)).not.toBeCloseTo(phase(b), 3);
      // The first gaze starts at the agent's first tick, within one interval of the start.
      const first = starts(h.events).find((g) => g.agent === w.uid[a])!;
      expect(first.start).toBeLessThanOrEqual(1 / hz + 1 / 60);
    }
  });

  it('no gaps: each gaze starts within one step of the previous one\'s end', () => {
    const { h, s } = street({ seed: 12 });
    h.run(30);
    const mine = ends(h.events).filter((g) => g.agent === h.ctx.world.uid[s]);
    expect(mine.length).toBeGreaterThan(10);
    for (let i = 1; i < mine.length; i++) {
      expect(mine[i]!.start - mine[i - 1]!.end).toBeGreaterThanOrEqual(0);
      expect(mine[i]!.start - mine[i - 1]!.end).toBeLessThanOrEqual(1 / 60 + 1e-9);
    }
  });

  it('perception is updated at the behaviour frequency only: a gaze that ends between ticks is followed from the last tick\'s perception, without a new query', () => {
    const { h, s } = street({ seed: 12 });
    const w = h.ctx.world;
    const index = h.ctx.index;
    const query = index.query.bind(index);
    let queries = 0;
    index.query = (...args) => {
      queries++;
      query(...args);
    };
    // Ticks whose perception nothing reads skip their query (see the next test): count them.
    const skipped = withTickSkip(true, () => h.run(20));
    const mine = starts(h.events).filter((g) => g.agent === w.uid[s]);
    // One query per tick that perceives (4 Hz for 20 s, the first within the first interval), none
    // at gaze ends, though many gazes started between ticks.
    expect(queries + skipped).toBeGreaterThanOrEqual(79);
    expect(queries + skipped).toBeLessThanOrEqual(80);
    expect(queries).toBeGreaterThan(40);
    const between = mine.filter((g) => Math.abs(g.start * 4 - Math.round(g.start * 4)) > 1e-6 && g.reason === 'choice');
    expect(between.length).toBeGreaterThan(10);
  });

  it('a tick whose perception nothing would read skips it, and the run is the same to the byte as with every tick perceiving', () => {
    const run = (scene: string, seed: number, patch: Record<string, unknown>, skip: boolean) => {
      let trace = '';
      const skipped = withTickSkip(skip, () => {
        const cfg = configWith({ ...patch, seed, scene, crowd: { subjects: scene === 'street' ? 16 : 9 } });
        trace = serializeTrace(runAndRecord(new Simulation(cfg, getScene(scene)), 60));
      });
      return { trace, skipped };
    };
    // Watchfulness on (the default: ticks before the gaze's type minimum skip) and off (every tick
    // of a gaze that outlasts the next tick skips).
    for (const [scene, seed, patch] of [
      ['street', 5, {}],
      ['busstop', 6, {}],
      ['street', 7, { watchfulness: { enabled: false } }],
      ['busstop', 8, { watchfulness: { enabled: false } }],
    ] as const) {
      const a = run(scene, seed, patch, true);
      const b = run(scene, seed, patch, false);
      expect(a.skipped, `${scene} ${seed}`).toBeGreaterThan(20);
      expect(b.skipped).toBe(0);
      expect(a.trace === b.trace, `${scene} seed ${seed}: traces differ`).toBe(true);
    }
  });

  it('a gaze decided between ticks never picks an entity that left since the last tick', () => {
    const { h, s } = street({ seed: 4 });
    const w = h.ctx.world;
    // More subjects walking along, so that many gazes are decided between ticks.
    const subjects = [s];
    for (let i = 1; i < 8; i++) subjects.push(addPerson(w, -i * 0.8, (i % 3) - 1, { subject: true, vx: 1.3, gender: i % 2 === 0 ? 'male' : 'female' }));
    let picked = 0;
    h.ctx.events.on((e) => {
      if (e.type !== 'gaze-start' || e.gaze.targetId === null) return;
      picked++;
      expect(w.slotOf(e.gaze.targetId)).toBeGreaterThanOrEqual(0);
    });
    // People leave and come back (new uids) in turns of a few steps, so that many decisions
    // between ticks fall while the people perceived at the last tick are gone.
    let gone: [number, number][] = [];
    let step = 0;
    h.run(30, (hh) => {
      const ww = hh.ctx.world;
      if (step++ % 7 !== 0) return;
      if (gone.length > 0) {
        for (const [x, y] of gone) addPerson(ww, x, y, { vx: -1.2, yaw: Math.PI });
        gone = [];
        return;
      }
      for (let i = 0; i < ww.count; i++) {
        if (subjects.includes(i) || !ww.isActive(i) || ww.kind[i] !== 0) continue;
        gone.push([ww.posX[i]!, ww.posY[i]!]);
        ww.remove(i);
      }
    });
    expect(picked).toBeGreaterThan(100);
  });

  it('a gaze whose target despawns stays on its last known point until its planned end (elapsed)', () => {
    const h = harness('waiting', { waiting: { table: { social: { object: { look: 1, minS: 30, maxS: 30, avgS: 30 } } } } });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    const lamp = addObject(w, 'lamp', 2, 0);
    h.run(2);
    expect(w.gazeMode[s]).toBe(GazeMode.entity);
    const start = h.events.find((x) => x.type === 'gaze-start');
    if (start?.type !== 'gaze-start') throw new Error('no gaze-start');
    w.remove(lamp);
    h.step();
    expect(ends(h.events)).toHaveLength(0);
    expect(w.gazeTarget[s]).toBe(-1);
    expect(w.gazeMode[s]).toBe(GazeMode.entity);
    expect([w.gazePointX[s], w.gazePointY[s]]).toEqual([2, 0]);
    // A new entity in the reused slot is not tracked.
    const other = addObject(w, 'bin', -1, 5);
    h.run(1);
    expect(w.gazeTarget[s]).not.toBe(other);
    expect([w.gazePointX[s], w.gazePointY[s]]).toEqual([2, 0]);
    h.run(30);
    const e = ends(h.events);
    expect(e[0]!.endCause).toBe('elapsed');
    expect(e[0]!.end - e[0]!.start).toBeCloseTo(30, 9);
    expect(e[0]!.id).toBe(start.gaze.id);
  });

  it('a gaze whose target leaves the perception range keeps tracking it until its planned end', () => {
    const h = harness('waiting', { waiting: { table: { extra: { person: { look: 1, minS: 5, maxS: 5, avgS: 5 } } } }, watchfulness: { enabled: false } });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    const p = addPerson(w, 20, 0, { vx: 3 }); // walks out of the 25 m range after about 1.7 s
    h.run(3);
    expect(w.gazeTarget[s]).toBe(p);
    expect(w.gazePointX[s]).toBeCloseTo(w.posX[p]!, 9);
    expect(w.posX[p]!).toBeGreaterThan(25);
    h.run(4);
    const e = ends(h.events);
    expect(e[0]!.endCause).toBe('elapsed');
    expect(e[0]!.end - e[0]!.start).toBeCloseTo(5, 9);
  });

  it('a subject that despawns ends its gaze (subject-left) and reports its exposure', () => {
    const h = harness('waiting', { seed: 4 });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    addObject(w, 'lamp', 2, 0);
    h.run(3);
    w.remove(s);
    h.step();
    const e = ends(h.events);
    expect(e[e.length - 1]!.endCause).toBe('subject-left');
    const exp = h.events.filter((x) => x.type === 'exposure');
    expect(exp).toHaveLength(1);
    h.finish();
    expect(h.events.filter((x) => x.type === 'exposure')).toHaveLength(1);
  });

  it('exposure: per decision-table type, the seconds of the gazes that followed picking a target of that type (looked or declined)', () => {
    // One lamp (social.object) looked at for exactly 2 s; remembered for 10 s afterwards, so the
    // next decisions find no target and fall back (no exposure). A person behind in the blind cone is never picked.
    const h = harness('waiting', { seed: 6, waiting: { table: { social: { object: { look: 1, minS: 2, maxS: 2, avgS: 2 } } } }, watchfulness: { enabled: false } });
    const w = h.ctx.world;
    addPerson(w, 0, 0, { subject: true });
    addObject(w, 'lamp', 2, 0);
    addPerson(w, -3, 0);
    h.run(10);
    h.finish();
    const e = h.events.find((x) => x.type === 'exposure');
    if (e?.type !== 'exposure') throw new Error('no exposure event');
    const lampGazes = ends(h.events).filter((g) => g.direction === 'entity');
    expect(lampGazes).toHaveLength(1);
    expect(e.exposureS['social.object']).toBeCloseTo(2, 9);
    expect(e.exposureS['social.person']).toBe(0);
    expect(Object.keys(e.exposureS)).toHaveLength(10);
    const run = ends(h.events);
    expect(run[run.length - 1]!.endCause).toBe('run-end');
  });

  it('exposure of a declined type is the aversion time: look 0 gives exposure = all gaze time, share 0', () => {
    const h = harness('waiting', { seed: 6, waiting: { table: { social: { object: { look: 0 } } } }, watchfulness: { enabled: false } });
    const w = h.ctx.world;
    addPerson(w, 0, 0, { subject: true });
    addObject(w, 'lamp', 2, 0);
    h.run(20);
    h.finish();
    const e = h.events.find((x) => x.type === 'exposure');
    if (e?.type !== 'exposure') throw new Error('no exposure event');
    const gazes = ends(h.events);
    expect(gazes.every((g) => g.direction !== 'entity')).toBe(true);
    const total = gazes.reduce((a, g) => a + (g.end - g.start), 0);
    expect(total).toBeGreaterThan(15);
    expect(e.exposureS['social.object']).toBeCloseTo(total, 9);
  });

  it('the gaze point is refreshed every step: a moving target is tracked at its look height', () => {
    const h = harness('waiting', { waiting: { table: { social: { person: { look: 1, minS: 10, maxS: 10, avgS: 10 } } } }, watchfulness: { enabled: false } });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    const p = addPerson(w, 3, -1, { vx: 0, vy: 0.5 });
    h.run(1.5);
    expect(w.gazeTarget[s]).toBe(p);
    for (let k = 0; k < 10; k++) {
      h.step();
      expect(w.gazePointX[s]).toBe(w.posX[p]);
      expect(w.gazePointY[s]).toBe(w.posY[p]);
      expect(w.gazePointH[s]).toBe(w.lookH[p]);
    }
  });

  it('the other-side gaze points at the scene\'s farSideY when it has one', () => {
    const { h, s } = street({ seed: 1, watchfulness: { enabled: false }, walking: { fallback: { weights: { ground: 0, ahead: 0, left: 0, right: 0, otherSide: 1 }, groundOnDecline: 0 }, table: { sameGender: { look: 0 }, oppositeGender: { look: 0 }, shops: { look: 0 }, cars: { look: 0 }, other: { look: 0 } } } }, { farSideY: -9 });
    h.run(3);
    const g = starts(h.events);
    expect(g.length).toBeGreaterThan(0);
    for (const x of g) {
      expect(x.direction).toBe('otherSide');
      expect(x.farSide).toBe(true);
      expect(x.targetPoint[1]).toBe(-9);
    }
    expect(h.ctx.world.gazePointY[s]).toBe(-9);
  });

  it('behaviour none: no gaze at all (mode none, no gaze events), exposure still reported', () => {
    const { h, s } = street({ behaviour: 'none' });
    h.run(10);
    h.finish();
    expect(gazeEvents(h.events)).toEqual([]);
    expect(h.ctx.world.gazeMode[s]).toBe(GazeMode.none);
    expect(h.events.filter((e) => e.type === 'exposure')).toHaveLength(1);
  });

  it('behaviour random: random entities or random directions (up included), uniform 0.1-3 s', () => {
    const { h } = street({ behaviour: 'random', seed: 2 });
    const eyeH = h.ctx.world.lookH[0]!;
    h.run(120);
    const g = ends(h.events);
    expect(g.some((x) => x.direction === 'random' && x.targetPoint[2] > eyeH)).toBe(true);
    expect(g.some((x) => x.direction === 'entity')).toBe(true);
    for (const x of g) {
      expect(x.plannedS).toBeGreaterThanOrEqual(0.1);
      expect(x.plannedS).toBeLessThanOrEqual(3);
    }
  });

  it('ambient gaze model: other people run the model too, without events', () => {
    const h = harness('walking', { crowd: { ambientGaze: 'model' } });
    const w = h.ctx.world;
    const other = addPerson(w, 0, 0, { vx: 1 });
    addObject(w, 'shop', 3, 2);
    h.run(5);
    expect(gazeEvents(h.events)).toEqual([]);
    expect(w.gazeMode[other]).not.toBe(GazeMode.none);
    expect(h.gaze.inspect(h.ctx, other)!.role).toBe('ambient');
    const off = harness('walking', {});
    const o2 = addPerson(off.ctx.world, 0, 0, { vx: 1 });
    off.run(5);
    expect(off.ctx.world.gazeMode[o2]).toBe(GazeMode.none);
  });

  it('a live switch to behaviour none ends open gazes (run-end) and stops gazing', () => {
    const { h, s } = street({ seed: 5 });
    h.run(5);
    h.ctx.config = configWith({ seed: 5, behaviour: 'none' });
    h.gaze.onConfig(h.ctx);
    const st = starts(h.events).length;
    const en = ends(h.events);
    expect(en).toHaveLength(st);
    expect(en[en.length - 1]!.endCause).toBe('run-end');
    h.run(3);
    expect(starts(h.events)).toHaveLength(st);
    expect(h.ctx.world.gazeMode[s]).toBe(GazeMode.none);
  });

  it('inspect() reports profile, gaze, potential targets, memory and decisions without consuming a draw', () => {
    const a = street({ seed: 8 });
    const b = street({ seed: 8 });
    let last: ReturnType<typeof b.h.gaze.inspect> = null;
    a.h.run(15);
    b.h.run(15, (hh) => {
      last = hh.gaze.inspect(hh.ctx, b.s);
    });
    expect(b.h.events).toEqual(a.h.events);
    const r = b.h.gaze.inspect(b.h.ctx, b.s)!;
    expect(last).not.toBeNull();
    expect(r.role).toBe('subject');
    expect(['extrovert', 'introvert']).toContain(r.profile.personality);
    expect(r.targets.length).toBeGreaterThan(0);
    const pot = r.targets.filter((t) => t.potential && !t.remembered);
    const sum = pot.reduce((acc, t) => acc + t.choiceP, 0);
    if (pot.length > 0) expect(sum).toBeCloseTo(1, 9);
    expect(r.decisions.length).toBeGreaterThan(0);
    expect(r.decisions.length).toBeLessThanOrEqual(10);
    expect(r.memory.every((m) => m.until > b.h.ctx.time)).toBe(true);
    if (r.gaze) expect(r.remainingS).toBeCloseTo(Math.max(0, r.gaze.end - b.h.ctx.time), 12);
    expect(b.h.gaze.inspect(b.h.ctx, 999)).toBeNull();
  });

  it('slots reused by a new subject start fresh (new uid, new profile stream)', () => {
    const h = harness('waiting', { seed: 3 });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    addObject(w, 'lamp', 2, 0);
    h.run(3);
    w.remove(s);
    const s2 = addPerson(w, 0, 0, { subject: true }, h.ctx.time);
    expect(s2).toBe(s);
    h.run(3);
    const r = h.gaze.inspect(h.ctx, s2)!;
    expect(r.uid).toBe(w.uid[s2]);
    expect(r.decisions.every((d) => d.time > 3)).toBe(true);
    const g = gazeEvents(h.events).map((e) => e.gaze as GazeEvent);
    expect(g.some((x) => x.agent === w.uid[s2])).toBe(true);
  });
});
