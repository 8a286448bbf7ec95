import { afterEach, describe, expect, it } from 'vitest';
import { IdleGaze, HostInputError, newGazePose, type HostBlink, type HostGaze } from '../../src/lib';
import { configWith, mergeConfig } from '../../src/sim/config/defaults';
import { calibratedPreset } from '../../src/report/calibrated-defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { ENTITY_KINDS, Gender } from '../../src/sim/world/entity-kind';
import { Flag, World, type EntitySpec } from '../../src/sim/world/world';
import type { ObjectKind } from '../../src/lib/host-entities';

/** One change of the sandbox's world, in the order its crowd made it. */
type Op = { op: 'add'; slot: number; uid: number; key: string; spec: EntitySpec } | { op: 'remove'; slot: number };

const realAdd = World.prototype.add;
const realRemove = World.prototype.remove;
afterEach(() => {
  World.prototype.add = realAdd;
  World.prototype.remove = realRemove;
});

/**
 * Records every add and remove of the sandbox's world (the crowd's spawns and despawns), so that
 * a host can make the same calls through the library: the host's data is the sandbox crowd's.
 */
function recordWorldChanges(isSandbox: (w: World) => boolean, ops: Op[]): void {
  World.prototype.add = function (this: World, spec: EntitySpec, time: number): number {
    const slot = realAdd.call(this, spec, time);
    if (isSandbox(this)) ops.push({ op: 'add', slot, uid: this.uid[slot]!, key: this.streamKey[slot]!, spec: { ...spec } });
    return slot;
  };
  World.prototype.remove = function (this: World, slot: number): void {
    if (isSandbox(this) && this.isActive(slot)) ops.push({ op: 'remove', slot });
    realRemove.call(this, slot);
  };
}

/** The host's calls for one recorded add: a person or an object, with the sandbox entity's own id. */
function register(host: IdleGaze, id: string, e: EntitySpec, idOf: (slot: number) => string): void {
  const farSide = ((e.flags ?? 0) & Flag.farSide) !== 0;
  const at = { position: { x: e.x, y: e.y }, velocity: { x: e.vx ?? 0, y: e.vy ?? 0 }, facing: e.yaw ?? 0 };
  if (e.kind === 0) {
    host.addPerson({
      id, ...at, gender: e.gender === Gender.female ? 'female' : e.gender === Gender.male ? 'male' : undefined,
      subject: ((e.flags ?? 0) & Flag.subject) !== 0, height: e.height, eyeHeight: e.lookH, radius: e.radius, farSide,
    });
  } else {
    host.addObject({
      id, kind: ENTITY_KINDS[e.kind] as ObjectKind, ...at,
      length: e.halfLength ? e.halfLength * 2 : undefined, width: e.halfWidth ? e.halfWidth * 2 : undefined,
      radius: e.radius, height: e.height, lookHeight: e.lookH,
      owner: e.owner !== undefined && e.owner >= 0 ? idOf(e.owner) : undefined,
      moving: ((e.flags ?? 0) & Flag.moving) !== 0, farSide, perceivable: ((e.flags ?? 0) & Flag.unperceivable) === 0,
    });
  }
}

/** The realised and intended gaze fields both worlds must hold to the bit after every step. */
const SAME_FIELDS = ['torsoYaw', 'headYaw', 'headPitch', 'eyeYaw', 'eyePitch', 'lid', 'gazeMode', 'gazeTarget', 'gazePointX', 'gazePointY', 'gazePointH', 'gazeStart', 'gazeEnd', 'speedClass', 'uid', 'flags', 'bornAt'] as const;

/**
 * Runs the sandbox's scene and, step by step, a host that registers, moves and removes the same
 * people and objects through the library (no crowd of its own): returns both runs' gazes and blinks.
 */
