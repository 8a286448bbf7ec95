import { roundTo } from '../sim/math/det-math';
import type { BlinkEvent, GazeEvent } from '../sim/events/gaze-event';
import { TRACE_DECIMALS as D, type TraceBlink, type TraceExposure, type TraceGaze, type TracePresence } from './trace-format';

/** Rounds a nullable number, keeping null. */
function rn(v: number | null, decimals: number): number | null {
  return v === null ? null : roundTo(v, decimals);
}

/** A trace copy of a gaze event, numbers rounded to the trace's decimals (deterministic). */
export function roundGaze(g: GazeEvent): TraceGaze {
  return {
    id: g.id,
    agent: g.agent,
    situation: g.situation,
    start: roundTo(g.start, D.time),
    end: roundTo(g.end, D.time),
    plannedS: roundTo(g.plannedS, D.time),
    direction: g.direction,
    targetId: g.targetId,
    targetKind: g.targetKind,
    targetType: g.targetType,
    zone: g.zone,
    area: g.area,
    distanceM: rn(g.distanceM, D.metres),
    bearingDeg: rn(g.bearingDeg, D.degrees),
    farSide: g.farSide,
    reason: g.reason,
    endCause: g.endCause,
    choiceP: rn(g.choiceP, D.probability),
    lookP: rn(g.lookP, D.probability),
    candidates: g.candidates,
    targetPoint: [roundTo(g.targetPoint[0], D.metres), roundTo(g.targetPoint[1], D.metres), roundTo(g.targetPoint[2], D.metres)],
  };
}

/** A trace copy of a blink event, times rounded. */
export function roundBlink(b: BlinkEvent): TraceBlink {
  return { agent: b.agent, start: roundTo(b.start, D.time), end: roundTo(b.end, D.time), cause: b.cause };
}

/** A trace copy of an exposure summary: keys sorted, seconds rounded. */
export function roundExposure(agent: number, time: number, exposureS: Record<string, number>): TraceExposure {
  const out: Record<string, number> = {};
  for (const k of Object.keys(exposureS).sort()) out[k] = roundTo(exposureS[k]!, D.time);
  return { agent, time: roundTo(time, D.time), exposureS: out };
}

/** A trace copy of a presence interval, times rounded. */
export function roundPresence(agent: number, type: string, start: number, end: number): TracePresence {
  return { agent, type, start: roundTo(start, D.time), end: roundTo(end, D.time) };
}
