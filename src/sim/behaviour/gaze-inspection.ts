import type { SimConfig, ZoneName } from '../config/config-schema';
import type { AttentionArea, GazeEvent, Situation } from '../events/gaze-event';
import type { EntityKindName } from '../world/entity-kind';
import type { GazeModeName } from '../world/world';

/**
 * What IdleGazeSystem.inspect returns for one agent: plain data (JSON-safe) for the browser
 * inspector. Times are simulated seconds, distances metres, speeds metres per second.
 */
export interface GazeInspection {
  uid: number;
  slot: number;
  role: 'subject' | 'ambient';
  situation: Situation;
  behaviour: SimConfig['behaviour'];
  profile: { personality: 'extrovert' | 'introvert'; glanceStyle: 'short' | 'long'; gender: 'female' | 'male' | 'none' };
  /** The running gaze (a copy), or null between gazes. */
  gaze: GazeEvent | null;
  /** Seconds left of the running gaze's planned duration (0 if none). */
  remainingS: number;
  /** Simulated time of the agent's next behaviour tick. */
  nextTickS: number;
  /** Everything perceived now, ascending slot; `potential` marks the paper's potential targets. */
  targets: {
    uid: number;
    kind: EntityKindName;
    type: string;
    zone: ZoneName;
    area: AttentionArea;
    distanceM: number;
    closingMps: number;
    approaching: boolean;
    potential: boolean;
    /** A potential target excluded by memory. */
    remembered: boolean;
    /** Normalised choice probability if a decision were taken now (0 if not eligible). */
    choiceP: number;
    lookP: number;
  }[];
  /** Remembered target uids and the time until which each is excluded. */
  memory: { uid: number; until: number }[];
  /** The last decisions (oldest first). */
  decisions: {
    time: number;
    targetId: number | null;
    targetType: string | null;
    choiceP: number | null;
    lookP: number | null;
    /** The picked target's look was declined (the gaze went to a fallback direction). */
    declined: boolean;
    /** A look at a newcomer after watchfulness cut the previous gaze. */
    interrupted: boolean;
    /** What the subject looked at as a result. */
    result: GazeModeName;
    candidates: number;
  }[];
}
