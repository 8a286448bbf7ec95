import { describe, expect, it } from 'vitest';
import { Simulation, SimulationStepError } from '../../src/sim/simulation';
import { configWith } from '../../src/sim/config/defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { World, WorldSnapshot } from '../../src/sim/world/world';

/** A digest of every typed array of the world, to compare states exactly. */
function digest(w: World): string {
  const parts: string[] = [String(w.count)];
  for (const [k, v] of Object.entries(w)) {
    if (ArrayBuffer.isView(v)) parts.push(`${k}:${Array.from(v as Float64Array).slice(0, w.count).join(',')}`);
  }
  return parts.join('|');
}

describe('Simulation', () => {
  it('listeners only observe: the run is the same to the bit with or without them (events are built only for listeners)', () => {
    for (const scene of ['street', 'busstop']) {
      const cfg = configWith({ seed: 5, scene });
      const quiet = new Simulation(cfg, getScene(scene));
      const heard = new Simulation(cfg, getScene(scene));
      const counts: Record<string, number> = {};
      heard.on((e) => { counts[e.type] = (counts[e.type] ?? 0) + 1; });
      for (let i = 0; i < 20 * cfg.stepHz; i++) {
        quiet.step();
        heard.step();
      }
      expect(digest(heard.world)).toBe(digest(quiet.world));
      // The listened run really emitted what the quiet one skipped building.
      expect(counts['gaze-start']).toBeGreaterThan(20);
      expect(counts['gaze-end']).toBeGreaterThan(20);
      expect(counts.blink).toBeGreaterThan(5);
    }
  });

  it('steps at a fixed rate in simulated time', () => {
    const sim = new Simulation(configWith({ scene: 'street' }), getScene('street'));
    sim.runFor(2);
    expect(sim.stepIndex).toBe(120);
    expect(sim.time).toBeCloseTo(2, 12);
  });

  it('applies a live configuration change, and reports changes that need a restart without applying them', () => {
    const sim = new Simulation(configWith({ scene: 'street' }), getScene('street'));
    const live = configWith({ scene: 'street', walking: { table: { cars: { look: 0.1 } } } });
    expect(sim.setConfig(live)).toEqual([]);
    expect(sim.config.walking.table.cars.look).toBe(0.1);
    const restart = configWith({ scene: 'street', seed: 99, walking: { table: { cars: { look: 0.2 } } } });
    expect(sim.setConfig(restart)).toEqual(['seed']);
    expect(sim.config.walking.table.cars.look).toBe(0.1);
    expect(sim.config.seed).toBe(1);
  });

  it('refuses an invalid configuration and keeps the current one', () => {
    const sim = new Simulation(configWith({ scene: 'street' }), getScene('street'));
    const bad = configWith({ scene: 'street' });
    bad.walking.table.cars.look = 3;
    expect(() => sim.setConfig(bad)).toThrow(/walking\.table\.cars\.look/);
    expect(sim.config.walking.table.cars.look).toBe(configWith({}).walking.table.cars.look);
  });

  it('with guarded steps, a system that throws leaves the world at the last completed step', () => {
    const sim = new Simulation(configWith({ scene: 'street' }), getScene('street'), { guardSteps: true });
    sim.runFor(3);
    const before = digest(sim.world);
    const stepBefore = sim.stepIndex;
    const original = sim.realisation.update.bind(sim.realisation);
    sim.realisation.update = () => { throw new Error('injected fault'); };
    let err: unknown;
    try { sim.step(); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(SimulationStepError);
    expect((err as SimulationStepError).restored).toBe(true);
    expect((err as Error).message).toContain('injected fault');
    expect(sim.stepIndex).toBe(stepBefore);
    expect(digest(sim.world)).toBe(before);
    sim.realisation.update = original;
    sim.step();
    expect(sim.stepIndex).toBe(stepBefore + 1);
  });

  it('without the guard, the error still names the failed step', () => {
    const sim = new Simulation(configWith({ scene: 'street' }), getScene('street'));
    sim.gaze.update = () => { throw new Error('boom'); };
    expect(() => sim.step()).toThrow(/step 1 failed: boom/);
  });
});

describe('World snapshots', () => {
  it('restore puts back a world that grew and changed after the save', () => {
    const w = new World(4);
    for (let i = 0; i < 3; i++) w.add({ kind: 0, x: i, y: 0 }, 0);
    const snap = new WorldSnapshot();
    w.saveTo(snap);
    const before = digest(w);
    for (let i = 0; i < 20; i++) w.add({ kind: 1, x: 10 + i, y: 1 }, 1);
    w.remove(1);
    w.posX[0] = 99;
    w.restore(snap);
    expect(digest(w)).toBe(before);
    expect(w.capacity).toBe(4);
    const slot = w.add({ kind: 0, x: 5, y: 5 }, 2);
    expect(slot).toBe(3);
    expect(w.uid[slot]).toBe(4);
  });
});
