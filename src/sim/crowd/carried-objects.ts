import { dsincos } from '../math/det-math';
import { Kind } from '../world/entity-kind';
import { Flag, type World } from '../world/world';
import { CrowdAgents, Posture, Role } from './crowd-agents';

// Module constants: an imported binding read in a hot loop is slower under node's loaders.
const CARRIED = Role.carried, SIT = Posture.sit, PHONE = Kind.phone, FAR_SIDE = Flag.farSide, ACTIVE = Flag.active;

/**
 * Carried objects follow their owner (`World.owner`): a phone is held in front of the chest (0.25 m
 * ahead of the body centre, seated lower), a bag hangs at the right side (0.3 m). Both stay inside
 * the owner's intimate zone (< 0.45 m), so the owner's own object is present there all the time,
 * as in Table 1. Positions are set after everyone moved, every step; velocity and the far-side flag copy the owner's.
 * Only slots from `from` on are visited (the static objects before it carry nothing). The cos and
 * sin of the owner's yaw come from the agents' memo (CrowdAgents.trigYaw).
 */
export function followOwners(world: World, agents: CrowdAgents, from = 0): void {
  for (let i = from; i < world.count; i++) followOwner(world, agents, i);
}

/** followOwners for slot `i` alone (nothing unless it holds a live carried object with a live owner). */
export function followOwner(world: World, agents: CrowdAgents, i: number): void {
  const { posX, posY, bodyYaw } = world;
  const { trigYaw, trigCS } = agents;
  if (agents.role[i] !== CARRIED || agents.uid[i] !== world.uid[i] || (world.flags[i]! & ACTIVE) === 0) return;
  const o = world.owner[i]!;
  if (o < 0 || (world.flags[o]! & ACTIVE) === 0) return;
  const yaw = bodyYaw[o]!;
  if (trigYaw[o] !== yaw) { trigYaw[o] = yaw; dsincos(yaw, trigCS, 2 * o); }
  const c = trigCS[2 * o]!, s = trigCS[2 * o + 1]!;
  const sit = agents.posture[o] === SIT;
  // Offsets in the owner's frame: forward f, left l.
  const phone = world.kind[i] === PHONE;
  const f = phone ? 0.25 : 0.0, l = phone ? -0.05 : -0.3;
  posX[i] = posX[o]! + f * c - l * s;
  posY[i] = posY[o]! + f * s + l * c;
  bodyYaw[i] = yaw;
  // On the far side exactly when its owner is.
  world.flags[i] = (world.flags[i]! & ~FAR_SIDE) | (world.flags[o]! & FAR_SIDE);
  world.velX[i] = world.velX[o]!; world.velY[i] = world.velY[o]!;
  if (phone) { world.lookH[i] = sit ? 0.8 : 1.1; world.height[i] = world.lookH[i]! + 0.05; }
  else { world.lookH[i] = sit ? 0.3 : 0.45; world.height[i] = world.lookH[i]! + 0.15; }
}
