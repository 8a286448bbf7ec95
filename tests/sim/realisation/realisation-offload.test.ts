import { describe, expect, it } from 'vitest';
import type { SimConfig } from '../../../src/sim/config/config-schema';
import { configWith } from '../../../src/sim/config/defaults';
import { EventBus } from '../../../src/sim/events/event-bus';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { BLINK_GAZE_SHIFT, BLINK_SPONTANEOUS, type BlinkSink, type RealisationOffload } from '../../../src/sim/realisation/realisation-offload';
import type { RealisationState } from '../../../src/sim/realisation/realisation-state';
import { RealisationSystem } from '../../../src/sim/realisation/realisation-system';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation, SimulationStepError } from '../../../src/sim/simulation';
import { Flag, type World } from '../../../src/sim/world/world';
import { runAndRecord } from '../../../src/trace/run-and-record';
import { serializeTrace } from '../../../src/trace/trace-io';

/**
 * A RealisationOffload on this thread: finishRealisation realises the handed subjects with a
 * RealisationSystem of its own (as the worker thread does), so the split itself is specified
 * here without threads. It also checks what it is handed.
 */
class InlineOffload implements RealisationOffload {
  started = 0;
  handed = 0;
  subjectsBelow = 0;
  blinks = 0;
  failNext = false;
  private dead = false;
  private system: RealisationSystem | null = null;
  private job: { world: World; state: RealisationState; config: SimConfig; time: number; dt: number; from: number; record: boolean } | null = null;

  startRealisation(world: World, state: RealisationState, config: SimConfig, time: number, dt: number, from: number, record: boolean): boolean {
    if (this.dead) return false;
    expect(world.shared && state.shared).toBe(true);
    for (let s = 0; s < world.count; s++) {
      const f = world.flags[s]!;
      if ((f & (Flag.active | Flag.person | Flag.subject)) !== (Flag.active | Flag.person | Flag.subject)) continue;
      if (s >= from) {
        // Every handed subject was seen by the main thread first (its streams are drawn there).
        expect(state.uid[s], `slot ${s}`).toBe(world.uid[s]);
        this.handed++;
      } else this.subjectsBelow++;
    }
    this.job = { world, state, config, time, dt, from, record };
    this.started++;
    return true;
  }

  finishRealisation(sink: BlinkSink): void {
    const j = this.job!;
    this.job = null;
    if (this.failNext) {
      // As SimThread: the step fails, later starts return false.
      this.dead = true;
      throw new Error('the other thread failed');
    }
    this.system ??= new RealisationSystem({ config: j.config, rng: new RngStreams(j.config.seed), world: j.world });
    const bus = new EventBus();
    const recorded: [number, number, number, number][] = [];
    if (j.record) bus.on((e) => { if (e.type === 'blink') recorded.push([e.blink.agent, e.blink.start, e.blink.end, e.blink.cause === 'gaze-shift' ? BLINK_GAZE_SHIFT : BLINK_SPONTANEOUS]); });
    this.system.realiseSubjects(j.world, j.state, j.config, j.time, j.dt, j.from, bus);
    for (const [a, s, e, c] of recorded) {
      this.blinks++;
      sink(a, s, e, c);
    }
  }

  dispose(): void {}
}

function run(offload: InlineOffload | null, patch: object, seconds: number): string {
  const cfg = configWith({ seed: 5, scene: 'street', crowd: { subjects: 300 }, ...patch });
  const sim = new Simulation(cfg, getScene('street'), offload ? { realisationOffload: offload } : {});
  return serializeTrace(runAndRecord(sim, seconds));
}

describe('RealisationSystem with a RealisationOffload: the upper subjects realised elsewhere', () => {
  it('gives the same trace to the byte, blinks included, handing over about offloadShare (0.55) of the subjects each step', () => {
    const plain = run(null, {}, 20);
    const off = new InlineOffload();
    expect(run(off, {}, 20)).toBe(plain);
    // Every step but the first (which has no count of subjects yet).
    expect(off.started).toBe(20 * 60 - 1);
    const share = off.handed / (off.handed + off.subjectsBelow);
    expect(share).toBeGreaterThan(0.5);
    expect(share).toBeLessThan(0.6);
    // 300 subjects blinking about 17 times a minute, half of them handed over: some 800 blinks.
    expect(off.blinks).toBeGreaterThan(500);
  });

  it('keeps everyone on this thread while passers-by emit blink events too (their shared stream fixes the order)', () => {
    const patch = { realisation: { blinks: { ambientEvents: true } } };
    const plain = run(null, patch, 5);
    const off = new InlineOffload();
    expect(run(off, patch, 5)).toBe(plain);
    expect(off.started).toBe(0);
  });

  it('a failure of the other thread fails the step; the next steps realise everyone here', () => {
    const off = new InlineOffload();
    const sim = new Simulation(configWith({ seed: 5, scene: 'street', crowd: { subjects: 300 } }), getScene('street'), { realisationOffload: off });
    sim.step();
    sim.step();
    off.failNext = true;
    expect(() => sim.step()).toThrow(SimulationStepError);
    const started = off.started;
    expect(() => sim.step()).not.toThrow();
    expect(off.started).toBe(started);
  });
});
