import type { SimEvent } from '../sim/events/gaze-event';

/** Codes of the reason of a subject's current gaze, for colouring its gaze line. */
export const ReasonCode = { unknown: 0, choice: 1, fallback: 2, interrupted: 3 } as const;

/**
 * Keeps, per subject uid, the reason of its current gaze (chosen target, fallback, or
 * interrupted: the gaze that replaced one cut short by watchfulness), read from the
 * simulation's gaze events. Feed it every event with `onEvent`; `reasonOf(uid)` is a map lookup.
 */
export class GazeReasonTracker {
  private readonly reasons = new Map<number, number>();

  onEvent(e: SimEvent): void {
    if (e.type === 'gaze-start') {
      const r = e.gaze.reason;
      this.reasons.set(e.gaze.agent, r === 'choice' ? ReasonCode.choice : r === 'fallback' ? ReasonCode.fallback : ReasonCode.interrupted);
    } else if (e.type === 'despawn') {
      this.reasons.delete(e.uid);
    }
  }

  reasonOf(uid: number): number {
    return this.reasons.get(uid) ?? ReasonCode.unknown;
  }

  clear(): void {
    this.reasons.clear();
  }
}
