import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import type { SceneDefinition } from '../../../src/sim/scene/scene-schema';
import { Simulation } from '../../../src/sim/simulation';
import { Kind } from '../../../src/sim/world/entity-kind';
import { Flag } from '../../../src/sim/world/world';

/** Times (s) at which new cars appeared on the street over `seconds`, cars placed at time 0 left out. */
function carArrivals(seed: number, arrivals: 'stratified' | 'poisson', seconds: number): number[] {
  const base = getScene('street');
  const scene: SceneDefinition = { ...base, vehicles: { ...base.vehicles, cars: { ...base.vehicles.cars, arrivals } } };
  const sim = new Simulation(configWith({ scene: 'street', seed, crowd: { subjects: 4 } }), scene);
  const w = sim.world;
  const seen = new Set<number>();
  const scan = (record: number[] | null) => {
    for (let i = 0; i < w.count; i++) {
      if (!w.has(i, Flag.active) || w.kind[i] !== Kind.car || seen.has(w.uid[i]!)) continue;
      seen.add(w.uid[i]!);
      record?.push(sim.ctx.time);
    }
  };
  scan(null);
  const out: number[] = [];
  const steps = Math.round(seconds * sim.ctx.config.stepHz);
  for (let k = 0; k < steps; k++) {
    sim.step();
    scan(out);
  }
  return out;
}

const sd = (v: number[]) => {
  const m = v.reduce((a, b) => a + b, 0) / v.length;
  return Math.sqrt(v.reduce((a, b) => a + (b - m) ** 2, 0) / (v.length - 1));
};

describe('VehicleTraffic: car arrivals at the lane rate', () => {
  // The street: one lane, 6 cars a minute, so one slot is 10 s.
  const RATE_PER_S = getScene('street').vehicles.cars.lanes[0]!.ratePerMin / 60;
  const SLOT_S = 1 / RATE_PER_S;

  it('stratified: every 10 s slot brings one car, so ten minutes bring 60 on every seed', () => {
    for (const seed of [1, 2, 3, 4, 5, 6]) {
      const t = carArrivals(seed, 'stratified', 600);
      // A car can wait a few steps at the lane start (room behind the last one), never a slot.
      expect(t.length, `seed ${seed}`).toBeGreaterThanOrEqual(59);
      expect(t.length, `seed ${seed}`).toBeLessThanOrEqual(60);
      const perSlot = new Array<number>(60).fill(0);
      for (const x of t) perSlot[Math.min(59, Math.floor(x / SLOT_S))]!++;
      // Each slot has its car; a late one spills into the next slot at most.
      expect(Math.max(...perSlot), `seed ${seed}`).toBeLessThanOrEqual(2);
      expect(perSlot.filter((c) => c === 0).length, `seed ${seed}`).toBeLessThanOrEqual(3);
    }
  });

  it('stratified places each car at a uniform point of its slot: offsets in the slot spread over it (KS distance below the 0.001 level)', () => {
    const offsets: number[] = [];
    for (const seed of [7, 8, 9, 10]) for (const x of carArrivals(seed, 'stratified', 600)) offsets.push((x % SLOT_S) / SLOT_S);
    offsets.sort((a, b) => a - b);
    let d = 0;
    for (let i = 0; i < offsets.length; i++) d = Math.max(d, Math.abs(offsets[i]! - i / offsets.length), Math.abs(offsets[i]! - (i + 1) / offsets.length));
    // Kolmogorov-Smirnov critical value at alpha 0.001: 1.95 / sqrt(n).
    expect(offsets.length).toBeGreaterThan(230);
    expect(d).toBeLessThan(1.95 / Math.sqrt(offsets.length));
  });

  it('the street\'s cars arrive stratified, the bus stop\'s by a Poisson stream (data/README.md says why)', () => {
    expect(getScene('street').vehicles.cars.arrivals).toBe('stratified');
    expect(getScene('busstop').vehicles.cars.arrivals).toBe('poisson');
  });

  it('poisson keeps the rate with a Poisson spread: counts over ten minutes vary from seed to seed', () => {
    const counts = [11, 12, 13, 14, 15, 16, 17, 18].map((seed) => carArrivals(seed, 'poisson', 600).length);
    const mean = counts.reduce((a, b) => a + b, 0) / counts.length;
    // Expected 60 a run, sd sqrt(60) = 7.7: the mean of 8 within 3 standard errors (8.2).
    expect(Math.abs(mean - 60)).toBeLessThan(3 * Math.sqrt(60 / counts.length));
    // A sample sd below 2.5 has probability below 0.001 for 8 Poisson(60) counts (chi-square, 7 df).
    expect(sd(counts)).toBeGreaterThan(2.5);
  });
});
