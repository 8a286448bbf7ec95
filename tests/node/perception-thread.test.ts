import { afterEach, describe, expect, it } from 'vitest';
import { PerceptionThread } from '../../src/node/perception-thread';
import { configWith } from '../../src/sim/config/defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { runAndRecord } from '../../src/trace/run-and-record';
import { serializeTrace } from '../../src/trace/trace-io';
import type { PerceivedSet, PerceptionParams } from '../../src/sim/attention/potential-targets';
import type { World } from '../../src/sim/world/world';

const sims: Simulation[] = [];
afterEach(() => {
  for (const s of sims.splice(0)) s.dispose();
});

/** A simulation of `scene` with `subjects` subjects, with or without the perception thread. */
function sim(scene: string, subjects: number, thread: boolean): Simulation {
  const s = new Simulation(configWith({ seed: 9, scene, crowd: { subjects } }), getScene(scene), thread ? { perceptionOffload: new PerceptionThread() } : {});
  sims.push(s);
  return s;
}

/** Wraps a PerceptionThread, counting the jobs started and the sets it handed back. */
class Counting extends PerceptionThread {
  started = 0;
  taken = 0;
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

describe('PerceptionThread: part of each step\'s perception on a second core', () => {
  it('gives the same trace to the byte as perceiving on the main thread, street and bus stop, while it does most of the ticks', () => {
    // The bus stop's behaviour ticks less often (its update frequency): more subjects for enough jobs a step.
    for (const [scene, subjects, seconds] of [['street', 400, 30], ['busstop', 1500, 20]] as const) {
      const plain = serializeTrace(runAndRecord(sim(scene, subjects, false), seconds));
      const counting = new Counting();
      const s = new Simulation(configWith({ seed: 9, scene, crowd: { subjects } }), getScene(scene), { perceptionOffload: counting });
      sims.push(s);
      const threaded = serializeTrace(runAndRecord(s, seconds));
      expect(threaded).toBe(plain);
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
    const s = new Simulation(configWith({ seed: 9, scene: 'street', crowd: { subjects: 400 } }), getScene('street'), { perceptionOffload: counting });
    sims.push(s);
    expect(serializeTrace(runAndRecord(s, 10))).toBe(plain);
    // About 20 jobs a step from the first: it had to grow, and then took most of them.
    expect(counting.taken).toBeGreaterThan(0.6 * counting.started);
  }, 60000);

  it('a thread that stops mid-run leaves the run the same (every tick perceives on the main thread again)', () => {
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
