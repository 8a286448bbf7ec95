import type { AppController } from '../app/app-controller';
import type { SimConfig } from '../sim/config/config-schema';
import { defaultConfig } from '../sim/config/defaults';
import { getScene } from '../sim/scene/scene-registry';
import { parseTraceText } from '../trace/trace-io';
import { TraceError } from '../trace/validate-trace';
import { describeIssues } from '../io/config-check';
import { parseConfigText } from '../io/config-file';
import { loadStoredConfig, saveStoredConfig, type KeyValueStore } from '../io/config-storage';
import { downloadBlob, exportStem } from '../io/download';
import { configBlob, EXPORT_KINDS, traceExportBlob, type ExportKind } from '../io/export-files';
import { MAX_CONFIG_BYTES, MAX_TRACE_BYTES, readTextLimited } from '../io/file-limits';
import { observationsFromText } from '../observe/observations-file';
import type { ObservedTables } from '../observe/observed-tables';
import { isPaperName } from '../report/paper-tables';
import { decodeShareFragment, encodeShareFragment, SHARE_PARAM } from '../io/share-link';
import { AppPanelHost } from './app-panel-host';
import { CONFIG_DOCS } from './config-docs';
import { createDecisionTable } from './decision-table-editor';
import { clearChildren, h } from './dom';
import { createFieldRow, type FieldWidget } from './field-widget';
import type { FieldSpec } from './field-spec';
import { createIoBar } from './io-bar';
import { NoticeArea } from './notice-area';
import { buildLayout } from './panel-layout';
import { PanelModel } from './panel-model';
import { createPresetBar } from './preset-bar';
import { observedPresets, presetCandidate, presetPatch, PRESET_LABELS } from './presets';
import { RestartBanner } from './restart-banner';
import { RunningStats } from './running-stats';
import { createSection } from './section';
import { StatsChart } from './stats-chart';
import { createTimeScaleField } from './time-scale-field';
import { ReplayWorld } from './replay/replay-world';
import { Timeline } from './replay/timeline';
import './panel.css';

/** Query options of the app (src/app/url-options.ts) that set run values; they win over the stored state. */
const QUERY_RUN_KEYS: Record<string, string> = { scene: 'scene', seed: 'seed', scale: 'crowd.scale', subjects: 'crowd.subjects' };

export interface PanelOptions {
  /** Storage for the panel state (default window.localStorage; null disables persistence). */
  storage?: KeyValueStore | null;
  /** The page location (default window.location). */
  location?: Pick<Location, 'hash' | 'search' | 'href'>;
}

/**
 * The live panel: mounts into the shell's #panel and edits every parameter of the model while
 * it runs. Fields are generated from data/defaults.json's structure and data/config-docs.json
 * (tooltips: note, unit, source); edits are validated on the whole candidate configuration and
 * applied at once (refused edits show a message at the field and change nothing); values that
 * need a restart wait behind a Restart button. Presets, reset, persistence (local storage),
 * share links (#config=...), exports (configuration, trace, CSV, BML, ELAN), imports (configuration,
 * trace replay with a timeline, observations to compare with) and a live chart beside the paper's
 * numbers or the imported observations.
 */
export class Panel {
  readonly host: AppPanelHost;
  readonly model: PanelModel;
  readonly notices = new NoticeArea();
  private readonly widgets = new Map<string, FieldWidget>();
  private readonly banner: RestartBanner;
  private readonly stats: RunningStats;
  private readonly chart = new StatsChart();
  private readonly statsSummary: HTMLElement | null;
  private readonly timeline: Timeline;
  private readonly io: ReturnType<typeof createIoBar>;
  private readonly timeScaleField: ReturnType<typeof createTimeScaleField>;
  private readonly defaults: SimConfig = defaultConfig();
  private readonly storage: KeyValueStore | null;
  private readonly loc: Pick<Location, 'hash' | 'search' | 'href'>;
  private readonly sectionsEl = h('div', { className: 'panel-sections' });
  private replay: ReplayWorld | null = null;
  private configBeforeReplay: SimConfig | null = null;
  private lastChartMs = -1;
  private restartingForReplay = false;

