/** What the crowd does with an entity each step. */
export const Role = {
  /** Not managed (or not yet seen). */
  none: 0,
  /** A person following a path (route, way to a spot, to a bus door). */
  walker: 1,
  /** A person standing or sitting at a spot. */
  waiter: 2,
  /** A car or a bus in a lane. */
  vehicle: 3,
  /** A phone or bag carried by its owner (`World.owner`). */
  carried: 4,
  /** A static object of the layout. */
  fixed: 5,
} as const;

/** What happens when a walker reaches the end of its path. */
export const PathEnd = {
  /** Leaves the scene (the end of a sidewalk, or the end of the studied stretch). */
  leave: 0,
  /** Starts waiting at its reserved spot. */
  wait: 1,
  /** Boards the bus at the door (leaves the scene). */
  board: 2,
} as const;

/** Which count a person belongs to (so that the spawner keeps each at its target). */
export const Group = {
  /** A passer-by of a flow, or someone who got off a bus. */
  ambient: 0,
  /** A subject (Flag.subject). */
  subject: 1,
  /** A non-subject waiting person. */
  other: 2,
} as const;

/** Bits of a path point's flags. */
export const PointFlag = {
  /** Wait here until no car is near: the next segment crosses the road. */
  crossWait: 1,
  /** Reach this point exactly (no lateral offset; a spot or a door). */
  exact: 2,
} as const;

/** Posture the renderer can read (`CrowdSystem.posture`). */
export const Posture = { stand: 0, sit: 1, walk: 2 } as const;

/** Most points a path holds (routes have up to 6; paths off a bus door add two). */
export const MAX_PATH_POINTS = 8;

/**
 * Per-slot crowd state in flat typed arrays (structure of arrays, indexed by world slot), so that
 * the per-step loops allocate nothing. `uid` holds the world uid the state belongs to: a slot
 * whose world uid differs is stale (the slot was reused) and is treated as unmanaged.
 * Paths are stored per agent in tile coordinates (metres): up to MAX_PATH_POINTS points.
 */
/** Memo key of an empty trig memo slot (radians; far outside the wrapped range [-pi, pi]). */
export const TRIG_UNSET = 1e30;

export class CrowdAgents {
  capacity = 0;
  uid = new Int32Array(0);
  role = new Uint8Array(0);
  pathEnd = new Uint8Array(0);
  posture = new Uint8Array(0);
  /** Group of a person: see Group. */
  group = new Uint8Array(0);
  /** Bus line a waiting person waits for, or the line a bus serves. */
  line = new Int32Array(0);
  /** Tile the entity belongs to. */
  tile = new Int32Array(0);
  /** Flow (tile * flows + flow) that spawned it, -1 if none. */
  flow = new Int32Array(0);
  /** Spot index in the tile's spot table (reserved or occupied), -1 if none. */
  spot = new Int32Array(0);
  /** Slot of the carried phone or bag, -1 if none. */
  carry = new Int32Array(0);
  /** Path points (tile coordinates, metres) and their flags. */
  pathX = new Float64Array(0);
  pathY = new Float64Array(0);
  pathFlags = new Uint8Array(0);
  pathLen = new Uint8Array(0);
  pathIdx = new Uint8Array(0);
  /**
   * Version of the path of a slot: bumped by `reset` and `pushPoint`, so that a change of path
   * (or of `lat`, which is only ever set together with a new path) shows in it. Steering keys its
   * cache of the current target on it and `pathIdx`; code that changes a path otherwise must bump it.
   */
  pathVer = new Int32Array(0);
  /** Lateral offset from the route's centre line, metres (positive to the left of travel). */
  lat = new Float64Array(0);
  /** Extra clearance this person keeps from others beyond contact, metres. */
  comfort = new Float64Array(0);
  /** Simulated time until which a waiter waits, seconds. */
  waitUntil = new Float64Array(0);
  /** Facing a waiter turns toward, radians. */
  restYaw = new Float64Array(0);
  /** Vehicle speed along its lane, m/s (>= 0). */
  speed = new Float64Array(0);
  /** Bus state (see bus-schedule.ts), its timer (s) and its door opening 0 closed .. 1 open. */
  busState = new Uint8Array(0);
  busTimer = new Float64Array(0);
  door = new Float64Array(0);
  /** People still to step off this bus. */
  alightLeft = new Int32Array(0);
  /**
   * Memo of the deterministic cos and sin of a body yaw (radians) by slot: trigCS[2i], trigCS[2i + 1]
   * are dcos and dsin of trigYaw[i] (filled by dsincos) (TRIG_UNSET, a finite value no wrapped yaw takes: none yet;
   * finite so that the state scanner's no-NaN rule holds). The loops that place gaze points and carried
   * objects read the yaw of everyone every step, and a standing or straight-walking person's yaw
   * stays the same from step to step; keyed by the value, so it is right whoever holds the slot.
   */
  trigYaw = new Float64Array(0);
  trigCS = new Float64Array(0);

