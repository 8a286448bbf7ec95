import { h } from './dom';
import { PRESET_LABELS, type PresetName } from './presets';

const TITLES: Record<PresetName, string> = {
  paper: "The paper's numbers as given (Tables 1 and 2 as look / choice probabilities and durations); values the paper lacks keep their defaults",
  calibrated: 'The calibrated inputs for this scene (data/calibrated/<scene>.json, from npm run calibrate)',
  none: 'Baseline: no gaze (the paper compares against it)',
  random: 'Baseline: purely random gaze (the paper compares against it)',
};

/** Buttons for the presets and Reset to defaults; presets keep the run settings (scene, seed, crowd). */
export function createPresetBar(onPreset: (name: PresetName) => void, onReset: () => void): HTMLElement {
  const bar = h('div', { className: 'preset-bar', attrs: { role: 'group', 'aria-label': 'Presets' } });
  for (const name of Object.keys(PRESET_LABELS) as PresetName[]) {
    const b = h('button', { text: PRESET_LABELS[name], title: TITLES[name], attrs: { type: 'button', 'data-preset': name } });
    b.addEventListener('click', () => onPreset(name));
    bar.appendChild(b);
  }
  const reset = h('button', { id: 'panel-reset', text: 'Reset to defaults', title: 'Every value back to data/defaults.json (a restart follows if the seed, scene or crowd change)', attrs: { type: 'button' } });
  reset.addEventListener('click', onReset);
  bar.appendChild(reset);
  return bar;
}
