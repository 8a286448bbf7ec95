import { afterEach, describe, expect, it } from 'vitest';
import { SimThread, simThreadOptions } from '../../src/node/sim-thread';
import { cloneJson, configWith } from '../../src/sim/config/defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { runAndRecord } from '../../src/trace/run-and-record';
import { TraceRecorder } from '../../src/trace/trace-recorder';
import { serializeTrace } from '../../src/trace/trace-io';
import type { PerceivedSet, PerceptionParams } from '../../src/sim/attention/potential-targets';
import type { World } from '../../src/sim/world/world';
import type { SimConfig } from '../../src/sim/config/config-schema';
import type { BlinkSink } from '../../src/sim/realisation/realisation-offload';
import type { RealisationState } from '../../src/sim/realisation/realisation-state';

const sims: Simulation[] = [];
afterEach(() => {
  for (const s of sims.splice(0)) s.dispose();
});

/** A simulation of `scene` with `subjects` subjects, with or without the simulation thread. */
function sim(scene: string, subjects: number, thread: boolean): Simulation {
  const s = new Simulation(configWith({ seed: 9, scene, crowd: { subjects } }), getScene(scene), thread ? simThreadOptions() : {});
  sims.push(s);
  return s;
}

/** A SimThread counting the perception jobs started and the sets it handed back, the realisations started and the blinks they recorded. */
class Counting extends SimThread {
  started = 0;
  taken = 0;
  realisations = 0;
  blinksPassed = 0;
  override startRealisation(world: World, state: RealisationState, config: SimConfig, time: number, dt: number, from: number, record: boolean): boolean {
    const ok = super.startRealisation(world, state, config, time, dt, from, record);
    if (ok) this.realisations++;
    return ok;
  }
  override finishRealisation(sink: BlinkSink): void {
    super.finishRealisation((agent, start, end, cause) => {
      this.blinksPassed++;
      sink(agent, start, end, cause);
    });
  }
  override start(world: World, params: PerceptionParams, slots: Int32Array, n: number): boolean {
    const ok = super.start(world, params, slots, n);
    if (ok) this.started += n;
    return ok;
  }
  override take(j: number, out: PerceivedSet): boolean {
    const ok = super.take(j, out);
    if (ok) this.taken++;
    return ok;
  }
}

/** A simulation of `scene` whose thread is `t`, for both perception and realisation. */
function simWith(scene: string, subjects: number, t: Counting): Simulation {
  const s = new Simulation(configWith({ seed: 9, scene, crowd: { subjects } }), getScene(scene), { perceptionOffload: t, realisationOffload: t });
  sims.push(s);
  return s;
}

describe('SimThread: part of each step\'s perception and realisation on a second core', () => {
  it('gives the same trace to the byte as running on the main thread, street and bus stop, while it does most of the ticks and half the subjects\' realisation', () => {
    // The bus stop's behaviour ticks less often (its update frequency): more subjects for enough jobs a step.
    for (const [scene, subjects, seconds] of [['street', 400, 30], ['busstop', 1500, 20]] as const) {
      const plain = serializeTrace(runAndRecord(sim(scene, subjects, false), seconds));
      const counting = new Counting();
      const threaded = serializeTrace(runAndRecord(simWith(scene, subjects, counting), seconds));
      expect(threaded).toBe(plain);
      // It realised the upper half of the subjects in nearly every step (the first has no count
      // yet), and their blinks reached the trace through it.
      expect(counting.realisations, scene).toBeGreaterThan(seconds * 60 - 5);
      expect(counting.blinksPassed, scene).toBeGreaterThan(1000);
      // It really worked: most ticks of the run took their perception from the thread.
      expect(counting.taken, scene).toBeGreaterThan(5000);
      // Jobs of ticks that skip their perception (IdleGazeSystem.perceptionUnread: about 5% of the
      // street's, 25% of the bus stop's) are never taken.
      expect(counting.taken, scene).toBeGreaterThan(0.6 * counting.started);
    }
  }, 120000);

  it('starting with room for 4 jobs and 50 entries, it grows as steps need, and jobs that did not fit are perceived on the main thread: the same trace', () => {
    const plain = serializeTrace(runAndRecord(sim('street', 400, false), 10));
    const counting = new Counting({ jobs: 4, entries: 50 });
    expect(serializeTrace(runAndRecord(simWith('street', 400, counting), 10))).toBe(plain);
    // About 20 jobs a step from the first: it had to grow, and then took most of them.
    expect(counting.taken).toBeGreaterThan(0.6 * counting.started);
  }, 60000);

  it('a live configuration change mid-run reaches the thread: the same trace as on one thread', () => {
    /** 5 s, then faster eyes and head and twice the blink rate, then 10 s more. */
    const record = (s: Simulation): string => {
      const rec = new TraceRecorder(s);
      for (let i = 0; i < 900; i++) {
        if (i === 300) {
          const c = cloneJson(s.config);
          c.realisation.eyes.peakSpeedDegS *= 1.5;
          c.realisation.head.peakSpeedDegS *= 1.5;
          c.realisation.blinks.spontaneousPerMin *= 2;
          expect(s.setConfig(c)).toEqual([]);
        }
        s.step();
        rec.sample();
      }
      s.finish();
      const t = rec.toTrace();
      rec.dispose();
      return serializeTrace(t);
    };
    const plain = record(sim('street', 400, false));
    const counting = new Counting();
    expect(record(simWith('street', 400, counting))).toBe(plain);
    expect(counting.realisations).toBeGreaterThan(850);
    // Not a vacuous change: without it the trace differs.
    const unchanged = sim('street', 400, false);
    expect(serializeTrace(runAndRecord(unchanged, 15))).not.toBe(plain);
  }, 60000);

  it('a thread that stops mid-run leaves the run the same (every tick perceives, every subject is realised on the main thread again)', () => {
    const plain = sim('street', 300, false);
    const threaded = sim('street', 300, true);
    for (let i = 0; i < 600; i++) {
      if (i === 300) threaded.dispose();
      plain.step();
      threaded.step();
    }
    for (const k of ['gazeMode', 'gazeTarget', 'gazeStart', 'gazeEnd', 'headYaw', 'eyeYaw', 'lid'] as const) {
      expect(Array.from(threaded.world[k].subarray(0, threaded.world.count)), k).toEqual(Array.from(plain.world[k].subarray(0, plain.world.count)));
    }
  }, 60000);
});