  constructor(readonly app: AppController, readonly root: HTMLElement, options: PanelOptions = {}) {
    this.host = new AppPanelHost(app);
    this.storage = options.storage === undefined ? safeLocalStorage() : options.storage;
    this.loc = options.location ?? window.location;
    this.model = new PanelModel(this.host);
    this.stats = new RunningStats(app.scene.situation);
    this.banner = new RestartBanner(() => this.restart());
    this.io = createIoBar({
      exportFile: (k) => this.exportFile(k),
      importConfig: (f) => this.importConfig(f),
      importTrace: (f) => this.importTrace(f),
      importObservations: (f) => this.importObservations(f),
      shareLink: () => this.shareLink(),
    });
    this.timeScaleField = createTimeScaleField(this.host);
    this.timeline = new Timeline((t) => this.replay?.seek(t), () => this.exitReplay(), () => this.host.timeScale());

    clearChildren(root);
    const statsSection = createSection('stats', 'Live statistics vs the paper', true);
    this.statsSummary = statsSection.element.querySelector('summary');
    statsSection.body.appendChild(this.chart.element);
    root.append(
      h('h2', { className: 'panel-title', text: 'Model' }),
      this.notices.element,
      this.banner.element,
      createPresetBar((n) => this.applyPreset(n), () => this.reset(), observedPresets()),
      this.io.element,
      this.timeline.element,
      this.timeScaleField.element,
      statsSection.element,
      this.sectionsEl,
    );
    this.buildFields();

    app.on('restart', () => this.onAppRestart());
    app.on('state', () => this.timeScaleField.sync());
    app.on('step', () => this.maybeDrawChart());
    this.host.onSimEvent((e) => this.stats.add(e));
    this.loadInitialState();
    this.drawChart();
  }

  // ------------------------------------------------------------------ fields

  private buildFields(): void {
    clearChildren(this.sectionsEl);
    this.widgets.clear();
    const cfg = this.model.config;
    const layout = buildLayout(this.defaults, CONFIG_DOCS, this.host.sceneNames());
    layout.forEach((section, i) => {
      const s = createSection(section.id, section.title, i < 2);
      for (const item of section.items) {
        if (item.kind === 'table') {
          const t = createDecisionTable(item, cfg, (spec, raw) => this.commit(spec, raw));
          s.body.append(h('h4', { text: item.title }), t.element);
          for (const w of t.widgets) this.widgets.set(w.spec.path, w);
        } else {
          const g = h('fieldset', { className: 'field-group' }, [h('legend', { text: item.title })]);
          for (const spec of item.fields) {
            const { row, widget } = createFieldRow(spec, this.model.valueAt(spec.path), (sp, raw) => this.commit(sp, raw));
            g.appendChild(row);
            this.widgets.set(spec.path, widget);
          }
          s.body.appendChild(g);
        }
      }
      this.sectionsEl.appendChild(s.element);
    });
  }

  /** Shows the model's values in every field (after a preset, reset, import or restart). */
  private refreshFields(): void {
    for (const [path, w] of this.widgets) w.show(this.model.valueAt(path));
    this.banner.update(this.replay ? [] : this.model.pendingRestart());
  }

  private commit(spec: FieldSpec, raw: string): void {
    const w = this.widgets.get(spec.path);
    const r = this.model.editField(spec, raw);
    if (!r.ok) {
      w?.setError(r.message);
      return;
    }
    w?.show(this.model.valueAt(spec.path));
    this.afterChange(r.restartNeeded);
  }

  private afterChange(pending: string[]): void {
    this.banner.update(this.replay ? [] : pending);
    this.persist();
  }

  // ------------------------------------------------------------------ whole-configuration changes

  private applyCandidate(candidate: unknown, what: string): boolean {
    const r = this.model.setConfig(candidate);
    if (!r.ok) {
      this.notices.show('error', `${what} refused:\n${r.message}`, 'change');
      return false;
    }
    this.notices.clear('change');
    this.refreshFields();
    this.afterChange(r.restartNeeded);
    return true;
  }

