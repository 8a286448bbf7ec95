import { ZONE_NAMES, type SimConfig } from '../config/config-schema';
import { KIND_COUNT, Kind, WALKING_CATEGORIES, walkingCategoryOf } from '../world/entity-kind';
import type { Situation } from '../events/gaze-event';

// Local bindings for the per-entity classification (tsx, used by the CLI, turns cross-module reads into getters).
const PERSON = Kind.person;
const walkingCategoryL = walkingCategoryOf;

/**
 * The paper's decision tables (Section 4) as flat arrays indexed by target type: Choice
 * Probability, Look Probability, Minimum and Maximum Duration (seconds), plus the observed
 * average (seconds) used by the triangular draw.
 * - Waiting (Study 1): a type is (proxemic zone x {object, person}), index zone * 2 + (person ? 1 : 0),
 *   named `<zone>.object|person` (for example `social.person`).
 * - Walking (Study 2): the five categories sameGender, oppositeGender, shops, cars, other
 *   (walkingCategoryOf in entity-kind.ts); the zone does not matter.
 * Values come from config.waiting.table / config.walking.table (data/defaults.json).
 */
export class DecisionTable {
  readonly names: readonly string[];
  readonly choice: Float64Array;
  readonly look: Float64Array;
  readonly minS: Float64Array;
  readonly maxS: Float64Array;
  readonly avgS: Float64Array;
  /** True for the waiting table (types by zone x person), false for walking (five categories). */
  readonly waiting: boolean;
  /**
   * Walking type of each non-person kind (walkingCategoryOf), for callers that classify many
   * entities in a loop; people are sameGender (0) or oppositeGender (1) by the subject's gender.
   */
  readonly walkingTypeOfKind: Uint8Array;

  constructor(readonly situation: Situation, cfg: SimConfig) {
    this.waiting = situation === 'waiting';
    this.names = this.waiting ? WAITING_TYPE_NAMES : WALKING_CATEGORIES;
    this.walkingTypeOfKind = new Uint8Array(KIND_COUNT);
    for (let k = 0; k < KIND_COUNT; k++) this.walkingTypeOfKind[k] = walkingCategoryOf(k, 0, 0);
    const n = this.names.length;
    this.choice = new Float64Array(n);
    this.look = new Float64Array(n);
    this.minS = new Float64Array(n);
    this.maxS = new Float64Array(n);
    this.avgS = new Float64Array(n);
    for (let t = 0; t < n; t++) {
      const row = situation === 'waiting'
        ? cfg.waiting.table[ZONE_NAMES[t >> 1]!][(t & 1) === 1 ? 'person' : 'object']
        : cfg.walking.table[WALKING_CATEGORIES[t]!];
      this.choice[t] = row.choice;
      this.look[t] = row.look;
      this.minS[t] = row.minS;
      this.maxS[t] = row.maxS;
      this.avgS[t] = row.avgS;
    }
  }

  /** Number of target types of the situation (10 waiting, 5 walking). */
  get size(): number {
    return this.names.length;
  }

  /**
   * Type index of an entity of `kind` (and `gender`) in `zone` (Zone index, >= 0) as seen by a
   * subject of `subjectGender`.
   */
  typeOf(zone: number, kind: number, gender: number, subjectGender: number): number {
    if (this.waiting) return zone * 2 + (kind === PERSON ? 1 : 0);
    return walkingCategoryL(kind, gender, subjectGender);
  }
}

/** Waiting type names in index order: intimate.object, intimate.person, personal.object, ... */
export const WAITING_TYPE_NAMES: readonly string[] = ZONE_NAMES.flatMap((z) => [`${z}.object`, `${z}.person`]);

/** Waiting type index of a zone (0 intimate .. 4 extra) and person/object (DecisionTable.typeOf inlines it). */
export function waitingTypeIndex(zone: number, isPerson: boolean): number {
  return zone * 2 + (isPerson ? 1 : 0);
}
