/**
 * Tiny DOM builder for the panel: createElement, attributes and textContent only. Labels,
 * notes and messages (which come from data files and user files) are always text, never markup.
 */
export interface ElProps {
  id?: string;
  className?: string;
  text?: string;
  title?: string;
  attrs?: Record<string, string>;
}

export function h<K extends keyof HTMLElementTagNameMap>(tag: K, props: ElProps = {}, children: (Node | string | null | undefined)[] = []): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (props.id) e.id = props.id;
  if (props.className) e.className = props.className;
  if (props.text !== undefined) e.textContent = props.text;
  if (props.title) e.title = props.title;
  if (props.attrs) for (const [k, v] of Object.entries(props.attrs)) e.setAttribute(k, v);
  for (const c of children) {
    if (c === null || c === undefined) continue;
    e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  }
  return e;
}

/** Removes every child of `e`. */
export function clearChildren(e: Element): void {
  while (e.firstChild) e.removeChild(e.firstChild);
}

/** A DOM id from a configuration path: `walking.table.cars.look` -> `field-walking-table-cars-look`. */
export function fieldId(path: string): string {
  return `field-${path.replace(/[^A-Za-z0-9]+/g, '-')}`;
}
