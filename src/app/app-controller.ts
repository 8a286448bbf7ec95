import type { SimConfig } from '../sim/config/config-schema';
import { configWith, mergeConfig } from '../sim/config/defaults';
import { parseConfig } from '../sim/config/validate-config';
import type { GazeInspection } from '../sim/behaviour/gaze-inspection';
import type { SceneDefinition } from '../sim/scene/scene-schema';
import { getScene, sceneNames } from '../sim/scene/scene-registry';
import { Simulation } from '../sim/simulation';
import { Flag } from '../sim/world/world';
import { GazeReasonTracker } from '../render/gaze-reason-tracker';
import { DEFAULT_LIMITS, FixedStepClock } from './fixed-step-clock';
import { TraceAdapter } from './trace-adapter';
import { UidIndex } from './uid-index';

/** Events the app controller tells observers (the panel, the view, tests) about. */
export interface AppEvents {
  /** One or more simulation steps ran (once per animation frame, or once per single step). */
  step: { steps: number; time: number; stepIndex: number };
  /** A new run started (scene switch, restart, restart-needing config). */
  restart: { scene: string; config: SimConfig };
  /** The simulation loop stopped on an exception; the last good state is kept on screen. */
  error: { message: string; error: unknown; time: number; stepIndex: number };
  /** Pause, time scale or selection changed. */
  state: { paused: boolean; timeScale: number; selectedUid: number | null };
}
export type AppEventName = keyof AppEvents;
type Listener<K extends AppEventName> = (e: AppEvents[K]) => void;

/** Result of `applyConfig`: applied live, needs a restart for the listed fields, or rejected. */
export type ApplyResult =
  | { ok: true; applied: 'live' }
  | { ok: true; applied: 'restart-needed'; restartNeeded: string[] }
  | { ok: false; error: string };

/** Draws a frame after the loop stepped (the scene view). */
export interface FrameSink {
  frame(app: AppController): void;
}

/** Timing figures of the loop, for the FPS counter and tests. */
export interface LoopStats {
  /** Frames per second over the last second. */
  fps: number;
  /** Mean wall time of one simulation step over the last second, milliseconds. */
  simMs: number;
  /** Longest single step over the last second, milliseconds. */
  simMsMax: number;
  /** Most steps run in one frame over the last second. */
  stepsPerFrameMax: number;
  /** Wall time spent stepping per frame (mean over the last second), milliseconds. */
  simFrameMs: number;
  /** Steps per second actually run over the last second. */
  stepsPerS: number;
  /** Simulated time run / asked for over the last second (1 = real time at the chosen scale). */
  speedRatio: number;
  /** The loop could not keep up and runs slower than real time. */
  behind: boolean;
}

export interface AppControllerOptions {
  /** Frame scheduler (default requestAnimationFrame); injectable for tests. */
  raf?: (cb: (t: number) => void) => number;
  caf?: (id: number) => void;
  /** Wall clock in milliseconds (default performance.now). */
  now?: () => number;
  /** Per-frame stepping budget, milliseconds. */
  budgetMs?: number;
  /** Record traces (default true; large crowds are skipped unless forced). */
  trace?: 'auto' | 'on' | 'off';
}

/**
 * Owns the browser's Simulation (nothing else writes its state) and drives it: a fixed-step loop
 * on requestAnimationFrame with clamped, time-sliced stepping (see FixedStepClock), pause, single
 * step, time scale, scene switching and restarts, live configuration changes, selection and
 * inspection, trace recording, and an observer API for the panel. An exception inside a step stops
 * the loop (state and trace so far are kept) and is reported through `on('error')`.
 */
export class AppController {
  sim!: Simulation;
  scene!: SceneDefinition;
  readonly reasons = new GazeReasonTracker();
  readonly uids = new UidIndex();
  readonly trace = new TraceAdapter();
  paused = false;
  timeScale = 1;
  selectedUid: number | null = null;
  /** Set when the loop stopped on an exception. */
  crashed: { message: string; time: number; stepIndex: number } | null = null;
  readonly stats: LoopStats = { fps: 0, simMs: 0, simMsMax: 0, stepsPerFrameMax: 0, simFrameMs: 0, stepsPerS: 0, speedRatio: 1, behind: false };
  sink: FrameSink | null = null;

  private clock!: FixedStepClock;
  private readonly listeners: { [K in AppEventName]: Listener<K>[] } = { step: [], restart: [], error: [], state: [] };
  private unsubscribeSim: (() => void) | null = null;
  private rafId = 0;
  private running = false;
  private lastT = -1;
  private readonly raf: (cb: (t: number) => void) => number;
  private readonly caf: (id: number) => void;
  private readonly now: () => number;
  private readonly budgetMs: number;
  private readonly traceMode: 'auto' | 'on' | 'off';
  // Per-second accumulators for the stats.
  private winStart = -1;
  private winFrames = 0;
  private winSteps = 0;
  private winStepMs = 0;
  private winStepMax = 0;
  private winFrameStepsMax = 0;

