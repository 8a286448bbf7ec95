import { el } from './dom';

/** The elements of the app shell that other parts fill. */
export interface ShellLayout {
  root: HTMLElement;
  viewport: HTMLDivElement;
  canvas: HTMLCanvasElement;
  toolbar: HTMLDivElement;
  counter: HTMLDivElement;
  /** Right-side container the panel (src/ui) mounts into; collapsible. */
  panel: HTMLElement;
  panelToggle: HTMLButtonElement;
  inspector: HTMLElement;
  help: HTMLDivElement;
  notices: HTMLDivElement;
}

/**
 * Builds the page: a full-window viewport with its canvas, the toolbar on top, the FPS/agents
 * counter, the inspector (bottom left), the collapsible right-side `#panel` container (left empty
 * for the panel engineer's UI), a help popover and a notice line. createElement only.
 */
export function buildShell(root: HTMLElement): ShellLayout {
  const canvas = el('canvas', { id: 'viewport-canvas', attrs: { 'aria-label': 'Scene view', tabindex: '0' } });
  const viewport = el('div', { id: 'viewport' }, [canvas]);
  const toolbar = el('div', { id: 'toolbar', attrs: { role: 'toolbar', 'aria-label': 'Simulation controls' } });
  const counter = el('div', { id: 'counter', attrs: { 'aria-live': 'off' } });
  const inspector = el('aside', { id: 'inspector', className: 'hidden', attrs: { 'aria-label': 'Inspector' } });
  const panelToggle = el('button', { id: 'panel-toggle', text: '⟩', title: 'Collapse or expand the panel', attrs: { type: 'button', 'aria-controls': 'panel', 'aria-expanded': 'true' } });
  const panel = el('aside', { id: 'panel', attrs: { 'aria-label': 'Panel' } });
  const help = el('div', { id: 'help', className: 'hidden', attrs: { role: 'dialog', 'aria-label': 'Keyboard shortcuts' } });
  const notices = el('div', { id: 'notices', attrs: { 'aria-live': 'polite' } });
  const panelWrap = el('div', { id: 'panel-wrap' }, [panelToggle, panel]);
  root.append(viewport, toolbar, counter, inspector, panelWrap, help, notices);
  panelToggle.addEventListener('click', () => {
    const collapsed = panelWrap.classList.toggle('collapsed');
    panelToggle.textContent = collapsed ? '⟨' : '⟩';
    panelToggle.setAttribute('aria-expanded', String(!collapsed));
  });
  return { root, viewport, canvas, toolbar, counter, panel, panelToggle, inspector, help, notices };
}
