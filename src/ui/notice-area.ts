import { h } from './dom';

export type NoticeLevel = 'info' | 'warning' | 'error';

/**
 * The panel's notice line: messages about ignored stored state or links, imports, exports.
 * Each notice is text (never markup), has a level and can be dismissed.
 */
export class NoticeArea {
  readonly element = h('div', { id: 'panel-notices', className: 'panel-notices', attrs: { 'aria-live': 'polite' } });

  /** Shows a notice; `key` replaces an earlier notice with the same key. Returns the element. */
  show(level: NoticeLevel, text: string, key?: string): HTMLElement {
    if (key) this.clear(key);
    const close = h('button', { text: '×', title: 'Dismiss', className: 'notice-close', attrs: { type: 'button', 'aria-label': 'Dismiss' } });
    const n = h('div', { className: `notice notice-${level}`, attrs: { role: level === 'error' ? 'alert' : 'status', ...(key ? { 'data-key': key } : {}) } }, [h('span', { className: 'notice-text', text }), close]);
    close.addEventListener('click', () => n.remove());
    this.element.appendChild(n);
    return n;
  }

  clear(key: string): void {
    for (const n of [...this.element.querySelectorAll(`[data-key="${CSS.escape(key)}"]`)]) n.remove();
  }
}
