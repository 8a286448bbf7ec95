import { h } from './dom';

/** "Restart needed" with the fields waiting for it and a Restart button; hidden when nothing waits. */
export class RestartBanner {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;
  readonly button: HTMLButtonElement;

  constructor(onRestart: () => void) {
    this.text = h('span', { className: 'restart-text' });
    this.button = h('button', { id: 'panel-restart', text: 'Restart', attrs: { type: 'button' } });
    this.button.addEventListener('click', onRestart);
    this.element = h('div', { id: 'panel-restart-banner', className: 'restart-banner', attrs: { role: 'status' } }, [this.text, this.button]);
    this.update([]);
  }

  update(pending: readonly string[]): void {
    this.element.hidden = pending.length === 0;
    this.text.textContent = pending.length ? `Restart needed for: ${pending.join(', ')}` : '';
  }
}
