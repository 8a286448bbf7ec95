import { describe, expect, it } from 'vitest';
import { AppController } from '../../src/app/app-controller';
import { configWith } from '../../src/sim/config/defaults';

/** A controller driven by a hand-cranked animation frame and a fake clock. */
function harness(scene = 'busstop') {
  let cb: ((t: number) => void) | null = null;
  let clock = 0;
  const app = new AppController(configWith({ scene }), {
    raf: (f) => {
      cb = f;
      return 1;
    },
    caf: () => {
      cb = null;
    },
    now: () => clock,
  });
  let t = 0;
  /** Runs one animation frame `ms` after the previous one. */
  const frame = (ms: number) => {
    t += ms;
    const f = cb;
    cb = null;
    f?.(t);
  };
  return { app, frame, advanceClock: (ms: number) => (clock += ms) };
}

describe('AppController', () => {
  it('steps at the fixed rate from frame times, and a long frame (hidden tab) does not make it jump', () => {
    const { app, frame } = harness();
    app.start();
    frame(0);
    for (let i = 0; i < 60; i++) frame(1000 / 60);
    const after1s = app.sim.stepIndex;
    expect(Math.abs(after1s - 60)).toBeLessThanOrEqual(1);
    frame(60_000);
    // Clamped to 0.1 s: 6 steps, not 3600.
    expect(app.sim.stepIndex - after1s).toBe(6);
  });

  it('pause stops stepping; single step runs exactly one step; time scale multiplies', () => {
    const { app, frame } = harness();
    app.start();
    frame(0);
    app.setPaused(true);
    for (let i = 0; i < 10; i++) frame(1000 / 60);
    expect(app.sim.stepIndex).toBe(0);
    app.stepOnce();
    expect(app.sim.stepIndex).toBe(1);
    app.setPaused(false);
    app.setTimeScale(2);
    const s0 = app.sim.stepIndex;
    for (let i = 0; i < 30; i++) frame(1000 / 60);
    expect(app.sim.stepIndex - s0).toBe(60);
    expect(() => app.setTimeScale(0)).toThrow(/time scale 0/);
  });

  it('a crash in a step stops the loop, reports an error, and keeps the trace so far exportable', () => {
    const { app, frame } = harness();
    const errors: string[] = [];
    app.on('error', (e) => errors.push(e.message));
    app.start();
    frame(0);
    for (let i = 0; i < 30; i++) frame(1000 / 60);
    const good = app.sim.stepIndex;
    const real = app.sim.step.bind(app.sim);
    let calls = 0;
    app.sim.step = () => {
      if (++calls === 3) throw new Error('boom');
      real();
    };
    for (let i = 0; i < 10; i++) frame(1000 / 60);
    expect(errors).toEqual(['Error: boom']);
    expect(app.crashed?.message).toBe('Error: boom');
    expect(app.paused).toBe(true);
    const stopped = app.sim.stepIndex;
    expect(stopped).toBeGreaterThan(good);
    for (let i = 0; i < 10; i++) frame(1000 / 60);
    app.stepOnce();
    expect(app.sim.stepIndex).toBe(stopped);
    const trace = app.trace.exportTrace();
    expect(trace).not.toBeNull();
    expect(trace!.scene).toBe('busstop');
    // A restart clears the crash.
    app.restart();
    expect(app.crashed).toBeNull();
    expect(app.sim.stepIndex).toBe(0);
  });

  it('applies a configuration live, reports fields that need a restart, and rejects a bad one untouched', () => {
    const { app } = harness();
    const cfg = app.config;
    expect(app.applyConfig({ ...cfg, memory: { ...cfg.memory, spanS: 5 } })).toEqual({ ok: true, applied: 'live' });
    expect(app.config.memory.spanS).toBe(5);
    const r = app.applyConfig({ ...app.config, seed: 99 });
    expect(r).toEqual({ ok: true, applied: 'restart-needed', restartNeeded: ['seed'] });
    expect(app.config.seed).toBe(1);
    const bad = app.applyConfig({ ...app.config, stepHz: -3 });
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.error).toMatch(/stepHz/);
    expect(app.config.stepHz).toBe(60);
  });

  it('switches scenes (a restart) and tells observers; selection and inspection go by uid', () => {
    const { app } = harness('street');
    const seen: string[] = [];
    app.on('restart', (e) => seen.push(e.scene));
    app.setScene('busstop');
    expect(seen).toEqual(['busstop']);
    expect(app.scene.name).toBe('busstop');
    expect(() => app.setScene('moon')).toThrow(/Unknown scene "moon"/);
    app.advance(2);
    const w = app.sim.world;
    let subject = -1;
    for (let i = 0; i < w.count; i++) if (w.isActive(i) && w.has(i, 2)) { subject = i; break; }
    expect(subject).toBeGreaterThanOrEqual(0);
    const uid = w.uid[subject]!;
    app.select(uid);
    expect(app.selectedUid).toBe(uid);
    expect(app.selectedSlot()).toBe(subject);
    const info = app.inspect(uid);
    expect(info?.uid).toBe(uid);
    app.select(123456789);
    expect(app.selectedUid).toBeNull();
  });
});
