import type { SimConfig, TargetRow, ZoneName } from '../../src/sim/config/config-schema';
import { ZONE_NAMES } from '../../src/sim/config/config-schema';
import type { GazeEvent } from '../../src/sim/events/gaze-event';
import { assertFiniteState } from '../../src/sim/reliability/assert-finite-state';
import type { Simulation } from '../../src/sim/simulation';
import { WALKING_CATEGORIES } from '../../src/sim/world/entity-kind';

/**
 * Independent re-computations of what the paper's model promises, used by the property and soak
 * tests. They deliberately do not call the code under test (src/sim/perception, attention,
 * decision): zones, blind cones and view cones are recomputed here with plain Math from the
 * world at the moment the gaze-start event is emitted (the decision step, before realisation
 * moves anything) and from the configuration.
 */

/** Bounds of a gaze's duration, seconds, and where they come from (for messages). */
export interface DurationBounds {
  minS: number;
  maxS: number;
  source: string;
}

/** The table row or fallback range that bounds the duration of `g` under `cfg`. */
export function durationBounds(g: GazeEvent, cfg: SimConfig): DurationBounds {
  const s = g.situation === 'waiting' ? cfg.waiting : cfg.walking;
  if (g.targetId === null) {
    const key = g.direction === 'ground' ? 'ground' : 'other';
    const r = s.fallback.durations[key];
    return { minS: r.minS, maxS: r.maxS, source: `${g.situation}.fallback.durations.${key}` };
  }
  let row: TargetRow;
  let source: string;
  if (g.situation === 'waiting') {
    const [zone, what] = g.targetType.split('.') as [ZoneName, 'object' | 'person'];
    if (!ZONE_NAMES.includes(zone) || (what !== 'object' && what !== 'person')) throw new Error(`gaze ${g.id}: waiting targetType ${g.targetType} is not <zone>.object|person`);
    row = cfg.waiting.table[zone][what];
    source = `waiting.table.${g.targetType}`;
  } else {
    const cat = g.targetType as (typeof WALKING_CATEGORIES)[number];
    if (!WALKING_CATEGORIES.includes(cat)) throw new Error(`gaze ${g.id}: walking targetType ${g.targetType} is not a walking category`);
    row = cfg.walking.table[cat];
    source = `walking.table.${cat}`;
  }
  return { minS: row.minS, maxS: row.maxS, source };
}

const EPS = 1e-9;

/** Angle between two ground directions given as (x, y) vectors, radians in [0, pi]. */
function angleBetween(ax: number, ay: number, bx: number, by: number): number {
  const la = Math.hypot(ax, ay);
  const lb = Math.hypot(bx, by);
  if (la === 0 || lb === 0) return 0;
  const c = Math.max(-1, Math.min(1, (ax * bx + ay * by) / (la * lb)));
  return Math.acos(c);
}

/** Zone name of a distance by the configured radii (half-open bands, extra up to the range inclusive), or null beyond range. */
export function zoneByRadii(d: number, cfg: SimConfig): ZoneName | null {
  const z = cfg.perception.zones;
  if (d < z.intimateM) return 'intimate';
  if (d < z.personalM) return 'personal';
  if (d < z.socialM) return 'social';
  if (d < z.publicM) return 'public';
  if (d <= z.rangeM) return 'extra';
  return null;
}

/** True when `d` lies within a relative 1e-9 of one of the zone radii (classification may go either way). */
function nearRadius(d: number, cfg: SimConfig): boolean {
  const z = cfg.perception.zones;
  for (const r of [z.intimateM, z.personalM, z.socialM, z.publicM, z.rangeM]) if (Math.abs(d - r) <= 1e-9 * (1 + r)) return true;
  return false;
}

/**
 * Checks that the target of a gaze-start event was perceivable at the moment of choice: within
 * the perception range, in the zone its distance gives, and either sensed socially (intimate or
 * personal, or social/public outside the blind cone behind the BODY) or inside the peripheral view
 * cone about the HEAD within the view range. Also checks the event's distance, bearing and
 * attention area against the world. Returns a list of problems (empty when all holds).
 */
