import type { SimConfig } from '../sim/config/config-schema';
import type { SimEvent } from '../sim/events/gaze-event';
import type { Trace } from '../trace/trace-format';

/**
 * What the panel needs from the app: the running configuration, live configuration changes,
 * restarts, the time scale, the simulation's events, the trace of the current run and the
 * scene names. The app controller (src/app) is adapted to this interface in app-panel-host.ts,
 * so that the panel's logic can be tested with a plain fake.
 */
export interface PanelHost {
  /** The configuration the simulation runs with now. */
  runningConfig(): SimConfig;
  /**
   * Applies a configuration live. Returns the names of the values that need a restart; when the
   * list is not empty nothing was applied. Throws (state untouched) on an invalid configuration.
   */
  applyConfig(cfg: SimConfig): string[];
  /** Restarts the simulation cleanly with this configuration. */
  restart(cfg: SimConfig): void;
  timeScale(): number;
  setTimeScale(scale: number): void;
  /** Called after every restart (new run); returns an unsubscribe function. */
  onRestart(fn: () => void): () => void;
  /** Simulation events of the current run (re-subscribed across restarts by the host); returns an unsubscribe function. */
  onSimEvent(fn: (e: SimEvent) => void): () => void;
  /** The trace of the current run so far (see the recorder's notes on configuration changes), or null if none. */
  currentTrace(): Trace | null;
  /** Names of the scenes that can be chosen. */
  sceneNames(): readonly string[];
}
