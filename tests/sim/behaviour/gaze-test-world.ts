import type { SimConfig } from '../../../src/sim/config/config-schema';
import { configWith } from '../../../src/sim/config/defaults';
import { EventBus } from '../../../src/sim/events/event-bus';
import type { SimEvent } from '../../../src/sim/events/gaze-event';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import type { SceneDefinition } from '../../../src/sim/scene/scene-schema';
import type { SimContext } from '../../../src/sim/sim-context';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { Gender, Kind, type EntityKindName } from '../../../src/sim/world/entity-kind';
import { Flag, World } from '../../../src/sim/world/world';
import { IdleGazeSystem } from '../../../src/sim/behaviour/idle-gaze-system';

/**
 * Test fixture: a hand-built world and SimContext, so the gaze behaviour can be driven without
 * the crowd system (issue 3) or a scene file. A minimal scene object carries only what the
 * behaviour reads (situation, optional farSideY).
 */
export function minimalScene(situation: 'waiting' | 'walking', extra: Record<string, unknown> = {}): SceneDefinition {
  return { name: `test-${situation}`, label: `Test ${situation}`, situation, defaultSubjects: 1, ...extra } as unknown as SceneDefinition;
}

export interface GazeHarness {
  ctx: SimContext;
  gaze: IdleGazeSystem;
  events: SimEvent[];
  /** Advances one step: moves every moving entity by its velocity, rebuilds the index, updates the gaze. */
  step(): void;
  /** Runs for `seconds` of simulated time; `each` runs before every step (spawns, despawns, turns). */
  run(seconds: number, each?: (h: GazeHarness) => void): void;
  finish(): void;
}

export function harness(situation: 'waiting' | 'walking', patch: unknown = {}, sceneExtra: Record<string, unknown> = {}): GazeHarness {
  const config: SimConfig = configWith(patch);
  const world = new World(64);
  const ctx: SimContext = {
    world,
    config,
    scene: minimalScene(situation, sceneExtra),
    rng: new RngStreams(config.seed),
    events: new EventBus(),
    index: new BruteForceIndex(),
    time: 0,
    stepIndex: 0,
    dt: 1 / config.stepHz,
  };
  const gaze = new IdleGazeSystem(ctx);
  const events: SimEvent[] = [];
  ctx.events.on((e) => events.push(e));
  const h: GazeHarness = {
    ctx,
    gaze,
    events,
    step() {
      ctx.stepIndex++;
      ctx.time = ctx.stepIndex * ctx.dt;
      for (let i = 0; i < world.count; i++) {
        if (!world.isActive(i) || !world.has(i, Flag.moving)) continue;
        world.posX[i]! += world.velX[i]! * ctx.dt;
        world.posY[i]! += world.velY[i]! * ctx.dt;
      }
      for (let i = 0; i < world.count; i++) {
        const o = world.owner[i]!;
        if (o >= 0 && world.isActive(i) && world.isActive(o)) {
          world.posX[i] = world.posX[o]!;
          world.posY[i] = world.posY[o]!;
        }
      }
      ctx.index.rebuild(world);
      gaze.update(ctx);
    },
    run(seconds, each) {
      const n = Math.round(seconds * config.stepHz);
      for (let i = 0; i < n; i++) {
        each?.(h);
        h.step();
      }
    },
    finish() {
      gaze.finish(ctx);
    },
  };
  return h;
}

export interface PersonOpts {
  yaw?: number;
  vx?: number;
  vy?: number;
  gender?: 'female' | 'male';
  subject?: boolean;
  flags?: number;
}

/** Adds a person at (x, y) metres; a subject if opts.subject. Moving if it has a velocity. */
export function addPerson(world: World, x: number, y: number, o: PersonOpts = {}, time = 0): number {
  const moving = (o.vx ?? 0) !== 0 || (o.vy ?? 0) !== 0;
  return world.add(
    {
      kind: Kind.person,
      x,
      y,
      vx: o.vx ?? 0,
      vy: o.vy ?? 0,
      yaw: o.yaw ?? 0,
      gender: o.gender === 'male' ? Gender.male : Gender.female,
      flags: (o.subject ? Flag.subject : 0) | (moving ? Flag.moving : 0) | (o.flags ?? 0),
    },
    time,
  );
}

/** Adds an object of `kind` at (x, y) metres. */
export function addObject(world: World, kind: EntityKindName, x: number, y: number, o: { owner?: number; vx?: number; vy?: number; flags?: number } = {}, time = 0): number {
  const moving = (o.vx ?? 0) !== 0 || (o.vy ?? 0) !== 0;
  return world.add({ kind: Kind[kind], x, y, vx: o.vx ?? 0, vy: o.vy ?? 0, owner: o.owner ?? -1, flags: (moving ? Flag.moving : 0) | (o.flags ?? 0) }, time);
}

/** The gaze-start and gaze-end events only. */
export function gazeEvents(events: SimEvent[]): Extract<SimEvent, { type: 'gaze-start' | 'gaze-end' }>[] {
  return events.filter((e): e is Extract<SimEvent, { type: 'gaze-start' | 'gaze-end' }> => e.type === 'gaze-start' || e.type === 'gaze-end');
}
