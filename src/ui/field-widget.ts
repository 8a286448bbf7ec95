import { formatFieldValue, type FieldSpec } from './field-spec';
import { tooltipOf } from './config-docs';
import { fieldId, h } from './dom';

/** A field's control in the DOM, with the hooks the panel needs. */
export interface FieldWidget {
  readonly spec: FieldSpec;
  /** The input element (has data-path). */
  readonly input: HTMLInputElement | HTMLSelectElement;
  /** Shows a value from the configuration (clears any error). */
  show(value: unknown): void;
  /** Shows or clears a refusal message at the field (aria-invalid + message text). */
  setError(message: string | null): void;
}

/** Called when the user commits a value (Enter, blur, a checkbox or select change). */
export type CommitFn = (spec: FieldSpec, raw: string) => void;

/**
 * Builds the input of one field: a number box, a checkbox or a select, with data-path, a
 * tooltip giving the note, the unit and the source, and aria wiring to its message element
 * (given by the caller, so a table can put messages under the table).
 */
export function createFieldInput(spec: FieldSpec, value: unknown, messageEl: HTMLElement, onCommit: CommitFn): FieldWidget {
  const title = tooltipOf(spec.path, spec.doc);
  const id = fieldId(spec.path);
  let input: HTMLInputElement | HTMLSelectElement;
  if (spec.input === 'enum') {
    const sel = h('select', { id, title, attrs: { 'data-path': spec.path } });
    for (const o of spec.options ?? []) sel.appendChild(h('option', { text: o, attrs: { value: o } }));
    sel.addEventListener('change', () => onCommit(spec, sel.value));
    input = sel;
  } else if (spec.input === 'boolean') {
    const cb = h('input', { id, title, attrs: { type: 'checkbox', 'data-path': spec.path } });
    cb.addEventListener('change', () => onCommit(spec, cb.checked ? 'true' : 'false'));
    input = cb;
  } else {
    const box = h('input', { id, title, attrs: { type: 'text', inputmode: spec.input === 'number' ? 'decimal' : 'numeric', 'data-path': spec.path, size: '6', autocomplete: 'off', spellcheck: 'false' } });
    if (spec.min !== undefined) box.setAttribute('data-min', String(spec.min));
    if (spec.max !== undefined) box.setAttribute('data-max', String(spec.max));
    if (spec.input === 'nullable-integer') box.placeholder = 'scene default';
    if (spec.input === 'fixed') box.readOnly = true;
    box.addEventListener('change', () => onCommit(spec, box.value));
    box.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') onCommit(spec, box.value);
      if (ev.key === 'Escape') widget.show(lastShown);
    });
    input = box;
  }
  if (!messageEl.id) messageEl.id = `${id}-msg`;
  input.setAttribute('aria-describedby', messageEl.id);
  let lastShown: unknown = value;
  const widget: FieldWidget = {
    spec,
    input,
    show(v: unknown) {
      lastShown = v;
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = v === true;
      else input.value = formatFieldValue(v);
      widget.setError(null);
    },
    setError(message: string | null) {
      if (message === null) {
        input.removeAttribute('aria-invalid');
        input.classList.remove('invalid');
        if (messageEl.dataset.errorFor === spec.path) {
          messageEl.textContent = '';
          delete messageEl.dataset.errorFor;
          messageEl.hidden = true;
        }
      } else {
        input.setAttribute('aria-invalid', 'true');
        input.classList.add('invalid');
        messageEl.textContent = message;
        messageEl.dataset.errorFor = spec.path;
        messageEl.hidden = false;
      }
    },
  };
  widget.show(value);
  return widget;
}

/** A labelled row: label (with unit), the input, and its message line. */
export function createFieldRow(spec: FieldSpec, value: unknown, onCommit: CommitFn): { row: HTMLElement; widget: FieldWidget } {
  const msg = h('div', { className: 'field-msg', attrs: { role: 'alert' } });
  msg.hidden = true;
  const widget = createFieldInput(spec, value, msg, onCommit);
  const unit = spec.doc && spec.doc.unit !== 'none' && spec.input !== 'boolean' ? ` (${spec.doc.unit})` : '';
  const label = h('label', { text: `${spec.label}${unit}`, title: widget.input.title, attrs: { for: widget.input.id } });
  const src = spec.doc ? h('span', { className: `src src-${spec.doc.source}`, text: spec.doc.source === 'paper' ? 'P' : spec.doc.source === 'outside' ? 'O' : 'A', title: `default from: ${spec.doc.source}` }) : null;
  const row = h('div', { className: 'field' }, [label, widget.input, src, msg]);
  return { row, widget };
}
