import { describe, expect, it } from 'vitest';
import study1 from '../../data/paper/study1.json';
import study2 from '../../data/paper/study2.json';
import { defaultConfig, mergeConfig } from '../../src/sim/config/defaults';
import { validateConfig } from '../../src/sim/config/validate-config';
import { calibratedPatch, calibratedPatches, observedPresets, presetPatch } from '../../src/ui/presets';

describe('presets (data/presets/*.json overlaid on the defaults)', () => {
  it('every preset gives a valid configuration', () => {
    for (const name of ['paper', 'none', 'random'] as const) {
      const r = validateConfig(mergeConfig(defaultConfig(), presetPatch(name, 'street')));
      expect(r.ok, name).toBe(true);
    }
  });

  it("the paper preset holds the paper's numbers as printed (Tables 1 and 2)", () => {
    const cfg = mergeConfig(defaultConfig(), presetPatch('paper', 'street'));
    for (const row of study2.table2.rows.filter((r) => ['sameGender', 'oppositeGender', 'shops', 'cars'].includes(r.row))) {
      const t = cfg.walking.table[row.row as 'cars'];
      expect([t.choice, t.minS, t.maxS, t.avgS], row.row).toEqual([row.printedShare, row.minDurationS, row.maxDurationS, row.meanDurationS]);
    }
    expect(cfg.walking.fallback.weights.ground).toBe(0.25);
    expect(cfg.walking.fallback.weights.otherSide).toBe(0.16);
    for (const c of study1.table1.cells) {
      const t = cfg.waiting.table[c.zone as 'social'][c.type as 'person'];
      expect(t.look, `${c.zone}.${c.type}`).toBe(c.share);
      if (c.meanDurationS !== null) expect(t.avgS).toBe(c.meanDurationS);
    }
    expect(cfg.walking.durationDistribution).toBe('uniform');
  });

  it('the baselines switch the behaviour only', () => {
    expect(presetPatch('none', 'street')).toEqual({ behaviour: 'none' });
    expect(presetPatch('random', 'street')).toEqual({ behaviour: 'random' });
  });

  it('calibrated: the config part of a calibration file, metadata left out; none for an uncalibrated scene', () => {
    expect(calibratedPatch({ config: { walking: { table: { cars: { look: 0.4 } } } }, distance: 0.02, command: 'npm run calibrate' })).toEqual({ walking: { table: { cars: { look: 0.4 } } } });
    expect(calibratedPatch({ walking: { updateHz: 5 }, fit: { distance: 0.1 } })).toEqual({ walking: { updateHz: 5 } });
    expect(calibratedPatch({ fit: 1 })).toBeNull();
    expect(presetPatch('calibrated', 'street', calibratedPatches({ '../../data/calibrated/street.json': { config: { memory: { spanS: 4 } } } }))).toEqual({ behaviour: 'model', memory: { spanS: 4 } });
    const both = calibratedPatches({ 'x/street.json': { config: { walking: { updateHz: 5 }, memory: { spanS: 4 } } }, 'x/busstop.json': { config: { waiting: { updateHz: 2 }, memory: { spanS: 6 } } } });
    expect(presetPatch('calibrated', 'street', both)).toEqual({ behaviour: 'model', walking: { updateHz: 5 }, waiting: { updateHz: 2 }, memory: { spanS: 4 } });
    expect(presetPatch('calibrated', 'busstop', both)).toMatchObject({ memory: { spanS: 6 } });
    expect(presetPatch('calibrated', 'busstop', {})).toBeNull();
  });

  it('the shipped calibration files (if any) give valid configurations', () => {
    for (const [scene, patch] of Object.entries(calibratedPatches())) {
      const r = validateConfig(mergeConfig(defaultConfig(), { ...patch, scene }));
      expect(r.ok, scene).toBe(true);
    }
  });

  it('presets calibrate --observed wrote: by name, over every scene\'s calibration, only files with observations and a config', () => {
    const files = {
      'x/paper.json': { walking: { look: 1 } },
      'x/my-station.json': { scenario: 'metro', observed: { name: 'my-station', label: 'Observed: my-station.eaf' }, config: { waiting: { table: { social: { person: { look: 0.7 } } } } } },
    };
    const list = observedPresets(files);
    expect(list.map((p) => [p.name, p.scenario, p.label])).toEqual([['my-station', 'metro', 'Observed: my-station.eaf']]);
    const cal = calibratedPatches({ 'x/busstop.json': { config: { waiting: { table: { social: { person: { look: 0.4, avgS: 20 } } } } } } });
    expect(presetPatch('my-station', 'metro', cal, list)).toEqual({ behaviour: 'model', waiting: { table: { social: { person: { look: 0.7, avgS: 20 } } } } });
  });
});
