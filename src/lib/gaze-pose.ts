import { GAZE_MODE_NAMES, type GazeModeName, type World } from '../sim/world/world';

/**
 * The realised angles of one person, radians (yaw positive to the left, pitch positive up), each
 * relative to the part below it as in the simulation: torso to the body facing, head to the torso,
 * eyes to the head; lid closure 0 open to 1 closed (above 0: mid-blink). What the three.js adapter
 * takes (a trace's track holds the same).
 */
export interface RealisedAngles {
  torsoYaw: number;
  headYaw: number;
  headPitch: number;
  eyeYaw: number;
  eyePitch: number;
  lid: number;
}

/** What the library reports of one person after a step: where its gaze goes, and the realised angles that get it there. */
export interface GazePose extends RealisedAngles {
  /** What the gaze is directed at: `entity` (see `target`), a direction (ground, ahead, left, right, otherSide, random) or none. */
  mode: GazeModeName;
  /** id of the entity looked at (mode `entity`), else null. */
  target: string | null;
  /** The world point the gaze aims at: ground (x, y) and height h, metres. */
  point: { x: number; y: number; h: number };
  /** Body facing the host gave, radians (the angles turn from it). */
  facing: number;
}

/** A pose to reuse with `IdleGaze.pose(id, out)` (one per reader, not one per frame). */
export function newGazePose(): GazePose {
  return { mode: 'none', target: null, point: { x: 0, y: 0, h: 0 }, torsoYaw: 0, headYaw: 0, headPitch: 0, eyeYaw: 0, eyePitch: 0, lid: 0, facing: 0 };
}

/** Reads the pose of the person in `slot` into `out`; `idOf` names the slot of the target. */
export function readGazePose(w: World, slot: number, idOf: (slot: number) => string | null, out: GazePose): GazePose {
  out.mode = GAZE_MODE_NAMES[w.gazeMode[slot]!] ?? 'none';
  const t = w.gazeTarget[slot]!;
  out.target = out.mode === 'entity' && t >= 0 ? idOf(t) : null;
  out.point.x = w.gazePointX[slot]!;
  out.point.y = w.gazePointY[slot]!;
  out.point.h = w.gazePointH[slot]!;
  out.facing = w.bodyYaw[slot]!;
  readRealisedAngles(w, slot, out);
  return out;
}

/** Reads the realised angles of the person in `slot` into `out`. */
export function readRealisedAngles<T extends RealisedAngles>(w: World, slot: number, out: T): T {
  out.torsoYaw = w.torsoYaw[slot]!;
  out.headYaw = w.headYaw[slot]!;
  out.headPitch = w.headPitch[slot]!;
  out.eyeYaw = w.eyeYaw[slot]!;
  out.eyePitch = w.eyePitch[slot]!;
  out.lid = w.lid[slot]!;
  return out;
}
