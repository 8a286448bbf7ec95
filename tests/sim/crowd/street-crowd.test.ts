import { beforeAll, describe, expect, it } from 'vitest';
import { Gender, Kind } from '../../../src/sim/world/entity-kind';
import { Flag } from '../../../src/sim/world/world';
import type { Simulation } from '../../../src/sim/simulation';
import { binomialBound, closePairs, offSidewalk, people, runStalls, simOf, vehicles } from './crowd-probe';

/**
 * The shopping street (Study 2) over 180 simulated seconds, seed 11: one run, measured every step,
 * the specification checks below read its record.
 */
const RUN_S = 180;
interface Record {
  steps: number;
  stepsWithClosePair: number;
  closePairSteps: number;
  offRoadViolations: number;
  laneViolations: string[];
  carOverlaps: number;
  walks: { t: number; v: number }[];
  peds: Map<number, { gender: number; dir: number; far: boolean }>;
  subjectGenders: number[];
  maxSubjects: number;
  minSubjects: number;
  stepsAtFull: number;
  maxPeople: number;
}
let rec: Record;
let sim: Simulation;

beforeAll(() => {
  sim = simOf('street', { seed: 11 });
  const w = sim.world, scene = sim.ctx.scene;
  const L = sim.crowd.layout;
  rec = { steps: 0, stepsWithClosePair: 0, closePairSteps: 0, offRoadViolations: 0, laneViolations: [], carOverlaps: 0, walks: [], peds: new Map(), subjectGenders: [], maxSubjects: 0, minSubjects: 1e9, stepsAtFull: 0, maxPeople: 0 };
  const born = new Map<number, { t: number; v: number }>();
  sim.on((e) => {
    if (e.type === 'spawn') { born.set(e.uid, { t: e.time, v: w.prefSpeed[e.slot]! }); rec.subjectGenders.push(w.gender[e.slot]!); }
    if (e.type === 'despawn') {
      const b = born.get(e.uid);
      // Only subjects that entered at the start of the stretch (time 0 ones were placed on it).
      if (b && b.t > 0) rec.walks.push({ t: e.time - b.t, v: b.v });
    }
  });
  const carHalfW = scene.vehicles.cars.widthM / 2;
  for (let s = 0; s < RUN_S * sim.config.stepHz; s++) {
    sim.step();
    rec.steps++;
    const close = closePairs(w, 0.3);
    rec.closePairSteps += close;
    if (close > 0) rec.stepsWithClosePair++;
    let subjects = 0;
    const ps = people(w);
    rec.maxPeople = Math.max(rec.maxPeople, ps.length);
    for (const i of ps) {
      if (offSidewalk(sim, i)) rec.offRoadViolations++;
      if (w.has(i, Flag.subject)) { subjects++; continue; }
      if (!rec.peds.has(w.uid[i]!) && sim.crowd.agents.flow[i]! >= 0) rec.peds.set(w.uid[i]!, { gender: w.gender[i]!, dir: Math.sign(w.velX[i]!), far: w.posY[i]! < scene.layout.road.yMin });
    }
    rec.maxSubjects = Math.max(rec.maxSubjects, subjects);
    rec.minSubjects = Math.min(rec.minSubjects, subjects);
    if (subjects === 16) rec.stepsAtFull++;
    const vs = vehicles(w);
    for (const i of vs) {
      const lane = scene.layout.road.lanes[w.lane[i]!]!;
      const dy = Math.abs(w.posY[i]! - L.originY[0]! - lane.y);
      if (dy > 1e-9 || dy + carHalfW > lane.halfWidthM) rec.laneViolations.push(`uid ${w.uid[i]} y off lane by ${dy}`);
      if (Math.sign(w.velX[i]!) === -lane.direction) rec.laneViolations.push(`uid ${w.uid[i]} drives against the lane`);
    }
    for (let a = 0; a < vs.length; a++) for (let b = a + 1; b < vs.length; b++) {
      const i = vs[a]!, j = vs[b]!;
      if (w.lane[i] !== w.lane[j]) continue;
      if (Math.abs(w.posX[i]! - w.posX[j]!) < w.halfLength[i]! + w.halfLength[j]!) rec.carOverlaps++;
    }
  }
}, 120_000);

