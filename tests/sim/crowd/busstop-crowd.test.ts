import { beforeAll, describe, expect, it } from 'vitest';
import { ZONE_NAMES } from '../../../src/sim/config/config-schema';
import { Posture } from '../../../src/sim/crowd/crowd-agents';
import type { Simulation } from '../../../src/sim/simulation';
import { Kind } from '../../../src/sim/world/entity-kind';
import { Flag } from '../../../src/sim/world/world';
import { closePairs, offSidewalk, people, runStalls, simOf, vehicles, type StallRecord } from './crowd-probe';

/**
 * The bus stop (Study 1) over 200 simulated seconds, seed 5, measured every step (zones every
 * 6th step, 10 Hz). Zones are measured directly from the world (centre-to-centre distance from each
 * subject to every other perceivable entity), independent of the perception code.
 */
const RUN_S = 200;
let sim: Simulation;
const seen = new Map<string, number>();
let steps = 0, stepsWithClosePair = 0, closePairSteps = 0, offRoad = 0, onCrossing = 0, hit = 0;
let laneViolations = 0, carryOutside = 0, maxCarryM = 0;
let busStops = 0, doorsOpenAway = 0, minSubjects = 1e9, maxSubjects = 0, sitting = 0;
let subjectSpawns = 0, subjectDespawns = 0, despawnedReadable = 0;

beforeAll(() => {
  sim = simOf('busstop', { seed: 5 });
  const w = sim.world, scene = sim.ctx.scene, z = sim.config.perception.zones;
  const limits = [z.intimateM, z.personalM, z.socialM, z.publicM, z.rangeM];
  const bus = scene.vehicles.buses!;
  sim.on((e) => {
    if (e.type === 'spawn') subjectSpawns++;
    if (e.type === 'despawn') {
      subjectDespawns++;
      // Emitted before the slot is freed: the subject is still readable.
      if (w.isActive(e.slot) && w.uid[e.slot] === e.uid && w.has(e.slot, Flag.subject)) despawnedReadable++;
    }
  });
  for (let s = 0; s < RUN_S * sim.config.stepHz; s++) {
    sim.step();
    steps++;
    const close = closePairs(w, 0.3);
    closePairSteps += close;
    if (close > 0) stepsWithClosePair++;
    const ps = people(w);
    let subjects = 0;
    for (const i of ps) {
      if (offSidewalk(sim, i)) offRoad++;
      else if (w.posY[i]! < scene.layout.road.yMax && w.posY[i]! > scene.layout.road.yMin) onCrossing++;
      if (w.has(i, Flag.subject)) subjects++;
      if (sim.crowd.posture(i) === Posture.sit) sitting++;
    }
    minSubjects = Math.min(minSubjects, subjects);
    maxSubjects = Math.max(maxSubjects, subjects);
    for (const v of vehicles(w)) {
      const lane = scene.layout.road.lanes[w.lane[v]!]!;
      if (Math.abs(w.posY[v]! - lane.y) > 1e-9 || w.halfWidth[v]! > lane.halfWidthM) laneViolations++;
      // Nobody inside a vehicle's footprint.
      for (const i of ps) {
        if (Math.abs(w.posX[i]! - w.posX[v]!) < w.halfLength[v]! + w.radius[i]! && Math.abs(w.posY[i]! - w.posY[v]!) < w.halfWidth[v]! + w.radius[i]!) hit++;
      }
      if (w.kind[v] === Kind.bus) {
        const open = sim.crowd.doorOpen(v);
        if (open > 0 && !(Math.abs(w.posX[v]! - bus.stopX) < 0.5 && w.velX[v] === 0)) doorsOpenAway++;
        if (open === 1) busStops++;
      }
    }
    // Carried objects stay in their owner's intimate zone.
    for (let i = 0; i < w.count; i++) {
      if (!w.isActive(i) || (w.kind[i] !== Kind.phone && w.kind[i] !== Kind.bag)) continue;
      const o = w.owner[i]!;
      const d = Math.hypot(w.posX[i]! - w.posX[o]!, w.posY[i]! - w.posY[o]!);
      maxCarryM = Math.max(maxCarryM, d);
      if (!w.isActive(o) || d >= z.intimateM) carryOutside++;
    }
    if (s % 6 !== 0) continue;
    for (const i of ps) {
      if (!w.has(i, Flag.subject)) continue;
      for (let j = 0; j < w.count; j++) {
        if (j === i || !w.isActive(j) || w.has(j, Flag.unperceivable)) continue;
        const d = Math.hypot(w.posX[j]! - w.posX[i]!, w.posY[j]! - w.posY[i]!);
        const zi = limits.findIndex((r) => d < r);
        if (zi < 0) continue;
        const key = `${ZONE_NAMES[zi]}.${w.has(j, Flag.person) ? 'person' : 'object'}`;
        seen.set(key, (seen.get(key) ?? 0) + 0.1);
      }
    }
  }
}, 120_000);

