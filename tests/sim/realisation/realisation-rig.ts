import { configWith } from '../../../src/sim/config/defaults';
import type { SimConfig } from '../../../src/sim/config/config-schema';
import { EventBus } from '../../../src/sim/events/event-bus';
import type { BlinkEvent } from '../../../src/sim/events/gaze-event';
import { DEG, dcos, dsin } from '../../../src/sim/math/det-math';
import { RngStreams, uniform, type Rng } from '../../../src/sim/random/rng-streams';
import { RealisationSystem } from '../../../src/sim/realisation/realisation-system';
import type { SceneDefinition } from '../../../src/sim/scene/scene-schema';
import type { SimContext, SimSystem } from '../../../src/sim/sim-context';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { Flag, GazeMode, World } from '../../../src/sim/world/world';

/**
 * A hand-built world and context that drive RealisationSystem alone (no crowd, no behaviour):
 * the tests write the gaze intention themselves, like a behaviour would.
 */
export class RealisationRig {
  readonly world = new World(64);
  readonly ctx: SimContext;
  readonly system: SimSystem;
  readonly blinks: BlinkEvent[] = [];
  /** Scripted behaviours, ticked in each step after the clock advances and before the realisation (as in Simulation.step). */
  readonly behaviours: { tick(): void }[] = [];

  /** `makeSystem` builds the system under test (default RealisationSystem). */
  constructor(seed: number, situation: 'waiting' | 'walking' = 'walking', patch: unknown = {}, makeSystem: (ctx: SimContext) => SimSystem = (ctx) => new RealisationSystem(ctx)) {
    const config: SimConfig = configWith({ seed, ...(patch as object) });
    // Realisation reads only the scene's situation; the rest of a scene (layout, crowd) is not needed here.
    const scene = { name: 'test', label: 'Test', situation, defaultSubjects: 0 } as unknown as SceneDefinition;
    this.ctx = {
      world: this.world, config, scene, rng: new RngStreams(seed), events: new EventBus(),
      index: new BruteForceIndex(), time: 0, stepIndex: 0, dt: 1 / config.stepHz,
    };
    this.ctx.events.on((e) => { if (e.type === 'blink') this.blinks.push(e.blink); });
    this.system = makeSystem(this.ctx);
  }

  /** Adds a standing person at (x, y) facing `yawDeg`; a subject unless told otherwise. */
  addPerson(x: number, y: number, yawDeg = 0, subject = true): number {
    return this.world.add({ kind: 0, x, y, yaw: yawDeg * DEG, flags: subject ? Flag.subject : 0 }, this.ctx.time);
  }

  /** Advances one fixed step: the clock, then the scripted behaviours, then the realisation (like Simulation.step). */
  step(): void {
    const ctx = this.ctx;
    ctx.stepIndex++;
    ctx.time = ctx.stepIndex * ctx.dt;
    for (const b of this.behaviours) b.tick();
    this.system.update(ctx);
  }

  /**
   * Starts a new gaze of `slot` at the current time: mode, a world point at `bearingDeg` from the
   * body facing, `distM` away on the ground plane, at height `h`, planned to last `durS`.
   */
  gazeAt(slot: number, mode: number, bearingDeg: number, distM: number, h: number, durS: number, target = -1): void {
    const w = this.world;
    const a = w.bodyYaw[slot]! + bearingDeg * DEG;
    w.gazeMode[slot] = mode;
    w.gazeTarget[slot] = target;
    w.gazePointX[slot] = w.posX[slot]! + distM * dcos(a);
    w.gazePointY[slot] = w.posY[slot]! + distM * dsin(a);
    w.gazePointH[slot] = h;
    w.gazeStart[slot] = this.ctx.time;
    w.gazeEnd[slot] = this.ctx.time + durS;
  }
}

/** One scripted gaze: when it started and where it aimed. */
export interface ScriptedShift {
  time: number;
  bearingDeg: number;
  pitchDeg: number;
}

/**
 * A scripted subject: switches its gaze between static points at random bearings every
 * uniform(minS, maxS) seconds (like the behaviours' gazes), recording each shift.
 */
export class GazeScript {
  readonly shifts: ScriptedShift[] = [];
  private next = 0;
  private readonly rng: Rng;
  private shiftNo = 0;

  constructor(
    private readonly rig: RealisationRig,
    readonly slot: number,
    name: string,
    private readonly opt: { minS: number; maxS: number; maxBearingDeg: number; mode?: number; minH?: number; maxH?: number } = { minS: 0.5, maxS: 3, maxBearingDeg: 120 },
  ) {
    this.rng = new RngStreams('script').stream(name);
    rig.behaviours.push(this);
  }

  /** Called by the rig in each step (before the realisation): starts a new gaze when the current one is over. */
  tick(): void {
    const t = this.rig.ctx.time;
    if (t + 1e-9 < this.next) return;
    const o = this.opt;
    const dur = uniform(this.rng, o.minS, o.maxS);
    const bearing = uniform(this.rng, -o.maxBearingDeg, o.maxBearingDeg);
    const dist = uniform(this.rng, 2, 12);
    const h = uniform(this.rng, o.minH ?? 0, o.maxH ?? 1.62);
    this.rig.gazeAt(this.slot, o.mode ?? GazeMode.entity, bearing, dist, h, dur, 1000 + (this.shiftNo++ % 7));
    const w = this.rig.world;
    const pitch = Math.atan2(h - w.lookH[this.slot]!, dist) / DEG;
    this.shifts.push({ time: t, bearingDeg: bearing, pitchDeg: pitch });
    this.next = t + dur;
  }
}
