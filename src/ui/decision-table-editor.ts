import { h } from './dom';
import { createFieldInput, type CommitFn, type FieldWidget } from './field-widget';
import type { TableLayout } from './panel-layout';
import { getAt } from '../io/config-path';

/**
 * A decision table as a real <table>: one row per target type (waiting: zone / object|person;
 * walking: the five categories), columns Choice, Look, Min s, Max s, Avg s. A refused edit
 * marks its cell (aria-invalid) and shows the message under the table.
 */
export function createDecisionTable(layout: TableLayout, cfg: unknown, onCommit: CommitFn): { element: HTMLElement; widgets: FieldWidget[] } {
  const widgets: FieldWidget[] = [];
  const msg = h('div', { className: 'field-msg table-msg', attrs: { role: 'alert' } });
  msg.hidden = true;
  const head = h('tr', {}, [h('th', { text: 'type', attrs: { scope: 'col' } }), ...layout.columns.map((c) => h('th', { text: c.label, attrs: { scope: 'col' } }))]);
  const body = h('tbody');
  for (const row of layout.rows) {
    const tr = h('tr', {}, [h('th', { text: row.label, attrs: { scope: 'row' } })]);
    for (const col of layout.columns) {
      const spec = row.cells.find((c) => c.path.endsWith(`.${col.key}`));
      const td = h('td');
      if (spec) {
        const w = createFieldInput(spec, getAt(cfg, spec.path), msg, onCommit);
        w.input.setAttribute('aria-label', `${row.label} ${col.label}`);
        td.appendChild(w.input);
        widgets.push(w);
      }
      tr.appendChild(td);
    }
    body.appendChild(tr);
  }
  const table = h('table', { className: 'decision-table', attrs: { 'data-path': layout.path } }, [h('thead', {}, [head]), body]);
  return { element: h('div', { className: 'table-wrap' }, [table, msg]), widgets };
}
