import { h } from './dom';
import { PRESET_LABELS, type ObservedPreset, type PresetName } from './presets';

const TITLES: Record<PresetName, string> = {
  paper: "The paper's numbers as given (Tables 1 and 2 as look / choice probabilities and durations); values the paper lacks keep their defaults",
  calibrated: 'The calibrated inputs for this scene (data/calibrated/<scene>.json, from npm run calibrate)',
  none: 'Baseline: no gaze (the paper compares against it)',
  random: 'Baseline: purely random gaze (the paper compares against it)',
};

/** Buttons for the presets (and those calibrated to other observations) and Reset to defaults; presets keep the run settings (scene, seed, crowd). */
export function createPresetBar(onPreset: (name: string) => void, onReset: () => void, observed: readonly ObservedPreset[] = []): HTMLElement {
  const bar = h('div', { className: 'preset-bar', attrs: { role: 'group', 'aria-label': 'Presets' } });
  const buttons: [string, string, string][] = [
    ...(Object.keys(PRESET_LABELS) as PresetName[]).map((n): [string, string, string] => [n, PRESET_LABELS[n], TITLES[n]]),
    ...observed.map((p): [string, string, string] => [p.name, p.name, `Calibrated to ${p.label} for the ${p.scenario} scene (data/presets/${p.name}.json, from npm run calibrate --observed)`]),
  ];
  for (const [name, label, title] of buttons) {
    const b = h('button', { text: label, title, attrs: { type: 'button', 'data-preset': name } });
    b.addEventListener('click', () => onPreset(name));
    bar.appendChild(b);
  }
  const reset = h('button', { id: 'panel-reset', text: 'Reset to defaults', title: 'Every value back to data/defaults.json (a restart follows if the seed, scene or crowd change)', attrs: { type: 'button' } });
  reset.addEventListener('click', onReset);
  bar.appendChild(reset);
  return bar;
}