  constructor(config: SimConfig, options: AppControllerOptions = {}) {
    this.raf = options.raf ?? ((cb) => requestAnimationFrame(cb));
    this.caf = options.caf ?? ((id) => cancelAnimationFrame(id));
    this.now = options.now ?? (() => performance.now());
    this.budgetMs = options.budgetMs ?? DEFAULT_LIMITS.budgetMs;
    this.traceMode = options.trace ?? 'auto';
    this.restart(config);
  }

  /** The current configuration (a validated copy owned by the simulation; do not mutate). */
  get config(): SimConfig {
    return this.sim.config;
  }

  static sceneNames(): string[] {
    return sceneNames();
  }

  on<K extends AppEventName>(type: K, fn: Listener<K>): () => void {
    const list = this.listeners[type] as Listener<K>[];
    list.push(fn);
    return () => {
      const i = list.indexOf(fn);
      if (i >= 0) list.splice(i, 1);
    };
  }

  private emit<K extends AppEventName>(type: K, e: AppEvents[K]): void {
    for (const fn of [...(this.listeners[type] as Listener<K>[])]) fn(e);
  }

  /**
   * Starts a new run from `config` (validated first: on a bad config this throws ConfigError and
   * the current run is untouched). The scene is `config.scene` from the registry.
   */
  restart(config: SimConfig = this.sim.config): void {
    const cfg = parseConfig(config);
    const scene = getScene(cfg.scene);
    const sim = new Simulation(cfg, scene, { guardSteps: true });
    this.unsubscribeSim?.();
    this.trace.detach();
    this.sim = sim;
    this.scene = scene;
    this.crashed = null;
    this.reasons.clear();
    this.uids.rebuild(sim.world);
    this.unsubscribeSim = sim.on((e) => {
      this.reasons.onEvent(e);
      this.uids.onEvent(e);
    });
    this.trace.attach(sim, this.subjectCount(), this.traceMode === 'on', this.traceMode !== 'off');
    this.clock = new FixedStepClock({ ...DEFAULT_LIMITS, budgetMs: this.budgetMs, dtS: 1 / cfg.stepHz });
    this.selectedUid = null;
    this.emit('restart', { scene: scene.name, config: sim.config });
    this.emitState();
  }

  /** Switches to the named scene (a restart with `scene` changed). */
  setScene(name: string): void {
    if (!sceneNames().includes(name)) throw new Error(`Unknown scene "${name}"; expected one of: ${sceneNames().join(', ')}`);
    this.restart(mergeConfig(this.sim.config, { scene: name }));
  }

  /**
   * Applies a configuration: live when possible (Simulation.setConfig), otherwise reports the
   * fields that need a restart (nothing applied; call `restart(config)`); an invalid configuration
   * is rejected with the validator's message and nothing changes.
   */
  applyConfig(config: SimConfig): ApplyResult {
    try {
      const restartNeeded = this.sim.setConfig(config);
      if (restartNeeded.length > 0) return { ok: true, applied: 'restart-needed', restartNeeded };
      return { ok: true, applied: 'live' };
    } catch (err) {
      return { ok: false, error: err instanceof Error ? err.message : String(err) };
    }
  }

  /** Default configuration overlaid with `patch` (validated), for callers that build configs. */
  static configFrom(patch: unknown): SimConfig {
    return configWith(patch);
  }

  /** Number of live subjects now. */
  subjectCount(): number {
    const w = this.sim.world;
    let n = 0;
    for (let i = 0; i < w.count; i++) if ((w.flags[i]! & (Flag.active | Flag.subject)) === (Flag.active | Flag.subject)) n++;
    return n;
  }

  /** Number of live people now. */
  peopleCount(): number {
    const w = this.sim.world;
    let n = 0;
    for (let i = 0; i < w.count; i++) if ((w.flags[i]! & (Flag.active | Flag.person)) === (Flag.active | Flag.person)) n++;
    return n;
  }

  // ------------------------------------------------------------------ loop

  /** Starts the animation-frame loop (idempotent). */
  start(): void {
    if (this.running) return;
    this.running = true;
    this.lastT = -1;
    this.rafId = this.raf((t) => this.tick(t));
  }

  /** Stops the loop (idempotent). */
  stop(): void {
    this.running = false;
    this.caf(this.rafId);
  }

  setPaused(p: boolean): void {
    if (this.paused === p) return;
    this.paused = p;
    this.clock.reset();
    this.emitState();
  }

  togglePause(): void {
    this.setPaused(!this.paused);
  }

  setTimeScale(s: number): void {
    if (!(s > 0 && s <= 16)) throw new RangeError(`time scale ${s}; expected a number in (0, 16]`);
    this.timeScale = s;
    this.emitState();
  }

  /** Runs exactly one fixed step (pauses first); no-op after a crash. */
  stepOnce(): void {
    if (this.crashed) return;
    this.setPaused(true);
    if (this.runSteps(1, Infinity) > 0) this.emit('step', { steps: 1, time: this.sim.time, stepIndex: this.sim.stepIndex });
    this.sink?.frame(this);
  }

