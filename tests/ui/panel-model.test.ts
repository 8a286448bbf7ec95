import { describe, expect, it } from 'vitest';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { configWith, defaultConfig } from '../../src/sim/config/defaults';
import type { SimEvent } from '../../src/sim/events/gaze-event';
import { getScene, sceneNames } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { fieldSpec } from '../../src/ui/field-spec';
import { PanelModel, RESTART_PATHS } from '../../src/ui/panel-model';
import type { PanelHost } from '../../src/ui/panel-host';
import { presetCandidate, presetPatch } from '../../src/ui/presets';

/** A host over a real Simulation (the contract of Simulation.setConfig), counting restarts. */
class SimHost implements PanelHost {
  sim: Simulation;
  restarts = 0;
  constructor(cfg: SimConfig = defaultConfig()) {
    this.sim = new Simulation(cfg, getScene(cfg.scene));
  }
  runningConfig() { return this.sim.config; }
  applyConfig(cfg: SimConfig) { return this.sim.setConfig(cfg); }
  restart(cfg: SimConfig) { this.sim = new Simulation(cfg, getScene(cfg.scene)); this.restarts++; }
  timeScale() { return 1; }
  setTimeScale() {}
  onRestart() { return () => {}; }
  onSimEvent(_fn: (e: SimEvent) => void) { return () => {}; }
  currentTrace() { return null; }
  sceneNames() { return sceneNames(); }
}

const spec = (path: string, cfg: SimConfig) => fieldSpec(path, path.split('.').reduce<unknown>((o, k) => (o as Record<string, unknown>)[k], cfg), undefined, sceneNames());

describe('PanelModel: live edits validated on the whole candidate', () => {
  it('a valid edit applies to the running simulation at once', () => {
    const host = new SimHost();
    const m = new PanelModel(host);
    const r = m.editField(spec('walking.table.cars.look', m.config), '0');
    expect(r).toEqual({ ok: true, restartNeeded: [] });
    expect(host.sim.config.walking.table.cars.look).toBe(0);
    expect(m.config.walking.table.cars.look).toBe(0);
  });

  it.each([
    ['a probability above 1', 'walking.table.cars.look', '1.5', /walking\.table\.cars\.look: got 1\.5/],
    ['a minimum above its maximum', 'walking.table.cars.minS', '5', /expected minS <= maxS/],
    ['a negative radius', 'perception.zones.intimateM', '-1', /perception\.zones\.intimateM: got -1/],
    ['an angle above 360', 'perception.view.peripheralDeg', '400', /perception\.view\.peripheralDeg: got 400/],
    ['not a number', 'memory.spanS', 'ten', /expected a number/],
  ])('%s is refused with a message; panel and simulation keep their configuration', (_n, path, raw, re) => {
    const host = new SimHost();
    const m = new PanelModel(host);
    const beforePanel = JSON.stringify(m.config);
    const beforeSim = JSON.stringify(host.sim.config);
    const r = m.editField(spec(path, m.config), raw);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(re);
    expect(JSON.stringify(m.config)).toBe(beforePanel);
    expect(JSON.stringify(host.sim.config)).toBe(beforeSim);
  });

  it('all choice weights zero is refused at the last edit', () => {
    const host = new SimHost();
    const m = new PanelModel(host);
    const cats = ['sameGender', 'oppositeGender', 'shops', 'cars', 'other'];
    for (const c of cats.slice(0, 4)) expect(m.editValue(`walking.table.${c}.choice`, 0).ok).toBe(true);
    const last = m.editValue('walking.table.other.choice', 0);
    expect(!last.ok && last.message).toMatch(/all choice probabilities are zero/);
    expect(host.sim.config.walking.table.other.choice).toBe(0.13);
  });

  it('a restart-only value waits: live values still apply, Restart runs the panel configuration', () => {
    const host = new SimHost();
    const m = new PanelModel(host);
    expect(m.editValue('seed', 42)).toEqual({ ok: true, restartNeeded: ['seed'] });
    expect(host.sim.config.seed).toBe(1);
    expect(m.editValue('memory.spanS', 3)).toEqual({ ok: true, restartNeeded: ['seed'] });
    expect(host.sim.config.memory.spanS).toBe(3); // applied live despite the pending seed
    expect(m.editValue('crowd.scale', 2).ok && m.pendingRestart()).toEqual(['seed', 'crowd.scale']);
    m.restart();
    expect(host.restarts).toBe(1);
    expect(host.sim.config.seed).toBe(42);
    expect(host.sim.config.crowd.scale).toBe(2);
    expect(m.pendingRestart()).toEqual([]);
  });

  it('every restart path is one the simulation reports', () => {
    for (const p of RESTART_PATHS) {
      const host = new SimHost();
      const m = new PanelModel(host);
      const v = p === 'scene' ? 'busstop' : p === 'crowd.subjects' ? 3 : p === 'stepHz' ? 30 : p === 'crowd.scale' ? 2 : 9;
      expect(m.editValue(p, v)).toEqual({ ok: true, restartNeeded: [p] });
      const cfg = JSON.parse(JSON.stringify(host.sim.config));
      const parts = p.split('.');
      if (parts.length === 2) cfg[parts[0]!][parts[1]!] = v;
      else cfg[p] = v;
      expect(host.sim.setConfig(cfg)).toEqual([p]);
    }
  });

  it('an unknown scene is refused', () => {
    const m = new PanelModel(new SimHost());
    const r = m.editValue('scene', 'harbour');
    expect(!r.ok && r.message).toMatch(/unknown scene/);
  });

  it('presets change the model, keep the run settings, and validate', () => {
    const host = new SimHost(configWith({ seed: 5, crowd: { scale: 2 } }));
    const m = new PanelModel(host);
    const r = m.setConfig(presetCandidate(presetPatch('none', 'street')!, defaultConfig(), m.config));
    expect(r).toEqual({ ok: true, restartNeeded: [] });
    expect(host.sim.config.behaviour).toBe('none');
    expect(host.sim.config.seed).toBe(5);
    expect(host.sim.config.crowd.scale).toBe(2);
    expect(m.setConfig(presetCandidate(presetPatch('random', 'street')!, defaultConfig(), m.config)).ok && host.sim.config.behaviour).toBe('random');
    m.editValue('walking.table.cars.choice', 0.5);
    expect(m.setConfig(presetCandidate(presetPatch('paper', 'street')!, defaultConfig(), m.config)).ok).toBe(true);
    expect(host.sim.config.walking.table.cars.choice).toBe(0.09);
    expect(host.sim.config.behaviour).toBe('model');
  });
});

describe('PanelModel: repeated commits', () => {
  it('committing the same value again applies nothing (Enter then blur)', () => {
    const host = new SimHost();
    let applied = 0;
    const apply = host.applyConfig.bind(host);
    host.applyConfig = (cfg) => {
      applied++;
      return apply(cfg);
    };
    const m = new PanelModel(host);
    expect(m.editValue('memory.spanS', 3).ok).toBe(true);
    expect(m.editValue('memory.spanS', 3).ok).toBe(true);
    expect(applied).toBe(1);
  });
});
