import type { ZoneName } from '../config/config-schema';
import type { EntityKindName } from '../world/entity-kind';
import type { GazeModeName } from '../world/world';

/** Why a gaze started: the decision step chose it, the fallback produced it, or watchfulness cut the previous gaze for it. */
export type GazeReason = 'choice' | 'fallback' | 'interrupted';
/** Why a gaze ended: its duration elapsed, watchfulness cut it, its target left perception or the scene, or the subject left. */
export type GazeEndCause = 'elapsed' | 'interrupted' | 'lost' | 'subject-left' | 'run-end';
export type Situation = 'waiting' | 'walking';
export type AttentionArea = 1 | 2 | 3;

/**
 * One gaze of one subject, as observers and traces see it. Times are simulated seconds; `end`
 * is the planned end while the gaze runs and the actual end once `gaze-end` has been emitted.
 */
export interface GazeEvent {
  /** Sequential id of the gaze in this run (deterministic). */
  id: number;
  /** uid of the subject. */
  agent: number;
  situation: Situation;
  start: number;
  end: number;
  /** Planned duration drawn at decision time, seconds. */
  plannedS: number;
  /** `entity` for a target, else the fallback direction (ground, ahead, left, right, otherSide) or `random`. */
  direction: GazeModeName;
  /** uid of the target entity, or null for a direction. */
  targetId: number | null;
  targetKind: EntityKindName | null;
  /**
   * Decision-table type: waiting `<zone>.object|person` (for example `social.person`), walking one of
   * sameGender, oppositeGender, shops, cars, other; for a direction, the direction's name.
   */
  targetType: string;
  zone: ZoneName | null;
  area: AttentionArea | null;
  /** Distance to the target at decision time, metres (null for a direction). */
  distanceM: number | null;
  /** Bearing of the target from the subject's body facing at decision time, degrees, positive to the left (null for a direction). */
  bearingDeg: number | null;
  /** The target is on the far side of the road (for the report's "other side" row). */
  farSide: boolean;
  reason: GazeReason;
  endCause: GazeEndCause | null;
  /** Choice probability of the picked target among the potential targets (normalised), or null. */
  choiceP: number | null;
  /** Look probability applied to the picked target, or null. */
  lookP: number | null;
  /** Number of potential targets at decision time. */
  candidates: number;
  /** World point looked at, at decision time: [x, y, h] metres (for a direction, a point along it). */
  targetPoint: [number, number, number];
}

/** A copy of `g` with its own targetPoint (what events and inspections hand out; the behaviour reuses its records). */
export function copyGaze(g: GazeEvent): GazeEvent {
  return { ...g, targetPoint: [g.targetPoint[0], g.targetPoint[1], g.targetPoint[2]] };
}

export type BlinkCause = 'gaze-shift' | 'spontaneous';

/** One blink of one person: lids closing at `start`, open again at `end`, simulated seconds. */
export interface BlinkEvent {
  agent: number;
  start: number;
  end: number;
  cause: BlinkCause;
}

/** Everything observers are told about, in the order it happens. */
export type SimEvent =
  | { type: 'gaze-start'; gaze: GazeEvent }
  | { type: 'gaze-end'; gaze: GazeEvent }
  | { type: 'blink'; blink: BlinkEvent }
  | { type: 'spawn'; uid: number; slot: number; time: number }
  | { type: 'despawn'; uid: number; slot: number; time: number }
  /**
   * Exposure of one subject, emitted when it leaves the scene and at `finish()`: seconds during
   * which entities of each decision-table type were present (perceived) around it, keyed like
   * GazeEvent.targetType (for example `social.person`), for the report's Table 1.
   */
  | { type: 'exposure'; agent: number; time: number; exposureS: Record<string, number> }
  /**
   * One interval, simulated seconds, during which a target of decision-table type `key` was
   * present around a subject in the sense of its exposure (above): emitted when the interval
   * closes, so that a subject's exposure summary is the sum of its intervals. Annotation exports
   * (ELAN's potential-target tiers) need the intervals, not only their sums.
   */
  | { type: 'presence'; agent: number; key: string; start: number; end: number };
