import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Posture, Role } from '../../../src/sim/crowd/crowd-agents';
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

/** What runStalls measured: the longest stand-still of any walker, and the walkers who sat down on arrival. */
export interface StallRecord {
  /** Longest time any walker stayed within `radiusM` of one point, seconds, with who and where (tile 0 coordinates, metres). */
  longestS: number;
  who: string;
  /** Walkers that arrived at a seat and sat down during the run. */
  satDown: number;
  /** Per stand-still longer than `reportS`: "uid@x,y:seconds". */
  long: string[];
}

/**
 * Runs `sim` for `seconds`, sampling every walker (Role.walker) once a second: a walker stands
 * still while it stays within `radiusM` of the point where it stopped moving on. Independent of the
 * steering code: positions only.
 */
export function runStalls(sim: Simulation, seconds: number, radiusM = 0.25, reportS = 30): StallRecord {
  const w = sim.world, a = sim.crowd.agents;
  const anchor = new Map<number, { x: number; y: number; t: number }>();
  const rec: StallRecord = { longestS: 0, who: '', satDown: 0, long: [] };
  const steps = Math.round(seconds * sim.config.stepHz), every = Math.round(sim.config.stepHz);
  const wasWalker = new Map<number, boolean>();
  const close = (uid: number, t: number): void => {
    const p = anchor.get(uid)!;
    const d = t - p.t;
    if (d > reportS) rec.long.push(`${uid}@${p.x.toFixed(1)},${p.y.toFixed(1)}:${d.toFixed(0)}s`);
    if (d > rec.longestS) { rec.longestS = d; rec.who = `${uid}@${p.x.toFixed(1)},${p.y.toFixed(1)}`; }
    anchor.delete(uid);
  };
  for (let s = 1; s <= steps; s++) {
    sim.step();
    if (s % every !== 0) continue;
    const t = sim.time;
    const live = new Set<number>();
    for (const i of people(w)) {
      const uid = w.uid[i]!;
      const walker = a.role[i] === Role.walker;
      if (wasWalker.get(uid) === true && !walker && sim.crowd.posture(i) === Posture.sit) rec.satDown++;
      wasWalker.set(uid, walker);
      if (!walker) { if (anchor.has(uid)) close(uid, t); continue; }
      live.add(uid);
      const p = anchor.get(uid);
      if (p === undefined) anchor.set(uid, { x: w.posX[i]!, y: w.posY[i]!, t });
      else if (Math.hypot(w.posX[i]! - p.x, w.posY[i]! - p.y) > radiusM) { close(uid, t); anchor.set(uid, { x: w.posX[i]!, y: w.posY[i]!, t }); }
    }
    for (const uid of [...anchor.keys()]) if (!live.has(uid)) close(uid, t);
  }
  for (const uid of [...anchor.keys()]) close(uid, sim.time);
  return rec;
}
