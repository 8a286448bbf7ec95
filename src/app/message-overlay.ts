import { clear, el } from './dom';

/**
 * A centred message box over the viewport for conditions the user must see: WebGL missing, the
 * simulation loop stopped on an error. Text only (textContent); optional action buttons.
 */
export class MessageOverlay {
  readonly element: HTMLDivElement;
  private readonly box: HTMLDivElement;

  constructor(parent: HTMLElement) {
    this.box = el('div', { className: 'message-box', attrs: { role: 'alertdialog' } });
    this.element = el('div', { id: 'message', className: 'message-overlay hidden' }, [this.box]);
    parent.appendChild(this.element);
  }

  show(title: string, lines: string[], actions: { label: string; run: () => void }[] = []): void {
    clear(this.box);
    this.box.appendChild(el('h2', { text: title }));
    for (const l of lines) this.box.appendChild(el('p', { text: l }));
    if (actions.length > 0) {
      const row = el('div', { className: 'message-actions' });
      for (const a of actions) {
        const b = el('button', { text: a.label, attrs: { type: 'button' } });
        b.addEventListener('click', a.run);
        row.appendChild(b);
      }
      this.box.appendChild(row);
    }
    this.element.classList.remove('hidden');
  }

  hide(): void {
    this.element.classList.add('hidden');
  }

  get visible(): boolean {
    return !this.element.classList.contains('hidden');
  }
}