  private applyPreset(name: string): void {
    const cfg = this.model.config;
    const patch = presetPatch(name, cfg.scene);
    if (!patch) {
      this.notices.show('warning', `No calibrated configuration for the scene "${cfg.scene}" yet (data/calibrated/${cfg.scene}.json; run npm run calibrate).`, 'change');
      return;
    }
    const label = (PRESET_LABELS as Record<string, string>)[name] ?? name;
    if (this.applyCandidate(presetCandidate(patch, this.defaults, cfg), `Preset "${label}"`)) {
      this.notices.show('info', `Preset applied: ${label}.`, 'preset');
    }
  }

  private reset(): void {
    if (this.applyCandidate(this.defaults, 'Reset')) this.notices.show('info', 'Every value is back to its default.', 'preset');
  }

  private restart(): void {
    try {
      this.model.restart();
    } catch (e) {
      this.notices.show('error', `Restart failed: ${e instanceof Error ? e.message : String(e)}`, 'restart');
    }
  }

  /** After any restart (ours or the toolbar's): the panel shows the running configuration. */
  private onAppRestart(): void {
    this.stats.reset(this.app.scene.situation);
    if (this.replay || this.restartingForReplay) return;
    this.model.adopt(this.app.config);
    this.refreshFields();
    this.drawChart();
    this.persist();
  }

  // ------------------------------------------------------------------ persistence and links

  private persist(): void {
    const cfg = this.model.config;
    if (this.storage) saveStoredConfig(this.storage, cfg, this.defaults);
    if (hasShareParam(this.loc.hash)) this.writeHash(cfg);
  }

  private writeHash(cfg: SimConfig): void {
    const hash = `#${encodeShareFragment(cfg, this.defaults)}`;
    try {
      const url = new URL(this.loc.href);
      url.hash = hash;
      history.replaceState(history.state, '', url.toString());
    } catch {
      // not in a browser page: ignore
    }
  }

  /**
   * The configuration at start: a shared link (#config=) first, else the stored panel state,
   * else the app's. A tampered link or stored value is ignored with a visible notice. Run values
   * given in the query (?scene=, ?seed=, ...) win over the stored state. A start configuration
   * that needs a restart restarts at once (nothing is lost on a fresh page).
   */
  private loadInitialState(): void {
    const scenes = this.host.sceneNames();
    const shared = decodeShareFragment(this.loc.hash, this.defaults, { scenes });
    let initial: SimConfig | null = null;
    let from = '';
    if (shared.kind === 'config') {
      if (shared.ok) {
        initial = shared.value;
        from = 'shared link';
      } else {
        this.notices.show('error', `The shared link was ignored (the configuration stays as it was):\n${describeIssues(shared.issues)}`, 'link');
      }
    }
    if (!initial && this.storage) {
      const stored = loadStoredConfig(this.storage, this.defaults, { scenes });
      if (stored.status === 'ok') {
        initial = keepQueryRunValues(stored.config, this.app.config, this.loc.search);
        from = 'stored panel state';
      } else if (stored.status === 'invalid') {
        this.notices.show('warning', `The stored panel state was ignored (defaults used):\n${describeIssues(stored.issues)}`, 'storage');
      }
    }
    if (!initial) return;
    const r = this.model.setConfig(initial);
    if (!r.ok) {
      this.notices.show('error', `The ${from} could not be applied:\n${r.message}`, 'link');
      return;
    }
    if (r.restartNeeded.length > 0) this.model.restart();
    else this.refreshFields();
    if (from === 'shared link') this.notices.show('info', 'Configuration loaded from the shared link.', 'link');
  }

  private async shareLink(): Promise<void> {
    const cfg = this.model.config;
    this.writeHash(cfg);
    const link = (() => {
      try {
        const url = new URL(this.loc.href);
        url.hash = `#${encodeShareFragment(cfg, this.defaults)}`;
        return url.toString();
      } catch {
        return `#${encodeShareFragment(cfg, this.defaults)}`;
      }
    })();
    let copied = false;
    try {
      await navigator.clipboard.writeText(link);
      copied = true;
    } catch {
      copied = false;
    }
    const n = this.notices.show('info', copied ? 'Link copied; the address bar holds it too:' : 'Share this link (also in the address bar):', 'share');
    const box = h('input', { className: 'share-url', attrs: { type: 'text', readonly: '', 'aria-label': 'share link' } });
    box.value = link;
    n.insertBefore(box, n.lastChild);
  }

