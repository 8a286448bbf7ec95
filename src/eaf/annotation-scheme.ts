import { ZONE_NAMES, type ZoneName } from '../sim/config/config-schema';
import { TABLE2_ALL_ROWS, type Table1Type, type Table2AnyRow } from '../observe/observed-tables';

/**
 * The annotation scheme (docs/annotation-scheme.md): how a researcher codes a video of people
 * idling in public the paper's way, in ELAN. Every subject's tiers carry PARTICIPANT = the
 * subject's id and a LINGUISTIC_TYPE_REF naming what they hold; the values of the coded tiers
 * come from controlled vocabularies. The export writes this scheme, `observe` reads it, and the
 * ELAN templates (data/annotation/*.etf) are generated from it.
 */

export type Situation = 'waiting' | 'walking';

/** The linguistic types of the scheme (LINGUISTIC_TYPE_REF of a subject's tiers). */
export const TIER_TYPE = {
  /** One annotation spanning the time the subject was observed (free text). */
  observation: 'observation',
  /** One annotation per gaze: a Table 2 row (walking) or a Table 1 cell or a direction (waiting). */
  gazeTarget: 'gaze-target',
  /** Optional, on a tier whose parent is the gaze-target tier: which target (free text, e.g. person-17), for distinct targets and shifts. */
  gazeTargetId: 'gaze-target-id',
  /** Waiting: one annotation per interval a potential target is present; several tiers when targets overlap. */
  potentialTarget: 'potential-target',
  eyes: 'eyes',
  head: 'head',
  torso: 'torso',
  eyelids: 'eyelids',
  eyesMovement: 'eyes-movement',
  headMovement: 'head-movement',
  torsoMovement: 'torso-movement',
} as const;
export type TierType = (typeof TIER_TYPE)[keyof typeof TIER_TYPE];
export const TIER_TYPES: readonly TierType[] = Object.values(TIER_TYPE);

/** HEADER PROPERTY names the export writes and `observe` reads. */
export const SCHEME_PROPERTY = {
  situation: 'idle-gaze:situation',
  scene: 'idle-gaze:scene',
  seed: 'idle-gaze:seed',
  /** The observing camera's ground position, "x y" in metres of the scene. */
  camera: 'idle-gaze:camera',
} as const;

/** A controlled vocabulary: id, what it is for, and its entries. */
export interface Vocabulary {
  id: string;
  description: string;
  entries: readonly { value: string; description: string }[];
}

/** The gaze-target value of each Table 2 row (walking). */
export const ROW_VALUE: Record<Table2AnyRow, string> = {
  sameGender: 'same-gender',
  oppositeGender: 'opposite-gender',
  shops: 'shops',
  cars: 'cars',
  ground: 'ground',
  camera: 'camera',
  otherSide: 'other-side',
  unknown: 'unknown',
};
const ROW_OF_VALUE = new Map<string, Table2AnyRow>(TABLE2_ALL_ROWS.map((r) => [ROW_VALUE[r], r]));

const ROW_DESCRIPTION: Record<Table2AnyRow, string> = {
  sameGender: 'a person of the subject\'s gender',
  oppositeGender: 'a person of the other gender',
  shops: 'a shop (window, door, sign) on the subject\'s side',
  cars: 'a car or bus coming up the street or passing',
  ground: 'the ground ahead',
  camera: 'the camera (left out of the shares)',
  otherSide: 'anything on the other side of the street',
  unknown: 'anything else (lamps, pickets, the sky, straight ahead)',
};

/** Fallback directions a waiting subject looks along when not at a target (relative to its body). */
export const WAITING_DIRECTIONS = ['ground', 'ahead', 'left', 'right', 'down-left', 'down-right'] as const;
export type WaitingDirection = (typeof WAITING_DIRECTIONS)[number];
const DIRECTION_DESCRIPTION: Record<WaitingDirection, string> = {
  ground: 'down at the ground ahead',
  ahead: 'straight ahead, at no target',
  left: 'to the left, at no target',
  right: 'to the right, at no target',
  'down-left': 'down to the left',
  'down-right': 'down to the right',
};

/** The Table 1 cell value `<zone>-<object|person>`. */
export function cellValue(zone: ZoneName, type: Table1Type): string {
  return `${zone}-${type}`;
}

/** The zone and type of a cell value, or null. */
export function parseCellValue(v: string): { zone: ZoneName; type: Table1Type } | null {
  const m = /^(intimate|personal|social|public|extra)-(object|person)$/.exec(v);
  return m ? { zone: m[1] as ZoneName, type: m[2] as Table1Type } : null;
}

