import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { getScene, sceneNames } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { LayeredGrid } from '../../../src/sim/spatial/layered-grid';
import { UniformGrid } from '../../../src/sim/spatial/uniform-grid';

/** Everything an observer can see of one step: positions, gaze and pose of every slot, and the events. */
function snapshot(sim: Simulation, events: string[]): string {
  const w = sim.world;
  const parts: number[] = [w.count];
  for (let i = 0; i < w.count; i++) {
    parts.push(w.uid[i]!, w.flags[i]!, w.posX[i]!, w.posY[i]!, w.gazeMode[i]!, w.gazeTarget[i]!, w.headYaw[i]!, w.eyeYaw[i]!, w.lid[i]!);
  }
  return `${parts.join(',')}|${events.join(';')}`;
}

describe('the simulation does not depend on the neighbour index', () => {
  it.each(sceneNames().flatMap((scene) => [[scene, 'uniform'], [scene, 'layered']] as const))('scene %s: the %s grid and the brute-force reference give identical runs', (scene, kind) => {
    const cfg = configWith({ seed: 5, scene });
    const a = new Simulation(cfg, getScene(scene), { index: new BruteForceIndex() });
    // minStatics 1: the default scenes hold only a few dozen static objects (the tiled street thousands).
    const grid = kind === 'uniform' ? new UniformGrid() : new LayeredGrid({ minStatics: 1 });
    const b = new Simulation(cfg, getScene(scene), { index: grid });
    const ea: string[] = [];
    const eb: string[] = [];
    a.on((e) => ea.push(JSON.stringify(e)));
    b.on((e) => eb.push(JSON.stringify(e)));
    let events = 0;
    for (let step = 0; step < 900; step++) {
      a.step();
      b.step();
      if (step % 30 === 29) {
        // Compared every half second (and the events of that half second).
        const sa = snapshot(a, ea);
        const sb = snapshot(b, eb);
        if (sa !== sb) {
          let at = 0;
          while (at < sa.length && sa[at] === sb[at]) at++;
          const from = Math.max(0, at - 60);
          expect({ step, at, grid: sb.slice(from, at + 140) }).toEqual({ step, at, grid: sa.slice(from, at + 140) });
        }
        events += ea.length;
        ea.length = 0;
        eb.length = 0;
      }
    }
    // The layered grid really layered the scene: its static objects were frozen once and kept.
    if (grid instanceof LayeredGrid) {
      expect(grid.staticEnd).toBe(b.crowd.staticEnd);
      expect(grid.invalidations).toBe(0);
    }
    // Not a vacuous comparison: people moved and gazed.
    expect(events).toBeGreaterThan(10);
  });
});