function runSideBySide(scene: 'busstop' | 'street', seed: number, seconds: number) {
  const ops: Op[] = [];
  let sandboxWorld: World | null = null;
  recordWorldChanges((w) => sandboxWorld === null || w === sandboxWorld, ops);
  const cfg = configWith(mergeConfig(calibratedPreset(), { scene, seed }));
  const sandbox = new Simulation(cfg, getScene(scene));
  sandboxWorld = sandbox.world;
  const sw = sandbox.world;
  const host = new IdleGaze({ situation: getScene(scene).situation, seed, preset: 'calibrated' });
  expect(host.config).toEqual(sandbox.config);
  const hw = host.world;
  // The sandbox's entity ids by slot, as the host registered them (kept in the order of the changes).
  const sandboxIds = new Map<number, string>();
  const idOf = (slot: number) => sandboxIds.get(slot)!;
  const sandboxGazes: HostGaze[] = [];
  const sandboxBlinks: HostBlink[] = [];
  sandbox.on((e) => {
    if (e.type === 'gaze-end') {
      const { agent, targetId, ...rest } = e.gaze;
      sandboxGazes.push({ ...rest, person: idOfUid(agent), target: targetId === null ? null : idOfUid(targetId) });
    } else if (e.type === 'blink') sandboxBlinks.push({ person: idOfUid(e.blink.agent), start: e.blink.start, end: e.blink.end, cause: e.blink.cause });
  });
  const uidKeys = new Map<number, string>();
  const idOfUid = (uid: number) => uidKeys.get(uid)!;
  const hostGazes: HostGaze[] = [];
  const hostBlinks: HostBlink[] = [];
  host.on('gaze-end', (g) => hostGazes.push(g));
  host.on('blink', (b) => hostBlinks.push(b));
  let mismatches = 0;
  const replay = () => {
    for (const o of ops) {
      if (o.op === 'add') {
        uidKeys.set(o.uid, o.key);
        register(host, o.key, o.spec, idOf);
        sandboxIds.set(o.slot, o.key);
      } else host.remove(idOf(o.slot));
    }
    ops.length = 0;
    for (let s = 0; s < sw.count; s++) {
      if (!sw.isActive(s)) continue;
      host.update(sw.streamKey[s]!, {
        position: { x: sw.posX[s]!, y: sw.posY[s]! }, velocity: { x: sw.velX[s]!, y: sw.velY[s]! }, facing: sw.bodyYaw[s]!,
        height: sw.height[s]!, eyeHeight: sw.lookH[s]!, farSide: sw.has(s, Flag.farSide),
      });
    }
  };
  replay();
  const steps = seconds * cfg.stepHz;
  for (let k = 0; k < steps; k++) {
    sandbox.step();
    replay();
    host.step();
    expect(hw.count).toBe(sw.count);
    for (const f of SAME_FIELDS) {
      const a = sw[f], b = hw[f];
      for (let s = 0; s < sw.count; s++) if (sw.isActive(s) && a[s] !== b[s] && !(Number.isNaN(a[s]) && Number.isNaN(b[s]))) mismatches++;
    }
  }
  sandbox.finish();
  host.finish();
  return { sandboxGazes, hostGazes, sandboxBlinks, hostBlinks, mismatches };
}

describe('IdleGaze: the library on a world its host owns', () => {
  it('a host that registers the bus stop\'s people by hand gets the same gazes, blinks and angles as the sandbox for the seed', () => {
    const r = runSideBySide('busstop', 11, 90);
    expect(r.mismatches).toBe(0);
    expect(r.sandboxGazes.length).toBeGreaterThan(100);
    expect(r.hostGazes).toEqual(r.sandboxGazes);
    expect(r.sandboxBlinks.length).toBeGreaterThan(50);
    expect(r.hostBlinks).toEqual(r.sandboxBlinks);
  });

  it('and the street\'s (walking subjects, passers-by, cars)', () => {
    const r = runSideBySide('street', 3, 30);
    expect(r.mismatches).toBe(0);
    expect(r.sandboxGazes.length).toBeGreaterThan(100);
    expect(r.hostGazes).toEqual(r.sandboxGazes);
    expect(r.hostBlinks).toEqual(r.sandboxBlinks);
  });
});

