import { dsincos } from '../math/det-math';
import { Flag, GazeMode, type World } from '../world/world';
import type { CrowdAgents } from './crowd-agents';

/** How far ahead a non-subject looks, metres. */
const AHEAD_M = 3;

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const NEED = Flag.active | Flag.person, SUBJECT = Flag.subject, AHEAD = GazeMode.ahead;

/**
 * The simple gaze of everyone who is not a subject (config.crowd.ambientGaze = 'facing'): straight
 * ahead along the body's facing, at a point AHEAD_M metres ahead at eye height, so the crowd's
 * heads and eyes point somewhere plausible. Subjects are skipped (the idle-gaze behaviour writes
 * theirs); with 'model' the gaze engineer's system handles non-subjects instead. Only slots from
 * `from` on are visited (the crowd passes the end of its static objects, which are no people).
 * The cos and sin of the facing come from the agents' memo (CrowdAgents.trigYaw), computed again
 * only when a yaw changed.
 */
export function applyFacingGaze(world: World, agents: CrowdAgents, from = 0): void {
  for (let i = from; i < world.count; i++) faceAhead(world, agents, i);
}

/** applyFacingGaze for slot `i` alone (nothing unless it holds a live person who is not a subject). */
export function faceAhead(world: World, agents: CrowdAgents, i: number): void {
  const f = world.flags[i]!;
  if ((f & NEED) !== NEED || (f & SUBJECT) !== 0) return;
  const { trigYaw, trigCS } = agents;
  const yaw = world.bodyYaw[i]!;
  if (trigYaw[i] !== yaw) { trigYaw[i] = yaw; dsincos(yaw, trigCS, 2 * i); }
  world.gazeMode[i] = AHEAD;
  world.gazeTarget[i] = -1;
  world.gazePointX[i] = world.posX[i]! + AHEAD_M * trigCS[2 * i]!;
  world.gazePointY[i] = world.posY[i]! + AHEAD_M * trigCS[2 * i + 1]!;
  world.gazePointH[i] = world.lookH[i]!;
}
