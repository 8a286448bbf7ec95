import type { SimConfig } from '../sim/config/config-schema';
import { cloneJson } from '../sim/config/defaults';
import type { ConfigIssue } from '../sim/config/validate-config';
import { checkConfig, describeIssues } from '../io/config-check';
import { getAt, setAt } from '../io/config-path';
import { parseFieldInput, type FieldSpec } from './field-spec';
import type { PanelHost } from './panel-host';

/** Configuration values that only take effect after a restart (Simulation.setConfig reports them). */
export const RESTART_PATHS: readonly string[] = ['seed', 'scene', 'stepHz', 'crowd.scale', 'crowd.subjects'];

/** Result of an edit or a whole-configuration change. */
export type ChangeResult = { ok: true; restartNeeded: string[] } | { ok: false; message: string; issues: ConfigIssue[] };

/**
 * The panel's state without any DOM: the configuration the user edits (always valid), and how
 * it relates to the running simulation. Every change is validated on the whole candidate
 * configuration (schema plus scene names); a refused change leaves both the panel's and the
 * simulation's configuration as they were. Live values are applied at once; values in
 * RESTART_PATHS wait for `restart()` and are reported as pending.
 */
export class PanelModel {
  private cfg: SimConfig;
  private readonly listeners: ((cfg: SimConfig) => void)[] = [];

  constructor(private readonly host: PanelHost, initial?: SimConfig) {
    this.cfg = cloneJson(initial ?? host.runningConfig());
  }

  /** The panel's configuration (a copy). */
  get config(): SimConfig {
    return cloneJson(this.cfg);
  }

  /** Value of one field in the panel's configuration. */
  valueAt(path: string): unknown {
    return getAt(this.cfg, path);
  }

  /** Called after every accepted change with the new configuration. */
  onChange(fn: (cfg: SimConfig) => void): void {
    this.listeners.push(fn);
  }

  /** Parses and applies what the user typed into a field. */
  editField(spec: FieldSpec, raw: string): ChangeResult {
    const parsed = parseFieldInput(spec, raw);
    if (!parsed.ok) return { ok: false, message: parsed.message, issues: [{ path: spec.path, value: raw, message: parsed.message }] };
    return this.editValue(spec.path, parsed.value);
  }

  /** Sets one value (already parsed) and applies it; the same value again changes nothing (Enter then blur commit twice). */
  editValue(path: string, value: unknown): ChangeResult {
    if (JSON.stringify(getAt(this.cfg, path)) === JSON.stringify(value)) return { ok: true, restartNeeded: this.pendingRestart() };
    return this.setConfig(setAt(this.cfg, path, value));
  }

  /** Replaces the whole configuration (preset, reset, import, link), validated first. */
  setConfig(candidate: unknown): ChangeResult {
    const r = checkConfig(candidate, { scenes: this.host.sceneNames() });
    if (!r.ok) return { ok: false, message: describeIssues(r.issues), issues: r.issues };
    const prev = this.cfg;
    this.cfg = r.value;
    try {
      this.host.applyConfig(this.liveConfig());
    } catch (e) {
      this.cfg = prev;
      const message = e instanceof Error ? e.message : String(e);
      return { ok: false, message, issues: [{ path: '(root)', value: undefined, message }] };
    }
    for (const fn of this.listeners) fn(this.config);
    return { ok: true, restartNeeded: this.pendingRestart() };
  }

  /** The panel's configuration with the restart-only values of the running one (what can be applied live). */
  liveConfig(): SimConfig {
    let live = cloneJson(this.cfg);
    const running = this.host.runningConfig();
    for (const p of RESTART_PATHS) live = setAt(live, p, getAt(running, p));
    return live;
  }

  /** Restart-only values that differ between the panel and the running simulation. */
  pendingRestart(): string[] {
    const running = this.host.runningConfig();
    return RESTART_PATHS.filter((p) => JSON.stringify(getAt(running, p)) !== JSON.stringify(getAt(this.cfg, p)));
  }

  /** Takes over the running configuration without applying anything (after a restart from elsewhere). */
  adopt(cfg: SimConfig): void {
    this.cfg = cloneJson(cfg);
  }

  /** Restarts the simulation with the panel's configuration. */
  restart(): void {
    this.host.restart(this.config);
  }
}
