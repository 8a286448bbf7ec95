import { ENTITY_KINDS, Gender, Kind, type EntityKindName } from '../sim/world/entity-kind';
import { Flag, type EntitySpec } from '../sim/world/world';

/**
 * What a host tells the library about the people and objects of its own world, in the
 * simulation's ground frame: (x, y) in metres on the ground, heights above it, facing in radians
 * counter-clockwise from +x seen from above (positive turns left). Validated here, with errors
 * that name the field, the value and what was expected.
 */

/** A point or a vector on the ground, metres (or metres per second). */
export interface GroundVector {
  x: number;
  y: number;
}

/** A person of the host's world. */
export interface PersonSpec {
  /** The host's name for the person, unique among the registered entities. Its random draws are named by it. */
  id: string;
  position: GroundVector;
  /** Metres per second (default at rest). */
  velocity?: GroundVector;
  /** Body (legs) facing, radians (default 0, toward +x). */
  facing?: number;
  /** 'female' or 'male' (the street's categories compare genders); default neither. */
  gender?: 'female' | 'male';
  /** Whether the idle-gaze model drives this person (default true); others look ahead along their facing. */
  subject?: boolean;
  /** Height of the top of the head, metres (default 1.75). */
  height?: number;
  /** Eye height, metres: the point others look at (default height - 0.13). */
  eyeHeight?: number;
  /** Footprint radius, metres (default 0.25). */
  radius?: number;
  /** Seated (a phone it carries is then held lower); default false. */
  seated?: boolean;
  /** On the far side of the road (the street report's "other side"); default false. */
  farSide?: boolean;
}

/** Object kinds a host can register (every entity kind but person). */
export type ObjectKind = Exclude<EntityKindName, 'person'>;

/** An object of the host's world (shop, lamp, car, phone...). */
export interface ObjectSpec {
  id: string;
  kind: ObjectKind;
  /** Where it is; for an owned object without a position, it follows its owner (a phone at the chest, a bag at the side). */
  position?: GroundVector;
  velocity?: GroundVector;
  /** Orientation, radians (default 0). */
  facing?: number;
  /** Footprint of a box along and across its facing, metres; without them the object is round. */
  length?: number;
  width?: number;
  /** Footprint radius, metres (default half the larger of length and width, else 0.5). */
  radius?: number;
  /** Height of its top, metres (default 1). */
  height?: number;
  /** Height of the point people look at, metres (default half the height). */
  lookHeight?: number;
  /** id of the person who owns it (its own phone or bag). */
  owner?: string;
  /** It can move (default: cars, buses, phones and bags, or anything given a velocity or an owner). */
  moving?: boolean;
  farSide?: boolean;
  /** Whether people can perceive it (default true; false for decorative geometry). */
  perceivable?: boolean;
}

/** What a host writes each frame about a registered entity (any subset). */
export interface EntityUpdate {
  position?: GroundVector;
  velocity?: GroundVector;
  facing?: number;
  /** People: height of the head's top and eye height, metres; objects: height and look height. */
  height?: number;
  eyeHeight?: number;
  seated?: boolean;
  farSide?: boolean;
}

/** Default eye height below the top of the head, metres (the built-in scenes' pedestrians.body.eyeBelowTopM). */
export const EYE_BELOW_TOP_M = 0.13;

/** Thrown for a bad entity description: names the field, the value and what was expected. */
export class HostInputError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'HostInputError';
  }
}

function show(v: unknown): string {
  return typeof v === 'string' ? JSON.stringify(v) : typeof v === 'number' || typeof v === 'boolean' || v === null || v === undefined ? String(v) : JSON.stringify(v) ?? String(v);
}

export function finiteNumber(where: string, field: string, v: unknown, what: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new HostInputError(`${where}: ${field} = ${show(v)}; expected a finite number (${what})`);
  return v;
}

function positive(where: string, field: string, v: unknown, what: string): number {
  const n = finiteNumber(where, field, v, what);
  if (!(n > 0)) throw new HostInputError(`${where}: ${field} = ${show(v)}; expected a number above 0 (${what})`);
  return n;
}

export function groundVector(where: string, field: string, v: unknown, unit: string): GroundVector {
  if (v === null || typeof v !== 'object') throw new HostInputError(`${where}: ${field} = ${show(v)}; expected an object { x, y } in ${unit}`);
  const o = v as Record<string, unknown>;
  return { x: finiteNumber(where, `${field}.x`, o.x, unit), y: finiteNumber(where, `${field}.y`, o.y, unit) };
}