  // ------------------------------------------------------------------ export

  private async exportFile(kind: ExportKind): Promise<void> {
    const cfg = this.model.config;
    const stem = exportStem(cfg.scene, cfg.seed);
    if (kind === 'config') {
      downloadBlob(configBlob(cfg), `${stem}${EXPORT_KINDS.config.suffix}`);
      return;
    }
    const trace = this.host.currentTrace();
    if (!trace) {
      this.notices.show('warning', this.host.traceOffReason() ?? 'No trace is recorded for this run.', 'export');
      return;
    }
    this.io.setBusy(kind);
    try {
      const blob = await traceExportBlob(kind, trace);
      downloadBlob(blob, `${stem}-t${Math.round(trace.durationS)}${EXPORT_KINDS[kind].suffix}`);
      const since = this.host.traceSegmentStart();
      this.notices.show('info', `Exported ${trace.gazes.length} gazes${since > 0 ? ` since the last configuration change (t = ${since.toFixed(1)} s)` : ''}.`, 'export');
    } catch (e) {
      this.notices.show('error', `Export failed: ${e instanceof Error ? e.message : String(e)}`, 'export');
    } finally {
      this.io.setBusy(null);
    }
  }

  // ------------------------------------------------------------------ import

  private showImportMessage(text: string | null): void {
    this.io.message.textContent = text ?? '';
    this.io.message.hidden = text === null;
  }

  private async importConfig(file: File): Promise<void> {
    const read = await readTextLimited(file, MAX_CONFIG_BYTES);
    if (!read.ok) return this.showImportMessage(`Configuration not imported: ${read.message}`);
    const parsed = parseConfigText(read.text, { scenes: this.host.sceneNames() });
    if (!parsed.ok) return this.showImportMessage(`Configuration not imported (nothing changed):\n${describeIssues(parsed.issues)}`);
    const r = this.model.setConfig(parsed.value);
    if (!r.ok) return this.showImportMessage(`Configuration not imported (nothing changed):\n${r.message}`);
    this.showImportMessage(null);
    this.refreshFields();
    this.afterChange(r.restartNeeded);
    this.notices.show('info', `Configuration imported from '${file.name}'${r.restartNeeded.length ? '; press Restart for the values that need it' : ''}.`, 'import');
  }

  private async importTrace(file: File): Promise<void> {
    const read = await readTextLimited(file, MAX_TRACE_BYTES);
    if (!read.ok) return this.showImportMessage(`Trace not imported: ${read.message}`);
    let replay: ReplayWorld;
    const before = this.replay ? this.configBeforeReplay : this.model.config;
    try {
      const trace = parseTraceText(read.text);
      if (!this.host.sceneNames().includes(trace.scene)) throw new Error(`scene: got "${trace.scene}"; expected one of ${this.host.sceneNames().join(', ')}`);
      replay = new ReplayWorld(trace, getScene(trace.scene));
      // Run the trace's configuration so the view shows its scene and layout, then replay over it.
      this.restartingForReplay = true;
      try {
        this.host.restart(trace.config);
      } finally {
        this.restartingForReplay = false;
      }
    } catch (e) {
      const msg = e instanceof TraceError ? describeIssues(e.issues) : e instanceof Error ? e.message : String(e);
      return this.showImportMessage(`Trace not imported (nothing changed):\n${msg}`);
    }
    this.configBeforeReplay = before;
    this.showImportMessage(null);
    this.replay = replay;
    this.banner.update([]);
    // The chart shows the replayed trace's statistics.
    this.stats.reset(replay.trace.situation);
    for (const g of replay.trace.gazes) this.stats.addGaze(g);
    for (const x of replay.trace.exposures) this.stats.add({ type: 'exposure', agent: x.agent, time: x.time, exposureS: x.exposureS });
    this.drawChart();
    this.host.startReplay({ world: replay.world, config: replay.trace.config });
    this.timeline.open(replay.source.durationS, `'${file.name}': ${replay.source.subjects.length} subjects, ${replay.trace.gazes.length} gazes`);
    this.root.classList.add('replaying');
    this.notices.show('info', `Replaying '${file.name}' (${replay.source.subjects.length} subjects, ${replay.trace.gazes.length} gazes, ${replay.source.durationS.toFixed(1)} s).`, 'import');
  }

