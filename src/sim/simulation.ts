import type { SimConfig } from './config/config-schema';
import { parseConfig } from './config/validate-config';
import { EventBus, type SimEventListener } from './events/event-bus';
import { RngStreams } from './random/rng-streams';
import type { SceneDefinition } from './scene/scene-schema';
import type { SimContext, SimSystem } from './sim-context';
import type { NeighbourIndex } from './spatial/neighbour-index';
import { LayeredGrid } from './spatial/layered-grid';
import { World, WorldSnapshot } from './world/world';
import { CrowdSystem } from './crowd/crowd-system';
import { IdleGazeSystem } from './behaviour/idle-gaze-system';
import { RealisationSystem } from './realisation/realisation-system';
import type { PerceptionOffload } from './behaviour/perception-offload';
import type { RealisationOffload } from './realisation/realisation-offload';

/** The system that populates and moves the world (the first of each step); `init` runs once at time 0. */
export interface CrowdDriver extends SimSystem {
  init(ctx: SimContext): void;
}

export interface SimulationOptions<C extends CrowdDriver = CrowdSystem> {
  /**
   * Who populates and moves the world: by default the scene's crowd (CrowdSystem: layout, spawns,
   * steering, traffic). `hostCrowd` (src/sim/crowd/host-crowd.ts) leaves that to the caller, who
   * adds, moves and removes entities between steps (src/lib/idle-gaze.ts); the scene's name and
   * situation are then all that is read of it.
   */
  crowd?: (ctx: SimContext) => C;
  /**
   * Neighbour index to use; defaults to the layered grid (statics indexed once, moving entities in a
   * uniform grid rebuilt each step; BruteForceIndex is the reference every index equals).
   */
  index?: NeighbourIndex;
  /**
   * Make each step all-or-nothing for the world: the world is saved before each step and put back
   * if a system throws, so observers keep the last completed step. Costs one copy of the world per
   * step, so it is skipped while the world holds more than `guardMaxEntities` slots (default 20,000).
   */
  guardSteps?: boolean;
  guardMaxEntities?: number;
  /**
   * Another thread for part of each step's perception (see PerceptionOffload), and for the
   * subjects in the upper slots of each step's realisation (see RealisationOffload); in node,
   * src/node/sim-thread.ts is both (pass the same SimThread to both). The world's arrays are then
   * shared. The run is the same to the bit with or without them. `dispose()` stops them.
   */
  perceptionOffload?: PerceptionOffload;
  realisationOffload?: RealisationOffload;
}

/** Thrown by `Simulation.step` when a system fails; the world is the last completed step when `restored`. */
export class SimulationStepError extends Error {
  constructor(override readonly cause: unknown, readonly stepIndex: number, readonly restored: boolean) {
    super(`simulation step ${stepIndex} failed${restored ? ' (world restored to the last completed step)' : ''}: ${cause instanceof Error ? cause.message : String(cause)}`);
    this.name = 'SimulationStepError';
  }
}

/**
 * The idle-gaze simulation: a world, a scene and a configuration stepped at a fixed rate in
 * simulated time. One step runs, in this order: crowd motion (spawns, steering, vehicles),
 * the neighbour index rebuild, the subjects' idle-gaze behaviours (each at its own update
 * frequency, staggered), and gaze realisation (eyes, head, torso, lids). Observers (traces,
 * the scene, the panel) subscribe to events and read the world after a step; they send
 * commands through methods such as `setConfig`, never by writing the state.
 */
export class Simulation<C extends CrowdDriver = CrowdSystem> {
  readonly ctx: SimContext;
  readonly crowd: C;
  readonly gaze: IdleGazeSystem;
  readonly realisation: RealisationSystem;
  private readonly systems: SimSystem[];
  private finished = false;
  private readonly guard: boolean;
  private readonly guardMax: number;
  private readonly backup = new WorldSnapshot();

