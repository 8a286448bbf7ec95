import type { SimConfig } from './config/config-schema';
import type { EventBus } from './events/event-bus';
import type { RngStreams } from './random/rng-streams';
import type { SceneDefinition } from './scene/scene-schema';
import type { NeighbourIndex } from './spatial/neighbour-index';
import type { World } from './world/world';

/**
 * What every system of the simulation sees: the world, the current configuration, the scene,
 * the seeded streams, the event bus, the neighbour index, and the simulated clock.
 * `time` is the simulated time in seconds at the end of the current step.
 */
export interface SimContext {
  readonly world: World;
  config: SimConfig;
  readonly scene: SceneDefinition;
  readonly rng: RngStreams;
  readonly events: EventBus;
  readonly index: NeighbourIndex;
  time: number;
  stepIndex: number;
  /** Fixed step, seconds (1 / config.stepHz). */
  readonly dt: number;
}

/** A system updated once per fixed step, in the order Simulation fixes. */
export interface SimSystem {
  update(ctx: SimContext): void;
  /** Called when the configuration changes live (no restart). */
  onConfig?(ctx: SimContext): void;
}
