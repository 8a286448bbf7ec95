import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Kind } from '../../../src/sim/world/entity-kind';
import { Flag, type World } from '../../../src/sim/world/world';

/** A simulation of a built-in scene with a config patch (helper for the crowd tests). */
export function simOf(scene: string, patch: Record<string, unknown> = {}): Simulation {
  return new Simulation(configWith({ scene, ...patch }), getScene(scene));
}

/** Live person slots of a world, ascending. */
export function people(w: World): number[] {
  const out: number[] = [];
  for (let i = 0; i < w.count; i++) if (w.has(i, Flag.active) && w.has(i, Flag.person)) out.push(i);
  return out;
}

/**
 * Close pairs of people in the current step: the number of unordered pairs whose centres are closer
 * than `minM` (all pairs, brute force, independent of the simulation's neighbour index).
 */
export function closePairs(w: World, minM: number): number {
  const p = people(w);
  let n = 0;
  for (let a = 0; a < p.length; a++) {
    const i = p[a]!;
    for (let b = a + 1; b < p.length; b++) {
      const j = p[b]!;
      const dx = w.posX[i]! - w.posX[j]!, dy = w.posY[i]! - w.posY[j]!;
      if (dx * dx + dy * dy < minM * minM) n++;
    }
  }
  return n;
}

/** Whether person i stands on the road outside every crossing (body centre in the road band). */
export function offSidewalk(sim: Simulation, i: number): boolean {
  const s = sim.ctx.scene, L = sim.crowd.layout, t = sim.crowd.agents.tile[i]!;
  const x = sim.world.posX[i]! - L.originX[t]!, y = sim.world.posY[i]! - L.originY[t]!;
  if (y <= s.layout.road.yMin || y >= s.layout.road.yMax) return false;
  return !s.layout.crossings.some((c) => x >= c.xMin && x <= c.xMax);
}

/** Slots of live cars and buses. */
export function vehicles(w: World): number[] {
  const out: number[] = [];
  for (let i = 0; i < w.count; i++) if (w.isActive(i) && (w.kind[i] === Kind.car || w.kind[i] === Kind.bus)) out.push(i);
  return out;
}

/**
 * Binomial bound: the largest |k - n p| accepted for k ~ Binomial(n, p) at two-sided level 0.001
 * (normal approximation, z = 3.29).
 */
export function binomialBound(n: number, p: number): number {
  return 3.29 * Math.sqrt(n * p * (1 - p));
}