describe('bus stop crowd (Study 1)', () => {
  it('has 9 subjects waiting (some seated), and new ones come when some board', () => {
    expect(maxSubjects).toBe(9);
    expect(minSubjects).toBeGreaterThanOrEqual(7);
    expect(sitting).toBeGreaterThan(0);
    expect(subjectDespawns).toBeGreaterThan(0);
    // Spawns include the 9 at time 0 (emitted before anyone listened, so not counted here).
    expect(subjectSpawns).toBeGreaterThanOrEqual(subjectDespawns - 2);
    expect(despawnedReadable).toBe(subjectDespawns);
  });

  it('each of the five proxemic zones sees both persons and objects over the run', () => {
    const missing: string[] = [];
    for (const zn of ZONE_NAMES) for (const t of ['person', 'object']) if (!((seen.get(`${zn}.${t}`) ?? 0) > 0)) missing.push(`${zn}.${t}`);
    expect(missing).toEqual([]);
  });

  it('no two people closer than 0.3 m in more than 0.1% of steps (steps with any such pair / steps)', () => {
    expect(stepsWithClosePair / steps).toBeLessThanOrEqual(0.001);
    expect(closePairSteps / steps).toBeLessThanOrEqual(0.001);
  });

  it('nobody is on the road except on the crossing, which people do use; no one is ever inside a vehicle', () => {
    expect(offRoad).toBe(0);
    expect(onCrossing).toBeGreaterThan(0);
    expect(hit).toBe(0);
  });

  it('cars keep to their lanes; buses stop at the stop and open their doors only there', () => {
    expect(laneViolations).toBe(0);
    expect(busStops).toBeGreaterThan(0);
    expect(doorsOpenAway).toBe(0);
  });

  it('phones and bags stay in their owner\'s intimate zone', () => {
    expect(carryOutside).toBe(0);
    expect(maxCarryM).toBeGreaterThan(0.2);
  });
});

describe('bus stop crowd: nobody gets stuck (seed 2020, 900 s)', () => {
  let r: StallRecord;
  beforeAll(() => {
    r = runStalls(simOf('busstop', { seed: 2020, crowd: { subjects: 9 } }), 900);
  }, 60_000);

  it('people who arrive later sit down on the bench seats (they are reached from the point in front of the bench)', () => {
    // Before seat approaches, nobody sat down after time 0: walkers to a seat stood in front of the bench.
    expect(r.satDown).toBeGreaterThanOrEqual(5);
  });

  it('no walker stands in one place for more than 3 minutes: door crowds board, kerb waits at the crossing end', () => {
    // Before the door reach and yielding cars, walkers stood for up to 846 s at this seed (at a bus
    // door, at the crossing's kerb, in front of the bench). A wait at the kerb for a gap in the slow
    // queue behind a bus may last a couple of minutes.
    expect(r.longestS, r.who).toBeLessThanOrEqual(180);
    expect(r.long.filter((s) => !/@(19|20|21)\./.test(s)), 'stand-stills over 30 s away from the crossing (x 18-22 m)').toEqual([]);
  });
});