  grow(n: number): void {
    if (n <= this.capacity) return;
    const cap = Math.max(n, this.capacity * 2, 64);
    const f64 = (a: Float64Array, k = 1) => { const b = new Float64Array(cap * k); b.set(a); return b; };
    const i32 = (a: Int32Array) => { const b = new Int32Array(cap).fill(-1); b.set(a); return b; };
    const u8 = (a: Uint8Array, k = 1) => { const b = new Uint8Array(cap * k); b.set(a); return b; };
    const uid = new Int32Array(cap); uid.set(this.uid); this.uid = uid;
    this.group = u8(this.group); this.line = i32(this.line);
    this.role = u8(this.role); this.pathEnd = u8(this.pathEnd); this.posture = u8(this.posture);
    this.tile = i32(this.tile); this.flow = i32(this.flow); this.spot = i32(this.spot); this.carry = i32(this.carry);
    this.pathX = f64(this.pathX, MAX_PATH_POINTS); this.pathY = f64(this.pathY, MAX_PATH_POINTS);
    this.pathFlags = u8(this.pathFlags, MAX_PATH_POINTS);
    this.pathLen = u8(this.pathLen); this.pathIdx = u8(this.pathIdx);
    const pv = new Int32Array(cap); pv.set(this.pathVer); this.pathVer = pv;
    this.lat = f64(this.lat); this.comfort = f64(this.comfort); this.waitUntil = f64(this.waitUntil); this.restYaw = f64(this.restYaw);
    this.speed = f64(this.speed);
    this.busState = u8(this.busState); this.busTimer = f64(this.busTimer); this.door = f64(this.door);
    this.alightLeft = i32(this.alightLeft);
    const ty = new Float64Array(cap).fill(TRIG_UNSET); ty.set(this.trigYaw); this.trigYaw = ty;
    this.trigCS = f64(this.trigCS, 2);
    this.capacity = cap;
  }

  /** Resets the state of `slot` for a new entity with world uid `uid`. */
  reset(slot: number, uid: number, role: number, tile: number): void {
    this.uid[slot] = uid;
    this.role[slot] = role;
    this.tile[slot] = tile;
    this.pathEnd[slot] = PathEnd.leave;
    this.posture[slot] = role === Role.walker ? Posture.walk : Posture.stand;
    this.group[slot] = Group.ambient; this.line[slot] = -1;
    this.flow[slot] = -1; this.spot[slot] = -1; this.carry[slot] = -1;
    this.pathLen[slot] = 0; this.pathIdx[slot] = 0; this.pathVer[slot] = (this.pathVer[slot]! + 1) | 0;
    this.lat[slot] = 0; this.comfort[slot] = 0; this.waitUntil[slot] = 0; this.restYaw[slot] = 0;
    this.speed[slot] = 0; this.busState[slot] = 0; this.busTimer[slot] = 0; this.door[slot] = 0; this.alightLeft[slot] = 0;
  }

  /** Appends a path point (tile coordinates) to the path of `slot`. */
  pushPoint(slot: number, x: number, y: number, flags: number): void {
    const n = this.pathLen[slot]!;
    if (n >= MAX_PATH_POINTS) throw new Error(`path of slot ${slot} is full (${MAX_PATH_POINTS} points)`);
    const k = slot * MAX_PATH_POINTS + n;
    this.pathX[k] = x; this.pathY[k] = y; this.pathFlags[k] = flags;
    this.pathLen[slot] = n + 1;
    this.pathVer[slot] = (this.pathVer[slot]! + 1) | 0;
  }
}
