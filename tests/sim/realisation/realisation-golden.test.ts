import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import type { BlinkEvent } from '../../../src/sim/events/gaze-event';
import { DEG, dcos, dsin } from '../../../src/sim/math/det-math';
import { RngStreams, uniform } from '../../../src/sim/random/rng-streams';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Flag, GazeMode, type World } from '../../../src/sim/world/world';
import { GazeScript, RealisationRig } from './realisation-rig';

/**
 * A 64-bit FNV-1a style digest (two 32-bit lanes) of the exact bits of every person's realised
 * angles and lid after every step, and of every blink event (agent, start, end, cause). Any
 * change of behaviour, down to the last bit of one double, changes it.
 */
class PoseDigest {
  private a = 0x811c9dc5;
  private b = 0x01000193 ^ 0x5bd1e995;
  private readonly f = new Float64Array(1);
  private readonly u = new Uint32Array(this.f.buffer);
  words = 0;

  word(w: number): void {
    this.a = Math.imul(this.a ^ w, 0x01000193) >>> 0;
    this.b = Math.imul(this.b ^ w ^ (this.a >>> 7), 0x5bd1e995) >>> 0;
    this.words++;
  }

  num(x: number): void {
    this.f[0] = x;
    this.word(this.u[0]!);
    this.word(this.u[1]!);
  }

  /** Every active person's torsoYaw, headYaw, headPitch, eyeYaw, eyePitch and lid, in slot order. */
  world(w: World): void {
    for (let s = 0; s < w.count; s++) {
      if ((w.flags[s]! & (Flag.active | Flag.person)) !== (Flag.active | Flag.person)) continue;
      this.word(w.uid[s]!);
      this.num(w.torsoYaw[s]!);
      this.num(w.headYaw[s]!);
      this.num(w.headPitch[s]!);
      this.num(w.eyeYaw[s]!);
      this.num(w.eyePitch[s]!);
      this.num(w.lid[s]!);
    }
  }

  blink(e: BlinkEvent): void {
    this.word(e.agent);
    this.num(e.start);
    this.num(e.end);
    this.word(e.cause === 'gaze-shift' ? 1 : 2);
  }

  get hex(): string {
    return this.a.toString(16).padStart(8, '0') + this.b.toString(16).padStart(8, '0');
  }
}

/**
 * A scripted scenario on the bare RealisationSystem: subjects with random gaze scripts in every
 * idle mode (and the `random` baseline, looking up), non-subjects (shared streams, ambient blink
 * events on), a person tracking a moving point, one looking ahead (fast path), and slot reuse.
 */
function scriptedDigest(): { hex: string; blinks: number; words: number } {
  const rig = new RealisationRig(2024, 'walking', { realisation: { blinks: { ambientEvents: true } } });
  const modes = [GazeMode.entity, GazeMode.ground, GazeMode.random, GazeMode.left, GazeMode.otherSide, GazeMode.ahead];
  for (let i = 0; i < 12; i++) {
    const s = rig.addPerson(i * 15, (i % 3) * 4, (i * 61) % 360, i % 4 !== 3);
    new GazeScript(rig, s, `golden-${i}`, { minS: 0.3, maxS: 5, maxBearingDeg: i % 2 === 0 ? 180 : 60, mode: modes[i % modes.length]!, minH: 0, maxH: i % 6 === 2 ? 6 : 1.7 });
  }
  const tracker = rig.addPerson(300, 0, 90);
  const idle = rig.addPerson(400, 0, 0);
  void idle;
  const w = rig.world;
  const rng = new RngStreams('golden').stream('walk');
  let transient = -1;
  rig.behaviours.push({
    tick() {
      const t = rig.ctx.time;
      // A car passing in front of the tracker, gazed at for its whole pass (a moving target).
      if (rig.ctx.stepIndex % 600 === 1) rig.gazeAt(tracker, GazeMode.entity, -80, 8, 0.8, 9, 7);
      const a = (t % 10) * 0.3 - 1.5;
      w.gazePointX[tracker] = w.posX[tracker]! + 8 * dcos(w.bodyYaw[tracker]! + a);
      w.gazePointY[tracker] = w.posY[tracker]! + 8 * dsin(w.bodyYaw[tracker]! + a);
      // The tracker's body turns slowly as it walks.
      w.bodyYaw[tracker] = w.bodyYaw[tracker]! + 0.2 * DEG;
      // A passer-by comes and goes, so its slot is reused by new uids.
      if (rig.ctx.stepIndex % 450 === 5) {
        if (transient >= 0) w.remove(transient);
        transient = rig.addPerson(500, uniform(rng, -5, 5), uniform(rng, -180, 180), false);
        rig.gazeAt(transient, GazeMode.right, 100, 5, 0, 2);
      }
    },
  });
  const d = new PoseDigest();
  rig.ctx.events.on((e) => { if (e.type === 'blink') d.blink(e.blink); });
  for (let i = 0; i < 60 * 90; i++) {
    rig.step();
    d.world(w);
  }
  return { hex: d.hex, blinks: rig.blinks.length, words: d.words };
}

/** A real Simulation of the street (fixed seed, default crowd) for 20 s, digested after every step. */
function streetDigest(): { hex: string; blinks: number; words: number } {
  const sim = new Simulation(configWith({ seed: 99, scene: 'street' }), getScene('street'));
  const d = new PoseDigest();
  let blinks = 0;
  sim.on((e) => { if (e.type === 'blink') { d.blink(e.blink); blinks++; } });
  for (let i = 0; i < 20 * 60; i++) {
    sim.step();
    d.world(sim.world);
  }
  return { hex: d.hex, blinks, words: d.words };
}

// Golden values recorded with the realisation code before the allocation-free rewrite (issue 8).
// The scripted digest depends only on src/sim/realisation (and world, config, det-math, rng); the
// street digest also on the crowd and behaviour systems: if THEY change, re-record it with the
// reference kept in git history, not by pasting the new value blindly.
describe('RealisationSystem: bit-identical results (golden digests)', () => {
  it('scripted scenario (90 s, 14 people, moving target, slot reuse, ambient blink events)', () => {
    const r = scriptedDigest();
    expect(r.blinks).toBeGreaterThan(100);
    expect(r).toEqual({ hex: 'c56f751eeb06a15f', blinks: 605, words: 1056578 });
  });

  it('street Simulation, seed 99, 20 s', () => {
    // This digest also depends on the crowd and the behaviour (they set the gaze points). It was
    // first recorded from the original realisation code (commit 6e02043 and before) and matched
    // the rewrite bit for bit; it was re-recorded once, with realisation unchanged, after the
    // behaviour kept gazes to their planned end and people got per-flow stream keys; and again,
    // with realisation's rewrite (issue 8, round 1) still bit-identical (the scripted digest above
    // and realisation-reference.test.ts hold it), after upstream changes: crowd avoidance at 15 Hz,
    // perception reused at gaze ends, stratified profiles and decision draws, recalibration; and
    // again (realisation unchanged) after the street's cars arrived stratified and both scenes were
    // recalibrated (the street under the ground-on-decline floor); and again (realisation unchanged)
    // after walkers stopped getting stuck (kerb bollards passed on the sidewalk side, seats reached
    // from the front, a bus door's wider reach, cars at their stop line yielding).
    // Re-record it only for such upstream changes, never for a change in src/sim/realisation.
    const r = streetDigest();
    expect(r.blinks).toBeGreaterThan(10);
    expect(r).toEqual({ hex: '741074d9f9bcbf77', blinks: 192, words: 531539 });
  });
});
