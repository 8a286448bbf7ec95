import { h } from './dom';

/** A collapsible section of the panel (<details>), open by default for the first ones. */
export function createSection(id: string, title: string, open: boolean): { element: HTMLDetailsElement; body: HTMLElement } {
  const body = h('div', { className: 'section-body' });
  const details = h('details', { id: `section-${id}`, className: 'panel-section' }, [h('summary', { text: title }), body]);
  details.open = open;
  return { element: details, body };
}