export function entityId(where: string, v: unknown): string {
  if (typeof v !== 'string' || v.length === 0) throw new HostInputError(`${where}: id = ${show(v)}; expected a non-empty string`);
  return v;
}

/** The world entity of a person spec (`flags` beyond active and person). */
export function personEntity(spec: PersonSpec): EntitySpec {
  const where = `addPerson(${show(spec?.id)})`;
  const id = entityId(where, spec?.id);
  const pos = groundVector(where, 'position', spec.position, 'metres');
  const vel = spec.velocity === undefined ? { x: 0, y: 0 } : groundVector(where, 'velocity', spec.velocity, 'metres per second');
  const height = spec.height === undefined ? 1.75 : positive(where, 'height', spec.height, 'metres');
  const lookH = spec.eyeHeight === undefined ? height - EYE_BELOW_TOP_M : positive(where, 'eyeHeight', spec.eyeHeight, 'metres');
  if (spec.gender !== undefined && spec.gender !== 'female' && spec.gender !== 'male') throw new HostInputError(`${where}: gender = ${show(spec.gender)}; expected "female" or "male"`);
  const subject = spec.subject ?? true;
  return {
    kind: Kind.person, x: pos.x, y: pos.y, vx: vel.x, vy: vel.y,
    yaw: spec.facing === undefined ? 0 : finiteNumber(where, 'facing', spec.facing, 'radians'),
    gender: spec.gender === 'female' ? Gender.female : spec.gender === 'male' ? Gender.male : Gender.none,
    radius: spec.radius === undefined ? 0.25 : positive(where, 'radius', spec.radius, 'metres'),
    height, lookH,
    flags: Flag.moving | (subject ? Flag.subject : 0) | (spec.farSide ? Flag.farSide : 0),
    streamKey: id,
  };
}

const MOVING_KINDS: ReadonlySet<number> = new Set([Kind.car, Kind.bus, Kind.phone, Kind.bag]);

/** The world entity of an object spec; `ownerSlot` is the owner's slot (-1 for none), `at` the position to use when the spec has none. */
export function objectEntity(spec: ObjectSpec, ownerSlot: number, at: GroundVector | null): EntitySpec {
  const where = `addObject(${show(spec?.id)})`;
  const id = entityId(where, spec?.id);
  const k = (ENTITY_KINDS as readonly string[]).indexOf(spec.kind);
  if (k < 0 || k === Kind.person) throw new HostInputError(`${where}: kind = ${show(spec.kind)}; expected one of ${ENTITY_KINDS.filter((n) => n !== 'person').join(', ')} (people are added with addPerson)`);
  const pos = spec.position !== undefined ? groundVector(where, 'position', spec.position, 'metres') : at;
  if (pos === null) throw new HostInputError(`${where}: position = undefined; expected { x, y } in metres (only an object with an owner may leave it out)`);
  const vel = spec.velocity === undefined ? { x: 0, y: 0 } : groundVector(where, 'velocity', spec.velocity, 'metres per second');
  const box = spec.length !== undefined || spec.width !== undefined;
  const length = spec.length === undefined ? 0 : positive(where, 'length', spec.length, 'metres');
  const width = spec.width === undefined ? 0 : positive(where, 'width', spec.width, 'metres');
  const height = spec.height === undefined ? 1 : positive(where, 'height', spec.height, 'metres');
  const moving = spec.moving ?? (MOVING_KINDS.has(k) || spec.velocity !== undefined || ownerSlot >= 0);
  return {
    kind: k, x: pos.x, y: pos.y, vx: vel.x, vy: vel.y,
    yaw: spec.facing === undefined ? 0 : finiteNumber(where, 'facing', spec.facing, 'radians'),
    radius: spec.radius !== undefined ? positive(where, 'radius', spec.radius, 'metres') : box ? Math.max(length, width) / 2 : 0.5,
    halfLength: length / 2, halfWidth: width / 2,
    height,
    lookH: spec.lookHeight === undefined ? height / 2 : finiteNumber(where, 'lookHeight', spec.lookHeight, 'metres'),
    owner: ownerSlot,
    flags: (moving ? Flag.moving : 0) | (spec.farSide ? Flag.farSide : 0) | (spec.perceivable === false ? Flag.unperceivable : 0),
    streamKey: id,
  };
}