  /**
   * Runs `seconds` of simulated time at once (whole steps, not time-sliced: the page blocks for
   * as long as that takes), for skipping ahead and for tests that must not depend on the frame
   * rate. Keeps the paused state; no-op after a crash. Returns the steps run.
   */
  advance(seconds: number): number {
    if (this.crashed || !(seconds > 0)) return 0;
    const n = Math.round(seconds * this.sim.config.stepHz);
    const ran = this.runSteps(n, Infinity);
    this.clock.reset();
    if (ran > 0) this.emit('step', { steps: ran, time: this.sim.time, stepIndex: this.sim.stepIndex });
    return ran;
  }

  /** One animation frame: step as the clock allows within the budget, then draw. */
  private tick(t: number): void {
    if (!this.running) return;
    this.rafId = this.raf((tt) => this.tick(tt));
    const wallS = this.lastT < 0 ? 0 : (t - this.lastT) / 1000;
    this.lastT = t;
    if (!this.paused && !this.crashed) {
      const granted = this.clock.beginFrame(wallS, this.timeScale);
      const ran = granted > 0 ? this.runSteps(granted, this.budgetMs) : 0;
      this.winFrameStepsMax = Math.max(this.winFrameStepsMax, ran);
      this.clock.endFrame(ran);
      this.stats.behind = this.clock.behind;
      if (ran > 0) this.emit('step', { steps: ran, time: this.sim.time, stepIndex: this.sim.stepIndex });
    } else {
      this.stats.behind = false;
    }
    this.winFrames++;
    const now = this.now();
    if (this.winStart < 0) this.winStart = now;
    const span = now - this.winStart;
    if (span >= 1000) {
      this.stats.fps = (this.winFrames * 1000) / span;
      this.stats.simMs = this.winSteps > 0 ? this.winStepMs / this.winSteps : 0;
      this.stats.simFrameMs = this.winStepMs / Math.max(1, this.winFrames);
      this.stats.simMsMax = this.winStepMax;
      this.stats.stepsPerFrameMax = this.winFrameStepsMax;
      this.stats.stepsPerS = (this.winSteps * 1000) / span;
      this.stats.speedRatio = this.paused ? 1 : this.clock.takeSpeedRatio();
      this.winStart = now;
      this.winFrames = 0;
      this.winSteps = 0;
      this.winStepMs = 0;
      this.winStepMax = 0;
      this.winFrameStepsMax = 0;
    }
    this.sink?.frame(this);
  }

  /**
   * Runs up to `max` steps while the frame budget (ms) lasts; returns the steps run. An exception
   * stops the loop: the state of the last completed step stays, the trace is kept, observers hear 'error'.
   */
  private runSteps(max: number, budgetMs: number): number {
    const t0 = this.now();
    let ran = 0;
    // The first step always runs, so a slow simulation still advances every frame.
    let last = t0;
    while (ran < max && (ran === 0 || last - t0 < budgetMs)) {
      try {
        this.sim.step();
      } catch (err) {
        this.fail(err);
        break;
      }
      const now = this.now();
      this.winStepMax = Math.max(this.winStepMax, now - last);
      last = now;
      this.trace.afterStep();
      ran++;
    }
    const ms = last - t0;
    this.winSteps += ran;
    this.winStepMs += ms;
    return ran;
  }

  private fail(err: unknown): void {
    const message = err instanceof Error ? `${err.name}: ${err.message}` : String(err);
    this.crashed = { message, time: this.sim.time, stepIndex: this.sim.stepIndex };
    this.paused = true;
    this.emit('error', { message, error: err, time: this.sim.time, stepIndex: this.sim.stepIndex });
    this.emitState();
  }

  // ------------------------------------------------------------------ selection and inspection

  /** Selects the person with this uid (null deselects). Unknown uids deselect. */
  select(uid: number | null): void {
    const next = uid !== null && this.uids.slotOf(this.sim.world, uid) >= 0 ? uid : null;
    if (next === this.selectedUid) return;
    this.selectedUid = next;
    this.emitState();
  }

  /** Slot of the selected person, or -1 (also when they left the scene). */
  selectedSlot(): number {
    return this.selectedUid === null ? -1 : this.uids.slotOf(this.sim.world, this.selectedUid);
  }

  /** Slot of a uid, or -1. */
  slotOf(uid: number): number {
    return this.uids.slotOf(this.sim.world, uid);
  }

  /** The gaze model's inspection of a person (plain data), or null when not available. */
  inspect(uid: number): GazeInspection | null {
    const slot = this.uids.slotOf(this.sim.world, uid);
    if (slot < 0) return null;
    const g = this.sim.gaze as unknown as { inspect?: (ctx: Simulation['ctx'], slot: number) => GazeInspection | null };
    if (typeof g.inspect !== 'function') return null;
    return g.inspect(this.sim.ctx, slot);
  }

  private emitState(): void {
    this.emit('state', { paused: this.paused, timeScale: this.timeScale, selectedUid: this.selectedUid });
  }
}
