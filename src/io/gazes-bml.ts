import type { GazeEvent } from '../sim/events/gaze-event';
import { xmlEscape } from './xml-escape';

/** The BML 1.0 namespace (Behavior Markup Language, bml-initiative.org). */
export const BML_NAMESPACE = 'http://www.bml-initiative.org/bml/bml-1.0';

/** The gaze fields the BML export reads (a GazeEvent or a trace gaze). */
export type BmlGaze = Pick<GazeEvent, 'id' | 'agent' | 'start' | 'end' | 'direction' | 'targetId' | 'targetKind' | 'bearingDeg' | 'targetPoint'>;

/** A subject's sampled track (a trace track): times seconds, positions metres, body yaw radians. */
export interface BmlTrack {
  agent: number;
  t: readonly number[];
  x: readonly number[];
  y: readonly number[];
  bodyYaw: readonly number[];
}

/** Realisation limits used to pick the influence and the ready time (config.realisation). */
export interface BmlLimits {
  eyes: { yawRangeDeg: number; peakSpeedDegS: number };
  head: { yawRangeDeg: number; peakSpeedDegS: number };
}

export interface BmlOptions {
  /** One <bml> block per subject (default) or one per gaze. */
  blocks?: 'agent' | 'gaze';
  /** Sampled tracks: give the subject's position and facing at a gaze's start, for offset angles. */
  tracks?: readonly BmlTrack[];
  limits?: BmlLimits;
  /** Scene and seed written as attributes of the root element. */
  scene?: string;
  seed?: number;
}

/** Eye height assumed for pitch angles when the track has none, metres (the World's default person eye height). */
export const BML_EYE_HEIGHT_M = 1.62;
/**
 * Offsets used for relative directions when no track gives the subject's pose (degrees):
 * our assumption. Ground about 30 degrees down (the ground some 2.8 m ahead from eye height),
 * left and right 45 degrees, the other side of the street 90 degrees.
 */
export const BML_DEFAULT_OFFSETS = { groundDownDeg: 30, sideDeg: 45, otherSideDeg: 90 } as const;

const DEFAULT_LIMITS: BmlLimits = { eyes: { yawRangeDeg: 35, peakSpeedDegS: 360 }, head: { yawRangeDeg: 90, peakSpeedDegS: 100 } };

/** The BML gaze attributes derived from one gaze. */
export interface BmlGazeAttrs {
  id: string;
  target: string;
  influence: 'EYES' | 'HEAD' | 'SHOULDER';
  offsetDirection: 'LEFT' | 'RIGHT' | 'DOWN' | 'UP' | null;
  offsetAngle: number | null;
  start: number;
  ready: number;
  relax: number;
  end: number;
}

/** Character id of a subject in BML: `agent-<uid>`. */
export function characterId(agent: number): string {
  return `agent-${agent}`;
}

function round(x: number, d: number): number {
  const f = 10 ** d;
  const v = Math.round(x * f) / f;
  return Object.is(v, -0) ? 0 : v;
}