/** The Table 2 row of a walking gaze-target value, or null. */
export function rowOfValue(v: string): Table2AnyRow | null {
  return ROW_OF_VALUE.get(v) ?? null;
}

const ZONE_DESCRIPTION: Record<ZoneName, string> = {
  intimate: 'under 0.45 m',
  personal: '0.45-1.2 m',
  social: '1.2-3.6 m',
  public: '3.6-7.6 m',
  extra: 'beyond 7.6 m',
};
const cellEntries = () => ZONE_NAMES.flatMap((z) => (['object', 'person'] as const).map((t) => ({ value: cellValue(z, t), description: `${t === 'object' ? 'an object' : 'a person'} in the ${z} zone (${ZONE_DESCRIPTION[z]})` })));

const NINE = ['up', 'center', 'down'].flatMap((v) => ['left', 'center', 'right'].map((h) => `${v}-${h}`));

/** The vocabularies of one situation's scheme, by id. */
export function vocabularies(situation: Situation): Vocabulary[] {
  const gaze: Vocabulary =
    situation === 'walking'
      ? { id: 'gaze-target', description: 'Where the subject looks while walking: the rows of the paper\'s Table 2', entries: TABLE2_ALL_ROWS.map((r) => ({ value: ROW_VALUE[r], description: ROW_DESCRIPTION[r] })) }
      : {
        id: 'gaze-target',
        description: 'Where the subject looks while waiting: a target by proxemic zone and object/person (the paper\'s Table 1), or a direction',
        entries: [...cellEntries(), ...WAITING_DIRECTIONS.map((d) => ({ value: d, description: DIRECTION_DESCRIPTION[d] }))],
      };
  const out: Vocabulary[] = [gaze];
  if (situation === 'waiting') out.push({ id: 'potential-target', description: 'A potential target present around the subject, by proxemic zone and object/person', entries: cellEntries() });
  out.push(
    { id: 'direction', description: 'Eye direction relative to the head, or head orientation relative to the torso: vertical-horizontal', entries: NINE.map((v) => ({ value: v, description: v.replace('-', ', ') })) },
    { id: 'torso', description: 'Torso facing relative to the line to the camera', entries: [{ value: 'left', description: 'turned to the subject\'s left of the camera' }, { value: 'forward', description: 'toward the camera' }, { value: 'right', description: 'turned to the subject\'s right of the camera' }] },
    { id: 'eyelids', description: 'Eyelids state (an annotation while closed)', entries: [{ value: 'closed', description: 'eyelids closed' }] },
    { id: 'movement-speed', description: 'Speed of a movement of the eyes, the head or the torso', entries: ['slow', 'neutral', 'fast'].map((v) => ({ value: v, description: `a ${v} movement` })) },
  );
  return out;
}

/** The values allowed on tiers of a linguistic type in a situation (null: free text). */
export function allowedValues(type: TierType, situation: Situation): ReadonlySet<string> | null {
  const cv = LINGUISTIC_TYPES.find((t) => t.id === type)?.cv ?? null;
  if (cv === null) return null;
  const v = vocabularies(situation).find((x) => x.id === cv);
  return v ? new Set(v.entries.map((e) => e.value)) : new Set();
}

/** The linguistic types the scheme defines: the CV each uses, and the one dependent type. */
export const LINGUISTIC_TYPES: readonly { id: TierType; cv: string | null; symbolicAssociation: boolean; situations: readonly Situation[] }[] = [
  { id: TIER_TYPE.observation, cv: null, symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.gazeTarget, cv: 'gaze-target', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.gazeTargetId, cv: null, symbolicAssociation: true, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.potentialTarget, cv: 'potential-target', symbolicAssociation: false, situations: ['waiting'] },
  { id: TIER_TYPE.eyes, cv: 'direction', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.head, cv: 'direction', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.torso, cv: 'torso', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.eyelids, cv: 'eyelids', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.eyesMovement, cv: 'movement-speed', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.headMovement, cv: 'movement-speed', symbolicAssociation: false, situations: ['waiting', 'walking'] },
  { id: TIER_TYPE.torsoMovement, cv: 'movement-speed', symbolicAssociation: false, situations: ['waiting', 'walking'] },
];

/** The tier id of a subject's tier of a type (`gaze-target@17`; a second potential-target tier `potential-target-2@17`). */
export function tierId(type: TierType, participant: string, n = 1): string {
  return `${type}${n > 1 ? `-${n}` : ''}@${participant}`;
}
