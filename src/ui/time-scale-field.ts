import { h } from './dom';
import type { PanelHost } from './panel-host';

/** Allowed time scales (simulated seconds per wall second), as the app controller accepts. */
export const TIME_SCALE_MIN = 0.05;
export const TIME_SCALE_MAX = 16;

/**
 * The time scale (not part of the configuration: it changes how fast the run is shown, never
 * its outcome): a number field, refused outside (0.05, 16] with a message.
 */
export function createTimeScaleField(host: PanelHost): { element: HTMLElement; sync(): void } {
  const msg = h('div', { id: 'field-timeScale-msg', className: 'field-msg', attrs: { role: 'alert' } });
  msg.hidden = true;
  const input = h('input', {
    id: 'field-timeScale',
    title: 'Simulated seconds per wall-clock second (display speed only; the run is the same)\nUnit: factor\nDefault from: our assumption (real time)',
    attrs: { type: 'text', inputmode: 'decimal', size: '5', 'data-path': 'timeScale', 'aria-describedby': msg.id },
  });
  const sync = () => {
    if (document.activeElement !== input) input.value = String(host.timeScale());
  };
  input.addEventListener('change', () => {
    const v = Number(input.value.trim().replace(',', '.'));
    if (!(input.value.trim() !== '' && Number.isFinite(v) && v >= TIME_SCALE_MIN && v <= TIME_SCALE_MAX)) {
      input.setAttribute('aria-invalid', 'true');
      msg.textContent = `timeScale: got ${JSON.stringify(input.value)}; expected a number in [${TIME_SCALE_MIN}, ${TIME_SCALE_MAX}]`;
      msg.hidden = false;
      return;
    }
    input.removeAttribute('aria-invalid');
    msg.hidden = true;
    host.setTimeScale(v);
  });
  sync();
  const label = h('label', { text: 'time scale (×)', title: input.title, attrs: { for: input.id } });
  return { element: h('div', { className: 'field time-scale' }, [label, input, msg]), sync };
}
