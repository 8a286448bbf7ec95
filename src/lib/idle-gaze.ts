import type { SimConfig } from '../sim/config/config-schema';
import { configWith, mergeConfig } from '../sim/config/defaults';
import { HostCrowd, hostCrowd } from '../sim/crowd/host-crowd';
import type { BlinkEvent, GazeEvent, Situation } from '../sim/events/gaze-event';
import { getScene } from '../sim/scene/scene-registry';
import { Simulation } from '../sim/simulation';
import { Flag, type World } from '../sim/world/world';
import { presetPatch, type PresetName } from '../ui/presets';
import { newGazePose, readGazePose, type GazePose } from './gaze-pose';
import { entityId, finiteNumber, groundVector, HostInputError, objectEntity, personEntity, EYE_BELOW_TOP_M, type EntityUpdate, type ObjectSpec, type PersonSpec } from './host-entities';

/** The built-in scene whose situation (and calibration) a host world takes. */
const SCENE_OF: Record<Situation, string> = { waiting: 'busstop', walking: 'street' };

/** Options of an IdleGaze world. */
export interface IdleGazeOptions {
  /** 'waiting' (the bus stop's model, Table 1) or 'walking' (the shopping street's, Table 2). */
  situation: Situation;
  /** Seed of every random draw (default 1): the same seed, configuration and host data give the same gazes. */
  seed?: number;
  /** Starting configuration, as the sandbox's presets (default 'calibrated'). */
  preset?: PresetName;
  /** Any part of the configuration (data/defaults.json's fields), merged over the preset. */
  config?: Record<string, unknown>;
  /** Longest frame `advance` counts, seconds (default 0.1: a hidden tab does not make the world jump). */
  maxFrameS?: number;
}

/** A gaze as a host sees it: the simulation's gaze record with the host's ids. */
export interface HostGaze extends Omit<GazeEvent, 'agent' | 'targetId'> {
  /** id of the person gazing. */
  person: string;
  /** id of the entity looked at, or null for a direction. */
  target: string | null;
}

/** A blink as a host sees it. */
export interface HostBlink extends Omit<BlinkEvent, 'agent'> {
  person: string;
}

/** Events an IdleGaze world emits during `step`, in the order they happen. */
export interface IdleGazeEvents {
  'gaze-start': HostGaze;
  'gaze-end': HostGaze;
  blink: HostBlink;
}
export type IdleGazeEventName = keyof IdleGazeEvents;

/**
 * Idle gaze for a world the host owns (a game, a three.js scene): the host registers its people
 * and objects, writes their positions, velocities and facings each frame, steps, and reads each
 * person's gaze and realised eye, head, torso and lid angles, or listens to gaze and blink events.
 * The same simulation core as the sandbox runs underneath (src/sim/simulation.ts with a host
 * crowd), so a host that registers the sandbox's people gets the sandbox's gazes for the seed.
 *
 * Determinism: every draw is named by the seed and the entity's id (its random streams), and
 * people and objects are processed in the order they were added (a removed one's place is
 * reused by the next added), so the same calls in the same order give the same gazes to the bit.
 * An entity added before the first step is there from time 0; one added later enters at the next step.
 */
export class IdleGaze {
  /** The simulation underneath (read it for anything this class does not wrap; do not write it). */
  readonly simulation: Simulation<HostCrowd>;
  private readonly slots = new Map<string, number>();
  private ids: (string | null)[] = [];
  /** Host id by uid, kept after removal: events can name an entity that left (a gaze's last target, a subject that left). */
  private readonly uidIds = new Map<number, string>();
  private readonly listeners: { [K in IdleGazeEventName]: ((e: IdleGazeEvents[K]) => void)[] } = { 'gaze-start': [], 'gaze-end': [], blink: [] };
  private unsubscribe: (() => void) | null = null;
  private accS = 0;
  private readonly maxFrameS: number;

  constructor(options: IdleGazeOptions) {
    const situation = options?.situation;
    if (situation !== 'waiting' && situation !== 'walking') throw new HostInputError(`IdleGaze: situation = ${JSON.stringify(situation)}; expected "waiting" or "walking"`);
    const scene = SCENE_OF[situation];
    const preset = options.preset ?? 'calibrated';
    const patch = presetPatch(preset, scene);
    if (patch === null || patch === undefined) throw new HostInputError(`IdleGaze: preset = ${JSON.stringify(preset)}; expected paper, calibrated, none or random`);
    const run: Record<string, unknown> = { scene };
    if (options.seed !== undefined) run.seed = options.seed;
    const cfg = configWith(mergeConfig(mergeConfig(patch, options.config ?? {}), run));
    this.maxFrameS = options.maxFrameS ?? 0.1;
    this.simulation = new Simulation(cfg, getScene(scene), { crowd: hostCrowd });
  }

