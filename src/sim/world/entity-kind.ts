/**
 * The kinds of entity in a scene. A kind decides how the decision tables classify an entity:
 * waiting uses person vs object; walking uses the five categories of the paper (Section 4).
 * The numeric codes are stored in the world's `kind` array; names appear in data and traces.
 */
export const ENTITY_KINDS = [
  'person',
  'shop',
  'lamp',
  'picket',
  'car',
  'bus',
  'bench',
  'sign',
  'bin',
  'shelter',
  'phone',
  'bag',
  'facade',
] as const;

export type EntityKindName = (typeof ENTITY_KINDS)[number];

/** Numeric code of each kind, the index in ENTITY_KINDS. */
export const Kind: { readonly [K in EntityKindName]: number } = Object.fromEntries(
  ENTITY_KINDS.map((name, i) => [name, i]),
) as { [K in EntityKindName]: number };

export const KIND_COUNT = ENTITY_KINDS.length;

/** Walking categories of the paper (Study 2): people by gender relative to the subject, shops, cars, other. */
export const WALKING_CATEGORIES = ['sameGender', 'oppositeGender', 'shops', 'cars', 'other'] as const;
export type WalkingCategory = (typeof WALKING_CATEGORIES)[number];

/** Gender codes stored in the world's `gender` array. */
export const Gender = { none: 0, female: 1, male: 2 } as const;
export type GenderName = 'female' | 'male';

export function isPersonKind(kind: number): boolean {
  return kind === Kind.person;
}

/** Walking category index (into WALKING_CATEGORIES) of an entity seen by a subject of the given gender. */
export function walkingCategoryOf(kind: number, gender: number, subjectGender: number): number {
  if (kind === Kind.person) return gender === subjectGender ? 0 : 1;
  if (kind === Kind.shop) return 2;
  if (kind === Kind.car || kind === Kind.bus) return 3;
  return 4;
}