  constructor(config: SimConfig, scene: SceneDefinition, options: SimulationOptions<C> = {}) {
    const cfg = parseConfig(config);
    const world = new World(256, { shared: options.perceptionOffload !== undefined || options.realisationOffload !== undefined });
    this.ctx = {
      world,
      config: cfg,
      scene,
      rng: new RngStreams(cfg.seed),
      events: new EventBus(),
      index: options.index ?? new LayeredGrid(),
      time: 0,
      stepIndex: 0,
      dt: 1 / cfg.stepHz,
    };
    this.guard = options.guardSteps ?? false;
    this.guardMax = options.guardMaxEntities ?? 20000;
    this.crowd = options.crowd ? options.crowd(this.ctx) : (new CrowdSystem(this.ctx) as unknown as C);
    this.gaze = new IdleGazeSystem(this.ctx);
    this.realisation = new RealisationSystem(this.ctx);
    this.gaze.offload = options.perceptionOffload ?? null;
    this.realisation.offload = options.realisationOffload ?? null;
    this.systems = [this.crowd, this.gaze, this.realisation];
    this.crowd.init(this.ctx);
    this.ctx.index.rebuild(world);
  }

  get world(): World {
    return this.ctx.world;
  }
  get config(): SimConfig {
    return this.ctx.config;
  }
  get time(): number {
    return this.ctx.time;
  }
  get stepIndex(): number {
    return this.ctx.stepIndex;
  }

  /** Stops the perception and realisation threads, if any (the simulation goes on without them). */
  dispose(): void {
    const p = this.gaze.offload;
    const r = this.realisation.offload;
    p?.dispose();
    if (r !== p) r?.dispose();
    this.gaze.offload = null;
    this.realisation.offload = null;
  }

  /** Subscribes to simulation events; returns an unsubscribe function. */
  on(listener: SimEventListener): () => void {
    return this.ctx.events.on(listener);
  }

  /** Advances one fixed step of 1 / stepHz simulated seconds. */
  step(): void {
    const ctx = this.ctx;
    const guarded = this.guard && ctx.world.count <= this.guardMax;
    if (guarded) ctx.world.saveTo(this.backup);
    try {
      ctx.stepIndex++;
      ctx.time = ctx.stepIndex * ctx.dt;
      this.crowd.update(ctx);
      this.gaze.beginStep(ctx);
      ctx.index.rebuild(ctx.world);
      this.gaze.update(ctx);
      this.realisation.update(ctx);
    } catch (err) {
      const failed = ctx.stepIndex;
      if (guarded) {
        ctx.world.restore(this.backup);
        ctx.stepIndex--;
        ctx.time = ctx.stepIndex * ctx.dt;
        ctx.index.rebuild(ctx.world);
      }
      throw new SimulationStepError(err, failed, guarded);
    }
  }

  /** Advances by whole steps until `seconds` more simulated seconds have passed. */
  runFor(seconds: number): void {
    const steps = Math.round(seconds * this.ctx.config.stepHz);
    for (let i = 0; i < steps; i++) this.step();
  }

  /**
   * Applies a new configuration live. Values that need a restart (seed, scene, stepHz, crowd
   * size) are reported in the returned list and not applied; the caller restarts for them.
   * Throws ConfigError (state untouched) if the configuration is invalid.
   */
  setConfig(next: SimConfig): string[] {
    const cfg = parseConfig(next);
    const prev = this.ctx.config;
    const restart: string[] = [];
    if (cfg.seed !== prev.seed) restart.push('seed');
    if (cfg.scene !== prev.scene) restart.push('scene');
    if (cfg.stepHz !== prev.stepHz) restart.push('stepHz');
    if (cfg.crowd.scale !== prev.crowd.scale) restart.push('crowd.scale');
    if (cfg.crowd.subjects !== prev.crowd.subjects) restart.push('crowd.subjects');
    if (restart.length > 0) return restart;
    this.ctx.config = cfg;
    for (const s of this.systems) s.onConfig?.(this.ctx);
    return restart;
  }

  /** Ends open gazes (end cause run-end) so that every started gaze has a matching end. Idempotent. */
  finish(): void {
    if (this.finished) return;
    this.finished = true;
    this.gaze.finish(this.ctx);
  }
}