export function perceivableProblems(sim: Simulation, g: GazeEvent): string[] {
  if (g.targetId === null) return [];
  const w = sim.world;
  const cfg = sim.config;
  const out: string[] = [];
  const tag = `gaze ${g.id} (agent ${g.agent}, target ${g.targetId} ${g.targetKind}, t=${g.start}s)`;
  const s = w.slotOf(g.agent);
  const t = w.slotOf(g.targetId);
  if (s < 0) return [`${tag}: subject is not in the world`];
  if (t < 0) return [`${tag}: target is not in the world`];
  const dx = w.posX[t]! - w.posX[s]!;
  const dy = w.posY[t]! - w.posY[s]!;
  const d = Math.hypot(dx, dy);
  if (g.distanceM === null || Math.abs(g.distanceM - d) > 1e-9 * (1 + d)) out.push(`${tag}: distanceM ${g.distanceM} but the world gives ${d}`);
  const own = w.owner[t] === s;
  const zone = own ? 'intimate' : zoneByRadii(d, cfg);
  if (zone === null) {
    if (!nearRadius(d, cfg)) out.push(`${tag}: ${d} m is beyond the perception range ${cfg.perception.zones.rangeM} m`);
    return out;
  }
  if (g.zone !== zone && !nearRadius(d, cfg)) out.push(`${tag}: zone ${g.zone} but ${d} m is in zone ${zone}`);
  // Bearing from the body facing, degrees, positive to the left.
  const body = w.bodyYaw[s]!;
  const fx = Math.cos(body);
  const fy = Math.sin(body);
  if (d > 1e-6 && g.bearingDeg !== null) {
    let b = ((Math.atan2(dy, dx) - body) * 180) / Math.PI;
    b = ((((b + 180) % 360) + 360) % 360) - 180;
    let diff = Math.abs(b - g.bearingDeg) % 360;
    if (diff > 180) diff = 360 - diff;
    if (diff > 1e-6) out.push(`${tag}: bearingDeg ${g.bearingDeg} but the world gives ${b}`);
  }
  const margin = 1e-7; // radians: closer than this to a cone edge, either answer is right
  const blindFrom = (deg: number): boolean | null => {
    if (deg >= 360) return true;
    const back = angleBetween(dx, dy, -fx, -fy);
    const half = ((deg / 2) * Math.PI) / 180;
    if (d <= 1e-9) return false;
    if (Math.abs(back - half) < margin) return null;
    return back < half;
  };
  let sensed: boolean | null;
  if (own || zone === 'intimate' || zone === 'personal') sensed = true;
  else if (zone === 'social') sensed = blindFrom(cfg.perception.blindCones.socialDeg) === null ? null : !blindFrom(cfg.perception.blindCones.socialDeg);
  else if (zone === 'public') sensed = blindFrom(cfg.perception.blindCones.publicDeg) === null ? null : !blindFrom(cfg.perception.blindCones.publicDeg);
  else sensed = false;
  const head = w.headWorldYaw(s);
  const off = angleBetween(dx, dy, Math.cos(head), Math.sin(head));
  const v = cfg.perception.view;
  const inRange = d <= v.rangeM;
  const coneClass = (deg: number): boolean | null => {
    if (deg >= 360 || d <= 1e-9) return true;
    const half = ((deg / 2) * Math.PI) / 180;
    if (Math.abs(off - half) < margin) return null;
    return off <= half;
  };
  const central = inRange ? coneClass(v.centralDeg) : false;
  const peripheral = inRange ? coneClass(v.peripheralDeg) : false;
  const rangeEdge = Math.abs(d - v.rangeM) <= 1e-9 * (1 + d);
  if (sensed === false && peripheral === false && !rangeEdge) {
    out.push(`${tag}: not perceivable: ${zone} zone at ${d.toFixed(3)} m, ${(angleBetween(dx, dy, -fx, -fy) * 180 / Math.PI).toFixed(2)} deg from the back (blind cone), ${(off * 180 / Math.PI).toFixed(2)} deg from the head facing (peripheral half-angle ${v.peripheralDeg / 2}, view range ${v.rangeM} m)`);
  }
  // Attention area: 1 sensed+central, 2 sensed+peripheral, 3 one system only.
  if (sensed !== null && central !== null && peripheral !== null && !rangeEdge) {
    const expected = sensed ? (central ? 1 : peripheral ? 2 : 3) : peripheral ? 3 : 0;
    if (expected !== 0 && g.area !== expected) out.push(`${tag}: area ${g.area} but sensed=${sensed}, central=${central}, peripheral=${peripheral} give area ${expected}`);
  }
  return out;
}

