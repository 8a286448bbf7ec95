import { h } from './dom';
import type { StatsRow } from './running-stats';

const ROW_H = 18;
const LABEL_W = 104;
const TEXT_W = 96;
const SIM_COLOUR = '#2f7de1';
const PAPER_COLOUR = '#e0a030';

/**
 * A small live bar chart on a 2D canvas (no library): per target type, the simulated share
 * (blue) above the paper's or the imported observations' (amber), and the mean durations as text. The rows are also kept
 * as text in a hidden table for assistive technology and tests.
 */
export class StatsChart {
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly caption: HTMLElement;
  private readonly table: HTMLTableElement;
  private readonly refKey: HTMLElement;

  constructor() {
    this.canvas = h('canvas', { className: 'stats-canvas', attrs: { width: '320', height: '160', role: 'img', 'aria-label': 'share of gaze time per target type, simulation and paper' } });
    this.caption = h('div', { className: 'stats-caption' });
    this.table = h('table', { className: 'stats-table visually-hidden' });
    this.refKey = h('span', { className: 'legend-key legend-paper', text: 'paper' });
    const legend = h('div', { className: 'stats-legend' }, [h('span', { className: 'legend-key legend-sim', text: 'simulation' }), ' ', this.refKey]);
    this.element = h('div', { className: 'stats-chart', id: 'stats-chart' }, [this.caption, this.canvas, legend, this.table]);
  }

  /** Redraws for the given rows; `title` says what the share means, `ref` what the amber bars are (the paper, or observed). */
  draw(rows: readonly StatsRow[], title: string, gazes: number, ref = 'paper'): void {
    this.caption.textContent = `${title} (${gazes} gazes)`;
    this.refKey.textContent = ref;
    const dpr = typeof window !== 'undefined' ? Math.min(2, window.devicePixelRatio || 1) : 1;
    const cssW = 320;
    const cssH = rows.length * ROW_H + 4;
    if (this.canvas.width !== cssW * dpr || this.canvas.height !== cssH * dpr) {
      this.canvas.width = cssW * dpr;
      this.canvas.height = cssH * dpr;
      this.canvas.style.width = `${cssW}px`;
      this.canvas.style.height = `${cssH}px`;
    }
    const ctx = this.canvas.getContext('2d');
    if (ctx) {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.clearRect(0, 0, cssW, cssH);
      ctx.font = '11px system-ui, sans-serif';
      ctx.textBaseline = 'middle';
      const barW = cssW - LABEL_W - TEXT_W;
      const max = Math.max(0.05, ...rows.map((r) => Math.max(r.share ?? 0, r.paperShare ?? 0)));
      rows.forEach((r, i) => {
        const y = i * ROW_H + 2;
        ctx.fillStyle = '#333';
        ctx.fillText(r.label, 2, y + ROW_H / 2, LABEL_W - 4);
        if (r.share !== null) {
          ctx.fillStyle = SIM_COLOUR;
          ctx.fillRect(LABEL_W, y + 2, (r.share / max) * barW, 6);
        }
        if (r.paperShare !== null) {
          ctx.fillStyle = PAPER_COLOUR;
          ctx.fillRect(LABEL_W, y + 9, (r.paperShare / max) * barW, 6);
        }
        ctx.fillStyle = '#333';
        ctx.fillText(`${fmtS(r.meanS)} | ${fmtS(r.paperMeanS)}`, LABEL_W + barW + 4, y + ROW_H / 2, TEXT_W - 4);
      });
    }
    while (this.table.firstChild) this.table.removeChild(this.table.firstChild);
    this.table.appendChild(h('tr', {}, ['type', 'share', `${ref} share`, 'mean s', `${ref} mean s`, 'gazes'].map((t) => h('th', { text: t }))));
    for (const r of rows) {
      this.table.appendChild(h('tr', { attrs: { 'data-key': r.key } }, [r.label, fmtP(r.share), fmtP(r.paperShare), fmtS(r.meanS), fmtS(r.paperMeanS), String(r.count)].map((t) => h('td', { text: t }))));
    }
  }
}

function fmtS(v: number | null): string {
  return v === null ? '-' : `${v.toFixed(2)}s`;
}
function fmtP(v: number | null): string {
  return v === null ? '-' : `${(v * 100).toFixed(1)}%`;
}
