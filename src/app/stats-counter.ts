import type { AppController } from './app-controller';
import { el } from './dom';

/**
 * The FPS / agents counter: frames per second, people and subjects, the wall time of one
 * simulation step (ms), stepping time per frame, draw calls and triangles, simulated time, and a
 * warning when the simulation cannot keep up with real time. Refreshed a few times a second.
 */
export class StatsCounter {
  private readonly line1: HTMLDivElement;
  private readonly line2: HTMLDivElement;
  private readonly warn: HTMLDivElement;
  private last = -1;

  constructor(private readonly root: HTMLElement) {
    this.line1 = el('div', { id: 'counter-main' });
    this.line2 = el('div', { id: 'counter-render' });
    this.warn = el('div', { id: 'counter-warn', className: 'hidden' });
    root.append(this.line1, this.line2, this.warn);
  }

  update(app: AppController, render: { drawCalls: number; triangles: number; people: number }, nowMs: number): void {
    if (this.last >= 0 && nowMs - this.last < 250) return;
    this.last = nowMs;
    const s = app.stats;
    this.line1.textContent = `${s.fps.toFixed(0)} fps · ${render.people} people · ${app.subjectCount()} subjects · t ${app.sim.time.toFixed(1)} s`;
    this.line2.textContent = `sim step ${s.simMs.toFixed(2)} ms (${s.simFrameMs.toFixed(1)} ms/frame) · ${render.drawCalls} draw calls · ${(render.triangles / 1000).toFixed(0)}k tris`;
    const slow = !app.paused && !app.crashed && (s.behind || s.speedRatio < 0.9);
    this.warn.textContent = slow ? `slower than real time: ${(s.speedRatio * app.timeScale).toFixed(2)}× (the simulation cannot keep up)` : '';
    this.warn.classList.toggle('hidden', !slow);
    this.root.classList.toggle('paused', app.paused);
  }
}
