import type { AppController, FrameSink } from '../app/app-controller';
import type { SimConfig } from '../sim/config/config-schema';
import type { SimEvent } from '../sim/events/gaze-event';
import type { Trace } from '../trace/trace-format';
import type { World } from '../sim/world/world';
import type { PanelHost } from './panel-host';

/** What a replay shows: a World filled from a trace and the trace's configuration. */
export interface ReplayFrame {
  world: World;
  config: SimConfig;
}

/** The replay hook the app controller may offer (proposed in src/ui/replay/replay-world.ts). */
interface AppReplayApi {
  setReplay?(frame: ReplayFrame | null): void;
}

/**
 * Adapts the app controller (src/app/app-controller.ts) to the panel's PanelHost, and adds two
 * things the panel needs:
 * - trace segments: after a live configuration change the app's recorder is re-attached, so that
 *   an exported trace holds one configuration (its `config` field) and the gazes decided under
 *   it; gazes and blinks that started before the change are left out of the export;
 * - replay: while a trace replays, the live simulation is paused and the view draws the replay
 *   World (through `app.setReplay` when the app offers it, else by wrapping the frame sink so
 *   that the view reads the replay World where it reads the simulation's).
 */
export class AppPanelHost implements PanelHost {
  /** Simulated time at which the current trace segment started, seconds. */
  private segmentStartS = 0;
  private replay: ReplayFrame | null = null;
  private savedSink: FrameSink | null = null;
  private wasPaused = false;

  constructor(readonly app: AppController) {
    app.on('restart', () => {
      this.segmentStartS = 0;
    });
  }

  runningConfig(): SimConfig {
    return this.app.config;
  }

  applyConfig(cfg: SimConfig): string[] {
    const unchanged = JSON.stringify(cfg) === JSON.stringify(this.app.config);
    const r = this.app.applyConfig(cfg);
    if (!r.ok) throw new Error(r.error);
    if (r.applied === 'restart-needed') return r.restartNeeded;
    if (!unchanged && this.app.trace.recording) {
      // A new trace segment: the trace's config is the one its gazes were decided under.
      this.app.trace.attach(this.app.sim, this.app.subjectCount(), true, true);
      this.segmentStartS = this.app.sim.time;
    }
    return [];
  }

  restart(cfg: SimConfig): void {
    this.app.restart(cfg);
  }

  timeScale(): number {
    return this.app.timeScale;
  }

  setTimeScale(scale: number): void {
    this.app.setTimeScale(scale);
  }

  onRestart(fn: () => void): () => void {
    return this.app.on('restart', () => fn());
  }

  onSimEvent(fn: (e: SimEvent) => void): () => void {
    let unsub = this.app.sim.on(fn);
    const off = this.app.on('restart', () => {
      unsub();
      unsub = this.app.sim.on(fn);
    });
    return () => {
      unsub();
      off();
    };
  }

  currentTrace(): Trace | null {
    const t = this.app.trace.exportTrace();
    if (!t) return null;
    const s = this.segmentStartS;
    if (s <= 0) return t;
    return { ...t, gazes: t.gazes.filter((g) => g.start >= s), blinks: t.blinks.filter((b) => b.start >= s) };
  }

  /** Why no trace is recorded, or null. */
  traceOffReason(): string | null {
    return this.app.trace.offReason;
  }

  /** Simulated time at which the exported trace's gazes begin (the last live configuration change), seconds. */
  traceSegmentStart(): number {
    return this.segmentStartS;
  }

  sceneNames(): readonly string[] {
    return (this.app.constructor as typeof AppController).sceneNames();
  }

  // ------------------------------------------------------------------ replay

  get replaying(): boolean {
    return this.replay !== null;
  }

  /** Shows a replay World instead of the live simulation (pauses the live run). */
  startReplay(frame: ReplayFrame): void {
    if (!this.replay) this.wasPaused = this.app.paused;
    this.replay = frame;
    this.app.select(null);
    this.app.setPaused(true);
    const api = this.app as unknown as AppReplayApi;
    if (typeof api.setReplay === 'function') {
      api.setReplay(frame);
      return;
    }
    if (!this.savedSink) {
      this.savedSink = this.app.sink;
      const inner = this.savedSink;
      this.app.sink = {
        frame: (app: AppController) => {
          if (!inner) return;
          inner.frame(this.replay ? this.replayView(app) : app);
        },
      };
    }
  }

  /** Back to the live simulation. */
  stopReplay(): void {
    if (!this.replay) return;
    this.replay = null;
    const api = this.app as unknown as AppReplayApi;
    if (typeof api.setReplay === 'function') api.setReplay(null);
    if (this.savedSink) {
      this.app.sink = this.savedSink;
      this.savedSink = null;
    }
    this.app.setPaused(this.wasPaused);
  }

  /**
   * A view of the controller whose simulation reads as the replay World and configuration
   * (prototype delegation: every other member is the controller's own).
   */
  private replayView(app: AppController): AppController {
    const frame = this.replay!;
    const sim = Object.create(app.sim, { world: { value: frame.world }, config: { value: frame.config } });
    return Object.create(app, { sim: { value: sim }, selectedUid: { value: null } }) as AppController;
  }
}