describe('street crowd (Study 2)', () => {
  it('keeps 16 walking subjects at a time (short gaps while the entry is taken)', () => {
    expect(rec.maxSubjects).toBe(16);
    expect(rec.minSubjects).toBeGreaterThanOrEqual(13);
    expect(rec.stepsAtFull / rec.steps).toBeGreaterThan(0.95);
  });

  // Measure: the share of steps in which at least one pair of people is closer than 0.3 m (centre
  // to centre). This is stricter than pair-steps / steps. The pair-steps count is also bounded.
  it('no two people closer than 0.3 m in more than 0.1% of steps', () => {
    expect(rec.stepsWithClosePair / rec.steps).toBeLessThanOrEqual(0.001);
    expect(rec.closePairSteps / rec.steps).toBeLessThanOrEqual(0.001);
  });

  it('nobody walks on the road (the street has no crossing)', () => {
    expect(rec.offRoadViolations).toBe(0);
  });

  it('cars keep to their lane, drive its way and never overlap the car ahead', () => {
    expect(rec.laneViolations.slice(0, 5)).toEqual([]);
    expect(rec.carOverlaps).toBe(0);
    expect(vehicles(sim.world).every((i) => sim.world.kind[i] === Kind.car)).toBe(true);
  });

  // A subject walks the 30 m from the start line to the end line at its preferred speed v, capped
  // at maxSpeedFactor x v (1.05; hard contact corrections may add a little: bound 1.10 x v). Avoiding
  // others and objects slows it; we accept down to 0.7 x v on average over the stretch.
  // So 30 / (1.10 v) <= t <= 30 / (0.7 v); over all v in [0.9, 1.7] m/s that is 16.0 s to 47.6 s.
  it('every walking subject finishes the 30 m in a plausible time', () => {
    const speed = sim.ctx.scene.subjects.speed!;
    // About 16 x (180 - 23) / 23 = 109 entries, less those still on the stretch at the end.
    expect(rec.walks.length).toBeGreaterThan(80);
    for (const { t, v } of rec.walks) {
      expect(v).toBeGreaterThanOrEqual(speed.minMps);
      expect(v).toBeLessThanOrEqual(speed.maxMps);
      expect(t).toBeGreaterThanOrEqual(30 / (1.1 * v));
      expect(t).toBeLessThanOrEqual(30 / (0.7 * v));
    }
    // The mean time is near 30 / 1.3 = 23.1 s: E[30/v] for v ~ N(1.3, 0.15) is 23.4 s; allow -5% / +10% for passing.
    const mean = rec.walks.reduce((a, b) => a + b.t, 0) / rec.walks.length;
    expect(mean).toBeGreaterThan((30 / 1.3) * 0.95);
    expect(mean).toBeLessThan((30 / 1.3) * 1.1);
  });

  it('subjects are half female, half male (alternating)', () => {
    const f = rec.subjectGenders.filter((g) => g === Gender.female).length;
    expect(Math.abs(2 * f - rec.subjectGenders.length)).toBeLessThanOrEqual(1);
  });

  it('pedestrians split evenly by gender and by direction (binomial bound, level 0.001)', () => {
    const all = [...rec.peds.values()];
    const n = all.length;
    // 18 at a time, about 45 s each on the 60 m sidewalk: about 18 + 18 x 180 / 45 = 90 people.
    expect(n).toBeGreaterThan(60);
    const females = all.filter((p) => p.gender === Gender.female).length;
    expect(all.every((p) => p.gender === Gender.female || p.gender === Gender.male)).toBe(true);
    expect(Math.abs(females - n / 2)).toBeLessThanOrEqual(binomialBound(n, 0.5));
    const up = all.filter((p) => p.dir > 0).length;
    expect(all.every((p) => p.dir !== 0)).toBe(true);
    expect(Math.abs(up - n / 2)).toBeLessThanOrEqual(binomialBound(n, 0.5));
    // Both sides of the street have people in both directions.
    for (const far of [false, true]) for (const dir of [1, -1]) expect(all.some((p) => p.far === far && p.dir === dir)).toBe(true);
  });

  it('marks the far side: entities across the road carry Flag.farSide, the subjects side none', () => {
    const w = sim.world, yMin = sim.ctx.scene.layout.road.yMin;
    let far = 0;
    for (let i = 0; i < w.count; i++) {
      if (!w.isActive(i) || w.has(i, Flag.unperceivable)) continue;
      const across = w.posY[i]! < yMin;
      if (w.kind[i] === Kind.car) { expect(w.has(i, Flag.farSide)).toBe(false); continue; }
      expect(w.has(i, Flag.farSide)).toBe(across);
      if (across) far++;
    }
    expect(far).toBeGreaterThan(10);
  });
});

describe('street crowd: nobody gets stuck (seed 3708, 600 s)', () => {
  it('no walker stands in one place for more than 5 s (a walker pushed to the kerb passes the bollards on the sidewalk side)', () => {
    // Before pass sides, 17 walkers stood behind kerb bollards for 70-570 s at this seed.
    const r = runStalls(simOf('street', { seed: 3708, crowd: { subjects: 16 } }), 600, 0.25, 5);
    expect(r.long, `longest ${r.longestS} s: ${r.who}`).toEqual([]);
  }, 60_000);
});