/**
 * Checks a finished gaze's planned and actual durations against its bounds. `dt` is the step,
 * seconds: an elapsed gaze ends on the first step at or after its planned end.
 */
export function durationProblems(g: GazeEvent, cfg: SimConfig, dt: number): string[] {
  const out: string[] = [];
  const b = durationBounds(g, cfg);
  const tag = `gaze ${g.id} (agent ${g.agent}, ${g.targetType}, ${g.reason}, end ${g.endCause})`;
  if (!(g.plannedS >= b.minS - EPS && g.plannedS <= b.maxS + EPS)) out.push(`${tag}: planned ${g.plannedS} s outside ${b.source} [${b.minS}, ${b.maxS}] s`);
  const actual = g.end - g.start;
  if (!(actual >= -EPS)) out.push(`${tag}: ends before it starts (${g.start} .. ${g.end})`);
  if (actual > b.maxS + dt + 1e-6) out.push(`${tag}: lasted ${actual} s, above ${b.source} max ${b.maxS} s (+ one step ${dt} s)`);
  if (g.endCause === 'elapsed' && actual < b.minS - dt - 1e-6) out.push(`${tag}: elapsed after ${actual} s, below ${b.source} min ${b.minS} s (- one step)`);
  if (g.endCause === 'elapsed' && Math.abs(actual - g.plannedS) > dt + 1e-6) out.push(`${tag}: elapsed after ${actual} s but planned ${g.plannedS} s (more than one step ${dt} s apart)`);
  return out;
}

/** Every number of a gaze event is finite (nulls allowed where the type allows them). */
export function gazeNumbersProblems(g: GazeEvent): string[] {
  const nums: [string, number | null][] = [
    ['start', g.start], ['end', g.end], ['plannedS', g.plannedS], ['distanceM', g.distanceM], ['bearingDeg', g.bearingDeg],
    ['choiceP', g.choiceP], ['lookP', g.lookP], ['targetPoint[0]', g.targetPoint[0]], ['targetPoint[1]', g.targetPoint[1]], ['targetPoint[2]', g.targetPoint[2]],
  ];
  return nums.filter(([, v]) => v !== null && !Number.isFinite(v)).map(([k, v]) => `gaze ${g.id}: ${k} = ${v}`);
}

/** The state the finite-scan covers beyond the world: the systems and the index. */
export function systemsOf(sim: Simulation): Record<string, unknown> {
  return { crowd: sim.crowd, gaze: sim.gaze, realisation: sim.realisation, index: sim.ctx.index, time: sim.ctx.time };
}

/**
 * assertFiniteState over the world (scope 'world') or over the world and every system's private
 * state, spatial index included (scope 'all', the "anywhere in the state"). The property
 * runs use 'world' so that they go on to check durations and perception; the strict 'all' form is
 * its own test, which names any NaN or Infinity a system keeps (for example as a sentinel).
 */
export function assertSimFinite(sim: Simulation, scope: 'world' | 'all' = 'all'): void {
  assertFiniteState(sim.world, scope === 'all' ? systemsOf(sim) : { time: sim.ctx.time }, `at t=${sim.time} s (step ${sim.stepIndex})`);
}
