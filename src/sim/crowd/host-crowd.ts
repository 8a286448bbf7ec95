import type { SimContext, SimSystem } from '../sim-context';
import type { World } from '../world/world';
import { CrowdAgents, Posture, Role } from './crowd-agents';
import { faceAhead } from './ambient-gaze';
import { followOwner, followOwners } from './carried-objects';

/**
 * The crowd of a world its host owns (Simulation option `crowd: hostCrowd`): nobody is spawned,
 * steered or removed here, as the host adds, moves and removes every entity between steps. What
 * is left of the scene crowd's step runs at the same place in the step and by the same code:
 * objects the host marked as carried follow their owner (phone at the chest, bag at the side;
 * carried-objects.ts), then every person who is not a subject looks ahead along its facing
 * (config.crowd.ambientGaze 'facing'; ambient-gaze.ts).
 */
export class HostCrowd implements SimSystem {
  readonly agents = new CrowdAgents();

  constructor(ctx: Pick<SimContext, 'world'>) {
    this.agents.grow(ctx.world.capacity);
  }

  init(ctx: SimContext): void {
    this.agents.grow(ctx.world.capacity);
  }

  /** The object in `slot` (with `World.owner` set) follows its owner from the next step on. */
  carry(world: World, slot: number): void {
    this.agents.grow(world.capacity);
    this.agents.reset(slot, world.uid[slot]!, Role.carried, 0);
  }

  /** The person in `slot` sits (true) or stands: a carried phone or bag is held lower while seated. */
  setSeated(world: World, slot: number, seated: boolean): void {
    this.agents.grow(world.capacity);
    this.agents.posture[slot] = seated ? Posture.sit : Posture.stand;
  }

  update(ctx: SimContext): void {
    const w = ctx.world, a = this.agents;
    a.grow(w.capacity);
    if (ctx.config.crowd.ambientGaze === 'facing') {
      for (let i = 0; i < w.count; i++) { followOwner(w, a, i); faceAhead(w, a, i); }
    } else followOwners(w, a, 0);
  }
}

/** The crowd factory for a host-owned world (see SimulationOptions.crowd). */
export const hostCrowd = (ctx: SimContext): HostCrowd => new HostCrowd(ctx);