  get world(): World {
    return this.simulation.world;
  }
  get config(): SimConfig {
    return this.simulation.config;
  }
  /** Simulated seconds at the end of the last step. */
  get time(): number {
    return this.simulation.time;
  }
  /** Fixed step, seconds (1 / config.stepHz). */
  get stepS(): number {
    return this.simulation.ctx.dt;
  }

  /** Registers a person. Throws HostInputError (nothing added) on a bad spec or a taken id. */
  addPerson(spec: PersonSpec): void {
    const e = personEntity(spec);
    this.claim('addPerson', spec.id);
    const slot = this.add(spec.id, e);
    this.simulation.crowd.setSeated(this.world, slot, spec.seated ?? false);
  }

  /** Registers an object; one with an `owner` and no position follows its owner. Throws HostInputError (nothing added). */
  addObject(spec: ObjectSpec): void {
    const where = `addObject(${JSON.stringify(spec?.id)})`;
    const ownerId = spec?.owner === undefined ? null : entityId(`${where} owner`, spec.owner);
    const owner = ownerId === null ? -1 : this.slots.get(ownerId) ?? -2;
    if (owner === -2) throw new HostInputError(`${where}: owner = ${JSON.stringify(ownerId)} is not registered; expected the id of an added person`);
    const w = this.world;
    if (owner >= 0 && !w.has(owner, Flag.person)) throw new HostInputError(`${where}: owner = ${JSON.stringify(spec.owner)} is an object; expected the id of a person`);
    const e = objectEntity(spec, owner, owner >= 0 ? { x: w.posX[owner]!, y: w.posY[owner]! } : null);
    this.claim('addObject', spec.id);
    const slot = this.add(spec.id, e);
    if (owner >= 0 && spec.position === undefined) this.simulation.crowd.carry(w, slot);
  }

  /** Writes what changed about a registered entity since the last frame. Throws HostInputError (nothing written) on a bad value. */
  update(id: string, u: EntityUpdate): void {
    const where = `update(${JSON.stringify(id)})`;
    const s = this.slotOf(where, id);
    const pos = u.position === undefined ? null : groundVector(where, 'position', u.position, 'metres');
    const vel = u.velocity === undefined ? null : groundVector(where, 'velocity', u.velocity, 'metres per second');
    const yaw = u.facing === undefined ? null : finiteNumber(where, 'facing', u.facing, 'radians');
    const height = u.height === undefined ? null : finiteNumber(where, 'height', u.height, 'metres');
    const eyeH = u.eyeHeight === undefined ? null : finiteNumber(where, 'eyeHeight', u.eyeHeight, 'metres');
    const w = this.world;
    if (pos) { w.posX[s] = pos.x; w.posY[s] = pos.y; }
    if (vel) { w.velX[s] = vel.x; w.velY[s] = vel.y; }
    if (yaw !== null) w.bodyYaw[s] = yaw;
    if (height !== null) {
      w.height[s] = height;
      if (eyeH === null) w.lookH[s] = w.has(s, Flag.person) ? height - EYE_BELOW_TOP_M : height / 2;
    }
    if (eyeH !== null) w.lookH[s] = eyeH;
    if (u.farSide !== undefined) w.flags[s] = u.farSide ? w.flags[s]! | Flag.farSide : w.flags[s]! & ~Flag.farSide;
    if (u.seated !== undefined) this.simulation.crowd.setSeated(w, s, u.seated);
  }

  /** Removes an entity (a person with the objects it owns, those first). Throws HostInputError for an unknown id. */
  remove(id: string): void {
    const s = this.slotOf(`remove(${JSON.stringify(id)})`, id);
    const w = this.world;
    for (let i = 0; i < w.count; i++) if (w.isActive(i) && w.owner[i] === s && i !== s) this.drop(i);
    this.drop(s);
  }

  /** Whether an entity of this id is registered. */
  has(id: string): boolean {
    return this.slots.has(id);
  }

  /** One fixed step of 1 / stepHz simulated seconds; events are emitted during it. */
  step(): void {
    this.simulation.step();
  }

