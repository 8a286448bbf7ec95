import { el } from './dom';

/** The keyboard shortcuts, as shown in the help popover (and bound in keyboard-shortcuts.ts). */
export const SHORTCUTS: readonly { keys: string; action: string }[] = [
  { keys: 'Space', action: 'Pause / play' },
  { keys: '. or N', action: 'Single step (pauses)' },
  { keys: '1 / 2', action: 'Bus stop / shopping street' },
  { keys: 'O', action: 'Overlays on / off' },
  { keys: 'F', action: 'Follow the selected person' },
  { keys: 'V', action: 'First-person view from the selected subject' },
  { keys: '+ / -', action: 'Faster / slower' },
  { keys: 'Click', action: 'Select a person' },
  { keys: 'Esc', action: 'Deselect (and leave follow / first person)' },
  { keys: '?', action: 'This help' },
];

/** Fills the help popover with the shortcut list and a legend of the overlay colours. */
export function fillHelp(help: HTMLElement, onClose: () => void): void {
  const close = el('button', { className: 'help-close', text: '×', title: 'Close', attrs: { type: 'button' } });
  close.addEventListener('click', onClose);
  const table = el('table');
  for (const s of SHORTCUTS) table.appendChild(el('tr', {}, [el('th', { text: s.keys }), el('td', { text: s.action })]));
  const legend = el('ul', { className: 'legend' });
  const item = (cls: string, text: string) => legend.appendChild(el('li', {}, [el('span', { className: `swatch ${cls}` }), text]));
  item('gaze-choice', 'gaze at a chosen target');
  item('gaze-fallback', 'gaze in a fallback direction');
  item('gaze-interrupted', 'gaze after an interruption');
  item('target', 'entity being looked at');
  item('area1', 'attention area 1 (central view, sensed)');
  item('area2', 'attention area 2 (peripheral view, sensed)');
  item('area3', 'attention area 3 (one system only)');
  item('subject', 'subject (its gaze is the paper’s model)');
  help.append(close, el('h2', { text: 'Keyboard shortcuts' }), table, el('h3', { text: 'Colours' }), legend);
}