  /**
   * Compares the live statistics with other observations (an ELAN file of the annotation scheme or
   * an observed-tables JSON) for their situation, the paper's for the other; a file that does not
   * follow the scheme changes nothing and its problem is shown (file, tier, time, value).
   */
  private async importObservations(file: File): Promise<void> {
    const read = await readTextLimited(file, MAX_TRACE_BYTES);
    if (!read.ok) return this.showImportMessage(`Observations not imported: ${read.message}`);
    let observed: ObservedTables;
    try {
      observed = observationsFromText(file.name, read.text).observed;
    } catch (e) {
      return this.showImportMessage(`Observations not imported (nothing changed):\n${e instanceof Error ? e.message : String(e)}`);
    }
    this.showImportMessage(null);
    this.stats.setObserved(observed);
    this.drawChart();
    const here = this.stats.situation === observed.situation;
    this.notices.show('info', `Live statistics compared with '${file.name}' (${observed.subjects ?? '?'} ${observed.situation} subjects, ${(observed.observedS ?? 0).toFixed(0)} s observed)${here ? '' : `; they apply to ${observed.situation} scenes (this one is ${this.stats.situation}: still the paper's)`}.`, 'observations');
  }

  private exitReplay(): void {
    if (!this.replay) return;
    this.replay = null;
    this.timeline.close();
    this.host.stopReplay();
    this.root.classList.remove('replaying');
    const back = this.configBeforeReplay;
    this.configBeforeReplay = null;
    if (back) this.host.restart(back);
    this.notices.clear('import');
  }

  /** The replay currently shown (for tests and the console). */
  get replayWorld(): ReplayWorld | null {
    return this.replay;
  }

  // ------------------------------------------------------------------ chart

  private maybeDrawChart(): void {
    const now = performance.now();
    if (this.lastChartMs >= 0 && now - this.lastChartMs < 250) return;
    this.lastChartMs = now;
    this.drawChart();
  }

  private drawChart(): void {
    const what = this.stats.situation === 'walking' ? 'Share of gaze time per target (Table 2 without camera)' : 'Share of presence time looked at (Table 1)';
    const ref = this.stats.observed;
    const vs = isPaperName(ref.name) ? '' : ` vs ${ref.label}`;
    const title = this.replay ? `Replayed trace: ${what.charAt(0).toLowerCase()}${what.slice(1)}${vs}` : `${what}${vs}`;
    this.chart.draw(this.stats.rows(), title, this.stats.gazes, isPaperName(ref.name) ? 'paper' : 'observed');
    if (this.statsSummary) this.statsSummary.textContent = isPaperName(ref.name) ? 'Live statistics vs the paper' : 'Live statistics vs the imported observations';
  }
}

function hasShareParam(hash: string): boolean {
  return (hash.startsWith('#') ? hash.slice(1) : hash).split('&').some((p) => p.startsWith(`${SHARE_PARAM}=`));
}

function keepQueryRunValues(stored: SimConfig, running: SimConfig, search: string): SimConfig {
  const params = new URLSearchParams(search);
  const out = JSON.parse(JSON.stringify(stored)) as Record<string, Record<string, unknown>> & SimConfig;
  for (const [q, path] of Object.entries(QUERY_RUN_KEYS)) {
    if (!params.has(q)) continue;
    const [a, b] = path.split('.') as [keyof SimConfig, string | undefined];
    if (b) (out[a] as Record<string, unknown>)[b] = (running[a] as Record<string, unknown>)[b];
    else (out as Record<string, unknown>)[a] = running[a];
  }
  return out;
}

function safeLocalStorage(): KeyValueStore | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** Mounts the panel into the shell's #panel container. */
export function mountPanel(app: AppController, root: HTMLElement, options: PanelOptions = {}): Panel {
  const panel = new Panel(app, root, options);
  (window as unknown as { __idleGazePanel?: Panel }).__idleGazePanel = panel;
  return panel;
}
