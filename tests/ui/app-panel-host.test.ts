import { describe, expect, it } from 'vitest';
import { AppController } from '../../src/app/app-controller';
import { configWith } from '../../src/sim/config/defaults';
import { setAt } from '../../src/io/config-path';
import { AppPanelHost } from '../../src/ui/app-panel-host';

function makeApp() {
  return new AppController(configWith({ scene: 'street', seed: 3 }), { raf: () => 0, caf: () => undefined, now: () => 0 });
}

/** What the app's loop does per step. */
function run(app: AppController, seconds: number) {
  const n = Math.round(seconds * app.config.stepHz);
  for (let i = 0; i < n; i++) {
    app.sim.step();
    app.trace.afterStep();
  }
}

describe('AppPanelHost over the real app controller', () => {
  it('a live change starts a new trace segment: the export holds the new config and only gazes decided under it', () => {
    const app = makeApp();
    const host = new AppPanelHost(app);
    run(app, 5);
    expect(host.currentTrace()!.gazes.some((g) => g.targetType === 'cars')).toBe(true);
    const t0 = app.sim.time;
    expect(host.applyConfig(setAt(app.config, 'walking.table.cars.look', 0))).toEqual([]);
    expect(host.traceSegmentStart()).toBe(t0);
    run(app, 10);
    const t = host.currentTrace()!;
    expect(t.config.walking.table.cars.look).toBe(0);
    expect(t.gazes.length).toBeGreaterThan(10);
    expect(t.gazes.every((g) => g.start >= t0)).toBe(true);
    expect(t.gazes.filter((g) => g.direction === 'entity' && g.targetType === 'cars')).toEqual([]);
  });

  it('applying the running configuration again keeps the trace segment', () => {
    const app = makeApp();
    const host = new AppPanelHost(app);
    run(app, 1);
    host.applyConfig(JSON.parse(JSON.stringify(app.config)));
    expect(host.traceSegmentStart()).toBe(0);
  });

  it('restart-only values are reported and not applied; an invalid configuration throws and changes nothing', () => {
    const app = makeApp();
    const host = new AppPanelHost(app);
    expect(host.applyConfig(setAt(app.config, 'seed', 9))).toEqual(['seed']);
    expect(app.config.seed).toBe(3);
    const before = JSON.stringify(app.config);
    expect(() => host.applyConfig(setAt(app.config, 'walking.table.cars.look', 2))).toThrow(/walking\.table\.cars\.look/);
    expect(JSON.stringify(app.config)).toBe(before);
  });

  it('simulation events keep flowing across restarts', () => {
    const app = makeApp();
    const host = new AppPanelHost(app);
    let ends = 0;
    host.onSimEvent((e) => {
      if (e.type === 'gaze-end') ends++;
    });
    run(app, 3);
    const first = ends;
    expect(first).toBeGreaterThan(0);
    host.restart(setAt(app.config, 'seed', 4));
    run(app, 3);
    expect(ends).toBeGreaterThan(first);
  });
});