describe('IdleGaze API', () => {
  /** A small street of the host's own: two walkers toward each other, a shop window, a car, a lamp. */
  function smallStreet(): IdleGaze {
    const g = new IdleGaze({ situation: 'walking', seed: 4 });
    g.addObject({ id: 'shop', kind: 'shop', position: { x: 0, y: 3 }, length: 6, width: 0.5, height: 3 });
    g.addObject({ id: 'lamp', kind: 'lamp', position: { x: 4, y: 1 }, height: 4, radius: 0.1 });
    g.addObject({ id: 'car', kind: 'car', position: { x: -20, y: -3 }, velocity: { x: 8, y: 0 }, length: 4.2, width: 1.8, height: 1.5 });
    g.addPerson({ id: 'ann', gender: 'female', position: { x: -10, y: 1.5 }, velocity: { x: 1.3, y: 0 }, facing: 0 });
    g.addPerson({ id: 'bob', gender: 'male', position: { x: 10, y: 1 }, velocity: { x: -1.3, y: 0 }, facing: Math.PI });
    g.addObject({ id: 'ann-phone', kind: 'phone', owner: 'ann', height: 1.15, lookHeight: 1.1, radius: 0.08 });
    return g;
  }

  /** The host's own motion: everyone moves by its velocity. */
  function move(g: IdleGaze, t: number): void {
    g.update('ann', { position: { x: -10 + 1.3 * t, y: 1.5 } });
    g.update('bob', { position: { x: 10 - 1.3 * t, y: 1 } });
    g.update('car', { position: { x: -20 + 8 * t, y: -3 } });
  }

  it('drives a world with no sandbox code: gazes at the host\'s entities by their ids, angles within the ranges, blinks', () => {
    const g = smallStreet();
    const starts: HostGaze[] = [];
    const blinks: HostBlink[] = [];
    g.on('gaze-start', (e) => starts.push(e));
    g.on('blink', (e) => blinks.push(e));
    const pose = newGazePose();
    let maxEyeYaw = 0, minLid = 1, maxLid = 0, maxHeadPitch = -1;
    const targets = new Set<string>();
    for (let i = 0; i < 15 * 60; i++) {
      move(g, i / 60);
      g.step();
      for (const id of ['ann', 'bob']) {
        g.pose(id, pose);
        maxEyeYaw = Math.max(maxEyeYaw, Math.abs(pose.eyeYaw));
        maxHeadPitch = Math.max(maxHeadPitch, pose.headPitch);
        minLid = Math.min(minLid, pose.lid);
        maxLid = Math.max(maxLid, pose.lid);
        if (pose.target) targets.add(pose.target);
      }
    }
    expect(new Set(starts.map((s) => s.person))).toEqual(new Set(['ann', 'bob']));
    // Each looked at something of the host's world, named by the host's ids.
    for (const s of starts) if (s.target !== null) expect(['shop', 'lamp', 'car', 'ann', 'bob', 'ann-phone']).toContain(s.target);
    expect(targets.size).toBeGreaterThanOrEqual(2);
    // The street's gazes last 0.1-2.5 s: 15 s give each walker several.
    expect(starts.length).toBeGreaterThan(10);
    expect(maxEyeYaw).toBeLessThanOrEqual((35 * Math.PI) / 180 + 1e-9);
    expect(maxHeadPitch).toBeLessThanOrEqual(1e-9); // idle gaze never looks up
    expect(blinks.length).toBeGreaterThan(0);
    expect(blinks.every((b) => b.person === 'ann' || b.person === 'bob')).toBe(true);
    expect(minLid).toBe(0);
    expect(maxLid).toBeGreaterThan(0.9);
    // The phone without a position followed its owner (in her intimate zone).
    const w = g.world, phone = g.world.streamKey.indexOf('ann-phone'), ann = g.world.streamKey.indexOf('ann');
    expect(Math.hypot(w.posX[phone]! - w.posX[ann]!, w.posY[phone]! - w.posY[ann]!)).toBeLessThan(0.45);
  });

  it('the same calls give the same gazes; advance runs whole steps of a frame', () => {
    const run = () => {
      const g = smallStreet();
      const out: string[] = [];
      g.on('gaze-end', (e) => out.push(`${e.person}>${e.target ?? e.direction}@${e.start.toFixed(4)}-${e.end.toFixed(4)}`));
      let t = 0;
      for (let f = 0; f < 600; f++) {
        move(g, g.time);
        t += g.advance(1 / 50);
      }
      g.finish();
      return { out, t, time: g.time };
    };
    const a = run(), b = run();
    expect(a.out).toEqual(b.out);
    expect(a.out.length).toBeGreaterThan(10);
    // 600 frames of 20 ms = 12 s: 720 steps at 60 Hz.
    expect(a.t).toBe(720);
    expect(a.time).toBeCloseTo(12, 9);
  });

  it('removes a person with its own objects; events name entities that left', () => {
    const g = smallStreet();
    const ends: HostGaze[] = [];
    g.on('gaze-end', (e) => ends.push(e));
    for (let i = 0; i < 120; i++) { move(g, i / 60); g.step(); }
    g.remove('ann');
    expect(g.has('ann')).toBe(false);
    expect(g.has('ann-phone')).toBe(false);
    g.step();
    const last = ends.filter((e) => e.person === 'ann').at(-1)!;
    expect(last.endCause).toBe('subject-left');
    expect(() => g.pose('ann')).toThrow(/pose\("ann"\): id = "ann" is not registered/);
  });

  it('bad input names the field, the value and what was expected, and adds nothing', () => {
    const g = smallStreet();
    const before = g.world.liveCount();
    expect(() => g.addPerson({ id: 'x', position: { x: Number.NaN, y: 0 } })).toThrow(HostInputError);
    expect(() => g.addPerson({ id: 'x', position: { x: Number.NaN, y: 0 } })).toThrow('addPerson("x"): position.x = NaN; expected a finite number (metres)');
    expect(() => g.addPerson({ id: 'ann', position: { x: 0, y: 0 } })).toThrow('id = "ann" is already registered');
    expect(() => g.addObject({ id: 'y', kind: 'tree' as never, position: { x: 0, y: 0 } })).toThrow(/kind = "tree"; expected one of shop, lamp/);
    expect(() => g.addObject({ id: 'y', kind: 'bag', owner: 'nobody' })).toThrow(/owner = .*"nobody" is not registered/);
    expect(() => g.addObject({ id: 'y', kind: 'bin' })).toThrow(/position = undefined; expected \{ x, y \}/);
    expect(() => g.update('bob', { facing: Infinity })).toThrow('update("bob"): facing = Infinity; expected a finite number (radians)');
    expect(() => new IdleGaze({ situation: 'queue' as never })).toThrow(/situation = "queue"; expected "waiting" or "walking"/);
    expect(() => new IdleGaze({ situation: 'waiting', seed: -1 })).toThrow(/seed/);
    expect(g.world.liveCount()).toBe(before);
  });

  it('presets and live configuration as in the sandbox', () => {
    const none = new IdleGaze({ situation: 'waiting', preset: 'none' });
    expect(none.config.behaviour).toBe('none');
    const g = smallStreet();
    expect(g.config.behaviour).toBe('model');
    expect(g.setConfig({ memory: { spanS: 3 } })).toEqual([]);
    expect(g.config.memory.spanS).toBe(3);
    expect(g.setConfig({ seed: 99 })).toEqual(['seed']);
  });
});
