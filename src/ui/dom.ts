/**
 * Tiny DOM builder for the panel: createElement, attributes and textContent only. Labels,
 * notes and messages (which come from data files and user files) are always text, never markup.
 */
/** The app shell's builder (src/app/dom.ts), under the names the panel uses. */
export { el as h, clear as clearChildren } from '../app/dom';

/** A DOM id from a configuration path: `walking.table.cars.look` -> `field-walking-table-cars-look`. */
export function fieldId(path: string): string {
  return `field-${path.replace(/[^A-Za-z0-9]+/g, '-')}`;
}
