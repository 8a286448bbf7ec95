/**
 * A one-line progress bar on stderr, redrawn in place; silent unless enabled (the CLIs enable
 * it when stderr is a terminal or --progress is given, so that CI logs stay clean). Reads wall
 * time for the elapsed/remaining estimate (the CLI, not the simulation).
 */
export class ProgressBar {
  private readonly startMs = Date.now();
  private lastDraw = -1;
  constructor(private readonly label: string, private readonly enabled: boolean, private readonly stream: NodeJS.WriteStream = process.stderr) {}

  /** Draws the bar for `fraction` done (0..1), with an optional detail text. */
  update(fraction: number, detail = ''): void {
    if (!this.enabled) return;
    const pct = Math.floor(Math.max(0, Math.min(1, fraction)) * 100);
    if (pct === this.lastDraw) return;
    if (!this.stream.isTTY && pct % 10 !== 0) return;
    this.lastDraw = pct;
    const width = 30;
    const full = Math.round((pct / 100) * width);
    const elapsed = (Date.now() - this.startMs) / 1000;
    const eta = fraction > 0 ? (elapsed / fraction) * (1 - fraction) : 0;
    const line = `${this.label} [${'#'.repeat(full)}${'.'.repeat(width - full)}] ${String(pct).padStart(3)}% ${elapsed.toFixed(0)}s elapsed, ~${eta.toFixed(0)}s left ${detail}`;
    this.stream.write(this.stream.isTTY ? `\r${line}\x1b[K` : `${line}\n`);
  }

  /** Ends the bar's line. */
  done(): void {
    if (this.enabled && this.stream.isTTY) this.stream.write('\n');
  }
}
