import { describe, expect, it } from 'vitest';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { planTiles } from '../../../src/sim/scene/scene-tiling';

const sum = (a: Int32Array) => a.reduce((x, y) => x + y, 0);

describe('planTiles', () => {
  it('uses one tile at the scene defaults', () => {
    for (const name of ['busstop', 'street']) {
      const s = getScene(name);
      const p = planTiles(s, 1, s.defaultSubjects);
      expect(p.tiles).toBe(1);
      expect(sum(p.subjectsPerTile)).toBe(s.defaultSubjects);
      expect(sum(p.flowCounts)).toBe(s.pedestrians.flows.reduce((a, f) => a + f.count, 0));
    }
  });

  it('adds tiles for many subjects, never putting more in a tile than it has room for', () => {
    const street = getScene('street');
    const p = planTiles(street, 1, 100000);
    expect(p.tiles).toBe(Math.ceil(100000 / street.subjects.maxPerTile!));
    expect(sum(p.subjectsPerTile)).toBe(100000);
    expect(Math.max(...p.subjectsPerTile)).toBeLessThanOrEqual(street.subjects.maxPerTile!);
    const bus = getScene('busstop');
    const q = planTiles(bus, 1, 10000);
    expect(sum(q.subjectsPerTile)).toBe(10000);
    expect(Math.max(...q.subjectsPerTile)).toBeLessThanOrEqual(q.subjectRoom);
    expect(q.tiles).toBe(Math.ceil(10000 / q.subjectRoom));
  });

  it('spreads a scaled crowd over tiles so that each stays within its room, keeping the total', () => {
    const s = getScene('street');
    const p = planTiles(s, 100, s.defaultSubjects);
    const total = s.pedestrians.flows.reduce((a, f) => a + Math.round(f.count * 100), 0);
    expect(p.ambientTiles).toBe(Math.ceil(total / s.pedestrians.maxPerTile));
    expect(sum(p.flowCounts)).toBe(total);
    const F = s.pedestrians.flows.length;
    for (let t = 0; t < p.tiles; t++) {
      let n = 0;
      for (let f = 0; f < F; f++) n += p.flowCounts[t * F + f]!;
      expect(n).toBeLessThanOrEqual(s.pedestrians.maxPerTile);
    }
    expect(p.carRatePerMin[0]).toBeCloseTo((s.vehicles.cars.lanes[0]!.ratePerMin * 100) / p.ambientTiles, 9);
  });
});