function wrapDeg(d: number): number {
  let a = d % 360;
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

/** Index of the last sample at or before t (binary search), or -1. */
function sampleAt(t: readonly number[], time: number): number {
  let lo = 0;
  let hi = t.length - 1;
  if (hi < 0 || t[0]! > time) return t.length > 0 ? 0 : -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid]! <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * The BML attributes of one gaze. Entities are targeted by name (`<kind>-<uid>`, for example
 * `person-17`) without offset. Relative directions (ground, ahead, left, right, otherSide,
 * random) target the point straight ahead of the character (`<characterId>-ahead`) with an
 * offsetDirection (DOWN, LEFT, RIGHT; UP only for a random gaze above eye level) and an
 * offsetAngle in degrees, computed from the gaze point and the subject's pose when a track is
 * given, else BML_DEFAULT_OFFSETS. Influence: EYES within the eyes' yaw range, HEAD within eyes
 * plus head, SHOULDER beyond. `ready` = start + shift time at the peak speed (at most half the
 * gaze), `relax` = `end`: the next gaze takes over at once.
 */
export function bmlGazeAttrs(g: BmlGaze, track: BmlTrack | undefined, limits: BmlLimits = DEFAULT_LIMITS): BmlGazeAttrs {
  let yawDeg: number | null = null;
  let pitchDeg: number | null = null;
  if (track && track.t.length > 0) {
    const i = sampleAt(track.t, g.start);
    const dx = g.targetPoint[0] - track.x[i]!;
    const dy = g.targetPoint[1] - track.y[i]!;
    const dist = Math.hypot(dx, dy);
    if (dist > 1e-6) {
      yawDeg = wrapDeg((Math.atan2(dy, dx) - track.bodyYaw[i]!) * (180 / Math.PI));
      pitchDeg = Math.atan2(g.targetPoint[2] - BML_EYE_HEIGHT_M, dist) * (180 / Math.PI);
    }
  }
  let target: string;
  let dir: BmlGazeAttrs['offsetDirection'] = null;
  let angle: number | null = null;
  let magnitude: number;
  if (g.direction === 'entity' && g.targetId !== null) {
    target = `${g.targetKind ?? 'entity'}-${g.targetId}`;
    magnitude = Math.max(Math.abs(g.bearingDeg ?? yawDeg ?? 0), Math.abs(pitchDeg ?? 0));
  } else {
    target = `${characterId(g.agent)}-ahead`;
    switch (g.direction) {
      case 'ground':
        dir = 'DOWN';
        angle = pitchDeg !== null && pitchDeg < 0 ? -pitchDeg : BML_DEFAULT_OFFSETS.groundDownDeg;
        break;
      case 'left':
        dir = 'LEFT';
        angle = yawDeg !== null && yawDeg > 0 ? yawDeg : BML_DEFAULT_OFFSETS.sideDeg;
        break;
      case 'right':
        dir = 'RIGHT';
        angle = yawDeg !== null && yawDeg < 0 ? -yawDeg : BML_DEFAULT_OFFSETS.sideDeg;
        break;
      case 'otherSide':
        dir = yawDeg !== null && yawDeg < 0 ? 'RIGHT' : 'LEFT';
        angle = yawDeg !== null ? Math.abs(yawDeg) : BML_DEFAULT_OFFSETS.otherSideDeg;
        break;
      case 'random':
        if (yawDeg !== null && pitchDeg !== null) {
          if (Math.abs(yawDeg) >= Math.abs(pitchDeg)) {
            dir = yawDeg >= 0 ? 'LEFT' : 'RIGHT';
            angle = Math.abs(yawDeg);
          } else {
            dir = pitchDeg < 0 ? 'DOWN' : 'UP';
            angle = Math.abs(pitchDeg);
          }
        }
        break;
      default:
        break; // ahead (and none): straight ahead, no offset
    }
    magnitude = angle ?? 0;
  }
  if (angle !== null) angle = round(angle, 1);
  const influence: BmlGazeAttrs['influence'] =
    magnitude <= limits.eyes.yawRangeDeg ? 'EYES' : magnitude <= limits.eyes.yawRangeDeg + limits.head.yawRangeDeg ? 'HEAD' : 'SHOULDER';
  const speed = influence === 'EYES' ? limits.eyes.peakSpeedDegS : limits.head.peakSpeedDegS;
  const dur = Math.max(0, g.end - g.start);
  const shift = Math.min(speed > 0 ? magnitude / speed : 0, dur / 2);
  const start = round(g.start, 3);
  const end = round(g.end, 3);
  const ready = Math.min(end, round(g.start + shift, 3));
  return { id: `gaze-${g.id}`, target, influence, offsetDirection: dir, offsetAngle: angle, start, ready, relax: end, end };
}

/** The <gaze .../> element of one gaze (every attribute XML-escaped). */
export function bmlGazeElement(a: BmlGazeAttrs): string {
  const attrs: [string, string][] = [['id', a.id], ['target', a.target], ['influence', a.influence]];
  if (a.offsetDirection !== null && a.offsetAngle !== null) attrs.push(['offsetDirection', a.offsetDirection], ['offsetAngle', String(a.offsetAngle)]);
  attrs.push(['start', String(a.start)], ['ready', String(a.ready)], ['relax', String(a.relax)], ['end', String(a.end)]);
  return `<gaze ${attrs.map(([k, v]) => `${k}="${xmlEscape(v)}"`).join(' ')}/>`;
}

/**
 * The gazes as one XML document of BML 1.0 blocks, in text pieces (for chunked Blob building).
 * The root element `<bmlTrace>` (no namespace, ours) holds one
 * `<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id characterId>` per subject (gazes in
 * start order) or, with blocks 'gaze', one per gaze (composition MERGE). Times are seconds from
 * the start of the run, so every block is meant to be scheduled at the run's start.
 */
export function* gazesBmlParts(gazes: readonly BmlGaze[], options: BmlOptions = {}): Generator<string> {
  const limits = options.limits ?? DEFAULT_LIMITS;
  const tracks = new Map<number, BmlTrack>();
  for (const tr of options.tracks ?? []) tracks.set(tr.agent, tr);
  const rootAttrs: string[] = [];
  if (options.scene !== undefined) rootAttrs.push(`scene="${xmlEscape(options.scene)}"`);
  if (options.seed !== undefined) rootAttrs.push(`seed="${xmlEscape(String(options.seed))}"`);
  yield '<?xml version="1.0" encoding="UTF-8"?>\n';
  yield '<!-- Idle Gaze Sandbox: gazes as BML 1.0. Times in seconds from the start of the run. Targets: entities as <kind>-<uid>; relative directions as <characterId>-ahead with offsetDirection and offsetAngle (degrees). -->\n';
  yield `<bmlTrace${rootAttrs.length ? ` ${rootAttrs.join(' ')}` : ''}>\n`;
  const sorted = [...gazes].sort((a, b) => a.agent - b.agent || a.start - b.start || a.id - b.id);
  if ((options.blocks ?? 'agent') === 'gaze') {
    for (const g of [...gazes].sort((a, b) => a.start - b.start || a.id - b.id)) {
      const c = xmlEscape(characterId(g.agent));
      yield `  <bml xmlns="${BML_NAMESPACE}" id="bml-gaze-${g.id}" characterId="${c}" composition="MERGE">\n    ${bmlGazeElement(bmlGazeAttrs(g, tracks.get(g.agent), limits))}\n  </bml>\n`;
    }
  } else {
    let i = 0;
    while (i < sorted.length) {
      const agent = sorted[i]!.agent;
      const c = xmlEscape(characterId(agent));
      yield `  <bml xmlns="${BML_NAMESPACE}" id="bml-${c}" characterId="${c}">\n`;
      for (; i < sorted.length && sorted[i]!.agent === agent; i++) {
        yield `    ${bmlGazeElement(bmlGazeAttrs(sorted[i]!, tracks.get(agent), limits))}\n`;
      }
      yield '  </bml>\n';
    }
  }
  yield '</bmlTrace>\n';
}

/** The whole BML document as one string (small exports and tests). */
export function gazesBml(gazes: readonly BmlGaze[], options: BmlOptions = {}): string {
  let s = '';
  for (const p of gazesBmlParts(gazes, options)) s += p;
  return s;
}
