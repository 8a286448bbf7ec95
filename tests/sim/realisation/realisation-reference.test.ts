import { describe, expect, it } from 'vitest';
import type { BlinkEvent } from '../../../src/sim/events/gaze-event';
import { DEG, dcos, dsin } from '../../../src/sim/math/det-math';
import { RngStreams, uniform } from '../../../src/sim/random/rng-streams';
import { RealisationSystem } from '../../../src/sim/realisation/realisation-system';
import type { SimContext, SimSystem } from '../../../src/sim/sim-context';
import { Flag, GazeMode } from '../../../src/sim/world/world';
import { GazeScript, RealisationRig } from './realisation-rig';
import { ReferenceRealisation } from './reference-realisation';

const POSE = ['torsoYaw', 'headYaw', 'headPitch', 'eyeYaw', 'eyePitch', 'lid'] as const;

/**
 * A scripted scene on a rig whose realisation system `make` builds: subjects with random gaze
 * scripts in every mode (targets behind, above and below the eyes), passers-by (shared streams,
 * ambient blink events), walkers whose gaze point keeps its offset to the bit (cached
 * arctangents), a tracker of a moving point, a person turning on the spot, slot reuse, and a
 * live configuration change half way.
 */
function scene(make: (ctx: SimContext) => SimSystem): { rig: RealisationRig; blinks: BlinkEvent[] } {
  const rig = new RealisationRig(77, 'walking', { realisation: { blinks: { ambientEvents: true } } }, make);
  const modes = [GazeMode.entity, GazeMode.ground, GazeMode.random, GazeMode.left, GazeMode.otherSide, GazeMode.ahead, GazeMode.none, GazeMode.right];
  for (let i = 0; i < 16; i++) {
    const s = rig.addPerson(i * 12, (i % 4) * 3, (i * 47) % 360, i % 3 !== 2);
    new GazeScript(rig, s, `ref-${i}`, { minS: 0.2, maxS: 4, maxBearingDeg: i % 2 === 0 ? 180 : 70, mode: modes[i % modes.length]!, minH: 0, maxH: i % 4 === 1 ? 5 : 1.7 });
  }
  const w = rig.world;
  const walkers = [rig.addPerson(300, 0, 0, false), rig.addPerson(310, 4, 90), rig.addPerson(320, -4, 200, false)];
  const tracker = rig.addPerson(400, 0, 90);
  const turner = rig.addPerson(450, 0, 0);
  const rng = new RngStreams('reference').stream('walk');
  let transient = -1;
  rig.behaviours.push({
    tick() {
      const step = rig.ctx.stepIndex;
      const t = rig.ctx.time;
      // Walkers: straight lines, the gaze point at a fixed offset ahead (the same relative point
      // to the bit as long as the sums round alike), turning now and then.
      for (const s of walkers) {
        if (step % 240 === 17) w.bodyYaw[s] = w.bodyYaw[s]! + uniform(rng, -60, 60) * DEG;
        const yaw = w.bodyYaw[s]!;
        w.posX[s] = w.posX[s]! + 0.02 * dcos(yaw);
        w.posY[s] = w.posY[s]! + 0.02 * dsin(yaw);
        w.gazeMode[s] = step % 600 < 300 ? GazeMode.ahead : GazeMode.ground;
        w.gazePointX[s] = w.posX[s]! + 3 * dcos(yaw);
        w.gazePointY[s] = w.posY[s]! + 3 * dsin(yaw);
        w.gazePointH[s] = w.gazeMode[s] === GazeMode.ahead ? w.lookH[s]! : 0;
      }
      if (step % 500 === 1) rig.gazeAt(tracker, GazeMode.entity, -80, 8, 0.8, 7, 9);
      const a = (t % 10) * 0.3 - 1.5;
      w.gazePointX[tracker] = w.posX[tracker]! + 8 * dcos(w.bodyYaw[tracker]! + a);
      w.gazePointY[tracker] = w.posY[tracker]! + 8 * dsin(w.bodyYaw[tracker]! + a);
      // Turning on the spot while looking at a fixed point behind the start facing.
      if (step === 2) rig.gazeAt(turner, GazeMode.entity, 170, 6, 1.2, 1000, 11);
      w.bodyYaw[turner] = w.bodyYaw[turner]! + 0.5 * DEG;
      if (step % 400 === 5) {
        if (transient >= 0) w.remove(transient);
        transient = rig.addPerson(500, uniform(rng, -5, 5), uniform(rng, -180, 180), false);
        rig.gazeAt(transient, GazeMode.right, 100, 5, 0, 2);
      }
      // A live configuration change: other ranges, speeds and blink rate from here on.
      if (step === 2400) rig.ctx.config = { ...rig.ctx.config, realisation: { ...rig.ctx.config.realisation, head: { ...rig.ctx.config.realisation.head, peakSpeedDegS: 60, yawRangeDeg: 70 }, blinks: { ...rig.ctx.config.realisation.blinks, spontaneousPerMin: 30 } } };
    },
  });
  return { rig, blinks: rig.blinks };
}

/** The first slot and pose field whose bits differ between the two worlds, or null. */
function firstDifference(a: RealisationRig, b: RealisationRig): string | null {
  const wa = a.world;
  const wb = b.world;
  if (wa.count !== wb.count) return `count ${wa.count} vs ${wb.count}`;
  for (let s = 0; s < wa.count; s++) {
    if ((wa.flags[s]! & (Flag.active | Flag.person)) !== (Flag.active | Flag.person)) continue;
    if (wa.speedClass[s] !== wb.speedClass[s]) return `slot ${s} speedClass`;
    for (const k of POSE) {
      if (!Object.is(wa[k][s], wb[k][s])) return `slot ${s} ${k}: ${wa[k][s]} vs ${wb[k][s]}`;
    }
  }
  return null;
}

describe('RealisationSystem matches the controller-by-controller reference loop bit for bit', () => {
  it('every pose value after every step and every blink event, 80 s of a scripted scene', () => {
    const sys = scene((ctx) => new RealisationSystem(ctx));
    const ref = scene((ctx) => new ReferenceRealisation(ctx));
    let moved = 0;
    for (let i = 0; i < 60 * 80; i++) {
      sys.rig.step();
      ref.rig.step();
      const d = firstDifference(sys.rig, ref.rig);
      if (d !== null) expect.fail(`step ${i + 1}: ${d}`);
      if (sys.rig.world.eyeYaw[0] !== 0) moved++;
    }
    // The scene really moves and blinks (a comparison of two idle worlds would prove nothing).
    expect(moved).toBeGreaterThan(1000);
    expect(sys.blinks.length).toBeGreaterThan(100);
    expect(sys.blinks.some((e) => e.cause === 'gaze-shift')).toBe(true);
    expect(sys.blinks).toEqual(ref.blinks);
  });
});
