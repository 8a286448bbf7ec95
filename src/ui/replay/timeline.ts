import { h } from '../dom';

/**
 * The replay timeline: a range input to scrub (0.05 s steps), play/pause, the time, and Exit.
 * `onSeek` is called with the time in seconds on every move and while playing.
 */
export class Timeline {
  readonly element: HTMLElement;
  readonly range: HTMLInputElement;
  private readonly label: HTMLElement;
  private readonly playBtn: HTMLButtonElement;
  private playing = false;
  private raf = 0;
  private last = -1;
  private duration = 0;

  constructor(private readonly onSeek: (t: number) => void, onExit: () => void, private readonly speed: () => number) {
    this.range = h('input', { id: 'replay-range', attrs: { type: 'range', min: '0', max: '0', step: '0.05', value: '0', 'aria-label': 'replay time, seconds' } });
    this.label = h('span', { id: 'replay-time', className: 'replay-time' });
    this.playBtn = h('button', { id: 'replay-play', text: 'Play', attrs: { type: 'button' } });
    const exit = h('button', { id: 'replay-exit', text: 'Exit replay', attrs: { type: 'button' } });
    this.range.addEventListener('input', () => this.seek(Number(this.range.value)));
    this.playBtn.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    exit.addEventListener('click', () => {
      this.pause();
      onExit();
    });
    this.element = h('div', { id: 'replay-bar', className: 'replay-bar' }, [h('strong', { text: 'Replay ' }), this.playBtn, this.range, this.label, exit]);
    this.element.hidden = true;
  }

  open(durationS: number, title: string): void {
    this.duration = durationS;
    this.range.max = String(durationS);
    this.element.hidden = false;
    this.element.title = title;
    this.seek(0);
  }

  close(): void {
    this.pause();
    this.element.hidden = true;
  }

  seek(t: number): void {
    const c = Math.min(Math.max(0, t), this.duration);
    this.range.value = String(c);
    this.label.textContent = `${c.toFixed(2)} / ${this.duration.toFixed(2)} s`;
    this.onSeek(c);
  }

  play(): void {
    if (this.playing) return;
    this.playing = true;
    this.playBtn.textContent = 'Pause';
    this.last = -1;
    const tick = (now: number) => {
      if (!this.playing) return;
      const dt = this.last < 0 ? 0 : (now - this.last) / 1000;
      this.last = now;
      const t = Number(this.range.value) + dt * this.speed();
      this.seek(t);
      if (t >= this.duration) this.pause();
      else this.raf = requestAnimationFrame(tick);
    };
    this.raf = requestAnimationFrame(tick);
  }

  pause(): void {
    this.playing = false;
    this.playBtn.textContent = 'Play';
    cancelAnimationFrame(this.raf);
  }
}
