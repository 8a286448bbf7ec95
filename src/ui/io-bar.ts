import { EXPORT_KINDS, type ExportKind } from '../io/export-files';
import { h } from './dom';

/** What the export/import bar asks the panel to do. */
export interface IoActions {
  exportFile(kind: ExportKind): Promise<void>;
  importConfig(file: File): Promise<void>;
  importTrace(file: File): Promise<void>;
  importObservations(file: File): Promise<void>;
  shareLink(): Promise<void>;
}

const EXPORT_LABELS: Record<ExportKind, [string, string]> = {
  config: ['Config JSON', 'The panel configuration as JSON (importable here and by the CLI with --config)'],
  trace: ['Trace JSON', 'The trace of the current run since the last configuration change (versioned format; schema in data/schema/trace.schema.json)'],
  csv: ['Gazes CSV', 'One row per gaze, for spreadsheets'],
  bml: ['Gazes BML', 'The gazes as BML 1.0 <gaze> behaviours, one <bml> block per subject'],
  eaf: ['ELAN', 'The run as an ELAN annotation file (EAF 3.0; docs/annotation-scheme.md): per subject its gazes, potential targets, eyes, head, torso, eyelids'],
};

/**
 * Export buttons (configuration, trace, gazes CSV, gazes BML, ELAN), imports (configuration, trace,
 * observations to compare with: hidden file inputs behind buttons), the share-link button, and a message line for import
 * errors (role alert, id import-message).
 */
export function createIoBar(actions: IoActions): { element: HTMLElement; message: HTMLElement; setBusy(kind: string | null): void } {
  const message = h('div', { id: 'import-message', className: 'field-msg', attrs: { role: 'alert' } });
  message.hidden = true;
  const buttons: HTMLButtonElement[] = [];
  const exportRow = h('div', { className: 'io-row' }, [h('span', { className: 'io-label', text: 'Export' })]);
  for (const kind of Object.keys(EXPORT_KINDS) as ExportKind[]) {
    const [label, title] = EXPORT_LABELS[kind];
    const b = h('button', { text: label, title, attrs: { type: 'button', 'data-export': kind } });
    b.addEventListener('click', () => void actions.exportFile(kind));
    buttons.push(b);
    exportRow.appendChild(b);
  }
  const cfgInput = h('input', { id: 'import-config-input', attrs: { type: 'file', accept: '.json,application/json', hidden: '' } });
  const traceInput = h('input', { id: 'import-trace-input', attrs: { type: 'file', accept: '.json,.ndjson,application/json', hidden: '' } });
  const cfgBtn = h('button', { text: 'Config…', title: 'Import a configuration JSON (validated; a bad file changes nothing)', attrs: { type: 'button', 'data-import': 'config' } });
  const traceBtn = h('button', { text: 'Trace…', title: 'Import a trace (JSON or NDJSON) and replay it with a timeline', attrs: { type: 'button', 'data-import': 'trace' } });
  const obsInput = h('input', { id: 'import-observations-input', attrs: { type: 'file', accept: '.eaf,.json,application/xml,application/json', hidden: '' } });
  const obsBtn = h('button', { text: 'Observations…', title: 'Compare the live statistics with other observations: an ELAN .eaf file of the annotation scheme or an observed-tables JSON (npm run observe --json)', attrs: { type: 'button', 'data-import': 'observations' } });
  obsBtn.addEventListener('click', () => obsInput.click());
  obsInput.addEventListener('change', () => {
    const f = obsInput.files?.[0];
    obsInput.value = '';
    if (f) void actions.importObservations(f);
  });
  cfgBtn.addEventListener('click', () => cfgInput.click());
  traceBtn.addEventListener('click', () => traceInput.click());
  cfgInput.addEventListener('change', () => {
    const f = cfgInput.files?.[0];
    cfgInput.value = '';
    if (f) void actions.importConfig(f);
  });
  traceInput.addEventListener('change', () => {
    const f = traceInput.files?.[0];
    traceInput.value = '';
    if (f) void actions.importTrace(f);
  });
  const share = h('button', { id: 'panel-share', text: 'Share link', title: 'Put the configuration in the page URL (#config=...) and copy the link', attrs: { type: 'button' } });
  share.addEventListener('click', () => void actions.shareLink());
  const importRow = h('div', { className: 'io-row' }, [h('span', { className: 'io-label', text: 'Import' }), cfgBtn, traceBtn, obsBtn, cfgInput, traceInput, obsInput, share]);
  const status = h('span', { className: 'io-status', attrs: { 'aria-live': 'polite' } });
  exportRow.appendChild(status);
  return {
    element: h('div', { className: 'io-bar' }, [exportRow, importRow, message]),
    message,
    setBusy(kind: string | null) {
      for (const b of buttons) b.disabled = kind !== null;
      status.textContent = kind ? `building ${kind}…` : '';
    },
  };
}