  /**
   * Runs the whole fixed steps that a frame of `frameS` seconds (clamped to maxFrameS) adds to
   * the time not yet simulated; returns the number of steps run (0 when the frame was shorter than a step).
   */
  advance(frameS: number): number {
    this.accS += Math.min(Math.max(0, finiteNumber('advance', 'frameS', frameS, 'seconds')), this.maxFrameS);
    const dt = this.stepS;
    const n = Math.floor(this.accS / dt + 1e-9);
    this.accS = Math.max(0, this.accS - n * dt);
    for (let i = 0; i < n; i++) this.step();
    return n;
  }

  /** The gaze and realised angles of a person, into `out` (reuse one object per reader). Throws HostInputError for an unknown id or an object. */
  pose(id: string, out: GazePose = newGazePose()): GazePose {
    const where = `pose(${JSON.stringify(id)})`;
    const s = this.slotOf(where, id);
    if (!this.world.has(s, Flag.person)) throw new HostInputError(`${where}: ${JSON.stringify(id)} is an object; expected the id of a person`);
    return readGazePose(this.world, s, (t) => this.ids[t] ?? null, out);
  }

  /** Subscribes to an event; returns the function that unsubscribes. */
  on<K extends IdleGazeEventName>(name: K, listener: (e: IdleGazeEvents[K]) => void): () => void {
    const list = this.listeners[name] as ((e: IdleGazeEvents[K]) => void)[];
    if (!list) throw new HostInputError(`on: event = ${JSON.stringify(name)}; expected gaze-start, gaze-end or blink`);
    list.push(listener);
    this.unsubscribe ??= this.simulation.on((e) => {
      if (e.type === 'gaze-start' || e.type === 'gaze-end') this.emit(e.type, this.hostGaze(e.gaze));
      else if (e.type === 'blink') this.emit('blink', { person: this.idOfUid(e.blink.agent), start: e.blink.start, end: e.blink.end, cause: e.blink.cause });
    });
    return () => {
      const i = list.indexOf(listener);
      if (i >= 0) list.splice(i, 1);
    };
  }

  /**
   * Applies a configuration patch live (merged over the current configuration). Returns the
   * fields that need a new IdleGaze (seed, stepHz) and were not applied; throws on invalid values
   * (state untouched).
   */
  setConfig(patch: Record<string, unknown>): string[] {
    return this.simulation.setConfig(mergeConfig(this.config, patch));
  }

  /** Ends the open gazes (gaze-end with cause run-end); call once when the host's world closes. */
  finish(): void {
    this.simulation.finish();
  }

  // ------------------------------------------------------------ internals

  private claim(where: string, id: string): void {
    if (this.slots.has(id)) throw new HostInputError(`${where}: id = ${JSON.stringify(id)} is already registered; expected a new id (update or remove the existing entity)`);
  }

  private add(id: string, e: Parameters<World['add']>[0]): number {
    const sim = this.simulation;
    // Before the first step the world is being set up at time 0; later an entity enters at the next step.
    const time = sim.stepIndex === 0 ? 0 : (sim.stepIndex + 1) * sim.ctx.dt;
    const slot = this.world.add(e, time);
    this.slots.set(id, slot);
    while (this.ids.length <= slot) this.ids.push(null);
    this.ids[slot] = id;
    this.uidIds.set(this.world.uid[slot]!, id);
    return slot;
  }

  private drop(slot: number): void {
    const id = this.ids[slot];
    if (id !== null && id !== undefined) this.slots.delete(id);
    this.ids[slot] = null;
    this.world.remove(slot);
  }

  private slotOf(where: string, id: string): number {
    const s = this.slots.get(id);
    if (s === undefined) throw new HostInputError(`${where}: id = ${JSON.stringify(id)} is not registered; expected the id of an added person or object`);
    return s;
  }

  private idOfUid(uid: number): string {
    return this.uidIds.get(uid) ?? `uid:${uid}`;
  }

  private hostGaze(g: GazeEvent): HostGaze {
    const { agent, targetId, ...rest } = g;
    return { ...rest, targetPoint: [g.targetPoint[0], g.targetPoint[1], g.targetPoint[2]], person: this.idOfUid(agent), target: targetId === null ? null : this.idOfUid(targetId) };
  }

  private emit<K extends IdleGazeEventName>(name: K, e: IdleGazeEvents[K]): void {
    for (const l of this.listeners[name] as ((e: IdleGazeEvents[K]) => void)[]) l(e);
  }
}
