import { describe, expect, it } from 'vitest';
import { idmAccel } from '../../../src/sim/crowd/intelligent-driver';
import { UniformGrid } from '../../../src/sim/spatial/uniform-grid';
import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Flag, GazeMode } from '../../../src/sim/world/world';
import { Role } from '../../../src/sim/crowd/crowd-agents';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { people, simOf } from './crowd-probe';

describe('CrowdSystem', () => {
  it('is deterministic: the same seed gives the same crowd, bit for bit', () => {
    const a = simOf('busstop', { seed: 3 }), b = simOf('busstop', { seed: 3 });
    a.runFor(20); b.runFor(20);
    expect(a.world.count).toBe(b.world.count);
    expect(Array.from(a.world.posX.subarray(0, a.world.count))).toEqual(Array.from(b.world.posX.subarray(0, b.world.count)));
    expect(Array.from(a.world.uid.subarray(0, a.world.count))).toEqual(Array.from(b.world.uid.subarray(0, b.world.count)));
    const c = simOf('busstop', { seed: 4 });
    c.runFor(20);
    expect(Array.from(c.world.posX.subarray(0, 60))).not.toEqual(Array.from(a.world.posX.subarray(0, 60)));
  });

  it('updates the avoidance at the scene rate and keeps everyone who can touch a walker in its contact list', () => {
    const sim = simOf('street', { seed: 7, crowd: { subjects: 300 } });
    const st = sim.crowd.steering, w = sim.world, a = sim.crowd.agents;
    // 15 Hz at 60 Hz: every 4th step.
    expect(sim.ctx.scene.pedestrians.steering.avoidanceRateHz).toBe(15);
    expect(st.avoidEvery).toBe(Math.round(sim.config.stepHz / 15));
    const firstSeen = new Map<number, number>();
    const nb = new NeighbourBuffer(32);
    let checked = 0, inContact = 0;
    for (let s = 0; s < 12 * sim.config.stepHz; s++) {
      sim.step();
      const ps = people(w);
      // People by 1 m cell, for the pairs within contact (brute force over the 3 x 3 cells around).
      const cells = new Map<string, number[]>();
      for (const i of ps) {
        if (!firstSeen.has(w.uid[i]!)) firstSeen.set(w.uid[i]!, s);
        const k = `${Math.floor(w.posX[i]!)},${Math.floor(w.posY[i]!)}`;
        cells.set(k, [...(cells.get(k) ?? []), i]);
      }
      for (const i of ps) {
        if (a.role[i] !== Role.walker || !st.contactsOf(i, nb)) continue;
        const list = new Set(Array.from(nb.ids.subarray(0, nb.count)));
        const cx = Math.floor(w.posX[i]!), cy = Math.floor(w.posY[i]!);
        for (let dx = -1; dx <= 1; dx++) for (let dy = -1; dy <= 1; dy++) for (const j of cells.get(`${cx + dx},${cy + dy}`) ?? []) {
          if (j === i) continue;
          // Touching now, or within 5 cm of it.
          if (Math.hypot(w.posX[i]! - w.posX[j]!, w.posY[i]! - w.posY[j]!) >= w.radius[i]! + w.radius[j]! + 0.05) continue;
          // Someone who appeared since i's last update is not in its list (it sees i in its own first update).
          if (firstSeen.get(w.uid[j]!)! > s - st.avoidEvery) continue;
          inContact++;
          expect(list.has(j)).toBe(true);
        }
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(100000);
    expect(inContact).toBeGreaterThan(100);
    console.log(`contact lists: ${checked} walker-steps checked, ${inContact} pairs within contact + 5 cm, all listed`);
  });

  it('gives non-subjects a facing gaze ahead at eye height (ambientGaze facing)', () => {
    const s = simOf('street');
    s.runFor(1);
    const w = s.world;
    for (const i of people(w)) {
      if (w.has(i, Flag.subject)) continue;
      expect(w.gazeMode[i]).toBe(GazeMode.ahead);
      expect(w.gazePointH[i]).toBeCloseTo(w.lookH[i]!, 12);
      expect(Math.hypot(w.gazePointX[i]! - w.posX[i]!, w.gazePointY[i]! - w.posY[i]!)).toBeCloseTo(3, 9);
    }
  });

  it('uses config.crowd.subjects and tiles the street when they do not fit, one tile of room each', () => {
    const scene = getScene('street');
    const sim = new Simulation(configWith({ scene: 'street', crowd: { subjects: 200 } }), scene, { index: new UniformGrid() });
    const plan = sim.crowd.layout.plan;
    expect(plan.tiles).toBe(Math.ceil(200 / scene.subjects.maxPerTile!));
    const count = () => people(sim.world).filter((i) => sim.world.has(i, Flag.subject)).length;
    expect(count()).toBe(200);
    sim.runFor(3);
    expect(count()).toBeGreaterThanOrEqual(195);
    // Every tile keeps its people inside its own ground.
    const g = scene.layout.ground;
    for (const i of people(sim.world)) {
      const t = sim.crowd.agents.tile[i]!;
      const x = sim.world.posX[i]! - sim.crowd.layout.originX[t]!, y = sim.world.posY[i]! - sim.crowd.layout.originY[t]!;
      expect(x).toBeGreaterThanOrEqual(g.xMin - 1);
      expect(x).toBeLessThanOrEqual(g.xMax + 1);
      expect(y).toBeGreaterThanOrEqual(g.yMin);
      expect(y).toBeLessThanOrEqual(g.yMax);
    }
  });

  it('crowd.scale multiplies the passers-by', () => {
    const one = simOf('street', { seed: 2 }), three = simOf('street', { seed: 2, crowd: { scale: 3 } });
    const ambient = (s: Simulation) => people(s.world).filter((i) => !s.world.has(i, Flag.subject)).length;
    const base = getScene('street').pedestrians.flows.reduce((a, f) => a + f.count, 0);
    expect(ambient(one)).toBe(base);
    expect(ambient(three)).toBe(3 * base);
  });
});

describe('idmAccel', () => {
  const p = { accelMps2: 1.5, brakeMps2: 2.5, minGapM: 2, headwayS: 1.2 };
  it('accelerates on a free road and stops behind a standing obstacle without reaching it', () => {
    expect(idmAccel(5, 10, Infinity, 0, p)).toBeGreaterThan(0);
    let x = 0, v = 10;
    const wall = 60;
    for (let k = 0; k < 60 * 30; k++) {
      const a = idmAccel(v, 10, wall - x, v, p);
      v = Math.max(0, v + a / 60);
      x += v / 60;
      expect(x).toBeLessThan(wall);
    }
    expect(v).toBeLessThan(0.05);
    expect(wall - x).toBeGreaterThan(1);
    expect(wall - x).toBeLessThan(3);
  });
});
