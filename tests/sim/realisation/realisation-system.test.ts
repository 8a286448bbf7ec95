import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { DEG } from '../../../src/sim/math/det-math';
import { GazeMode, type GazeModeName } from '../../../src/sim/world/world';
import { GazeScript, RealisationRig, type ScriptedShift } from './realisation-rig';
import { headMovements, PoseRecorder, type HeadMovement } from './realisation-recorder';

const STEP_HZ = 60;
const DT = 1 / STEP_HZ;
/** Relative slack for comparing speeds computed from rounded doubles. */
const FP = 1 + 1e-9;

/** Runs `seconds` of simulated time, recording every person in `slots` after each step. */
function run(rig: RealisationRig, slots: number[], seconds: number): PoseRecorder[] {
  const recs = slots.map((s) => new PoseRecorder(rig.world, s));
  for (const r of recs) r.sample(rig.ctx.time);
  const steps = Math.round(seconds * STEP_HZ);
  for (let i = 0; i < steps; i++) {
    rig.step();
    for (const r of recs) r.sample(rig.ctx.time);
  }
  return recs;
}

/** A rig with `n` subjects spread out, each with its own random gaze script. */
function scriptedRig(seed: number, n: number, opt: ConstructorParameters<typeof GazeScript>[3], patch: unknown = {}) {
  const rig = new RealisationRig(seed, 'walking', patch);
  const slots: number[] = [];
  const scripts: GazeScript[] = [];
  for (let i = 0; i < n; i++) {
    const s = rig.addPerson(i * 20, 0, (i * 47) % 360);
    slots.push(s);
    scripts.push(new GazeScript(rig, s, `subject-${seed}-${i}`, opt));
  }
  return { rig, slots, scripts };
}

describe('RealisationSystem: ranges and speeds', () => {
  // Targets all around (up to 180 degrees), above and below eye level, in the random mode so
  // that upward ranges are exercised too; gazes 0.5-3 s with some long ones for the torso.
  const { rig, slots } = scriptedRig(11, 6, { minS: 0.5, maxS: 4, maxBearingDeg: 180, mode: GazeMode.random, minH: 0, maxH: 6 });
  rig.step();
  for (let i = 0; i < slots.length; i++) rig.world.speedClass[slots[i]!] = i % 3; // every class, twice
  const recs = run(rig, slots, 300);
  const cfg = rig.ctx.config.realisation;
  const scaleOf = (k: number) => [cfg.speedClass.slow, cfg.speedClass.neutral, cfg.speedClass.fast][k]!;

  it('keeps eyes, head and torso within their ranges at every step (and reaches the limits)', () => {
    let eyeYaw = 0, eyeUp = -Infinity, eyeDown = -Infinity, headYaw = 0, headUp = -Infinity, headDown = -Infinity, torso = 0;
    for (const r of recs) {
      for (let i = 0; i < r.length; i++) {
        eyeYaw = Math.max(eyeYaw, Math.abs(r.eyeYaw[i]!));
        eyeUp = Math.max(eyeUp, r.eyePitch[i]!);
        eyeDown = Math.max(eyeDown, -r.eyePitch[i]!);
        headYaw = Math.max(headYaw, Math.abs(r.headYaw[i]!));
        headUp = Math.max(headUp, r.headPitch[i]!);
        headDown = Math.max(headDown, -r.headPitch[i]!);
        torso = Math.max(torso, Math.abs(r.torso[i]!));
      }
    }
    expect(eyeYaw).toBeLessThanOrEqual(cfg.eyes.yawRangeDeg * FP);
    expect(eyeUp).toBeLessThanOrEqual(cfg.eyes.upDeg * FP);
    expect(eyeDown).toBeLessThanOrEqual(cfg.eyes.downDeg * FP);
    expect(headYaw).toBeLessThanOrEqual(cfg.head.yawRangeDeg * FP);
    expect(headUp).toBeLessThanOrEqual(cfg.head.upDeg * FP);
    expect(headDown).toBeLessThanOrEqual(cfg.head.downDeg * FP);
    expect(torso).toBeLessThanOrEqual(cfg.torso.yawRangeDeg * FP);
    // The limits are actually reached, so the bounds above are not vacuous.
    expect(eyeYaw).toBeCloseTo(cfg.eyes.yawRangeDeg, 6);
    expect(eyeUp).toBeCloseTo(cfg.eyes.upDeg, 6);
    expect(headYaw).toBeCloseTo(cfg.head.yawRangeDeg, 6);
    expect(eyeDown).toBeGreaterThan(10);
    expect(headDown).toBeGreaterThan(10);
    expect(torso).toBeGreaterThan(10);
  });

  it('never moves eyes, head or torso faster than their peak speed times the speed-class multiplier', () => {
    // Highest observed speed divided by the person's multiplier, per speed class.
    const eye = [0, 0, 0], head = [0, 0, 0], torso = [0, 0, 0];
    for (const r of recs) {
      const k = rig.world.speedClass[r.slot]!;
      const m = scaleOf(k);
      for (let i = 1; i < r.length; i++) {
        eye[k] = Math.max(eye[k]!, Math.hypot(r.eyeYaw[i]! - r.eyeYaw[i - 1]!, r.eyePitch[i]! - r.eyePitch[i - 1]!) / DT / m);
        head[k] = Math.max(head[k]!, Math.hypot(r.headYaw[i]! - r.headYaw[i - 1]!, r.headPitch[i]! - r.headPitch[i - 1]!) / DT / m);
        torso[k] = Math.max(torso[k]!, Math.abs(r.torso[i]! - r.torso[i - 1]!) / DT / m);
      }
    }
    for (let k = 0; k < 3; k++) {
      expect(eye[k]).toBeLessThanOrEqual(cfg.eyes.peakSpeedDegS * FP);
      expect(head[k]).toBeLessThanOrEqual(cfg.head.peakSpeedDegS * FP);
      expect(torso[k]).toBeLessThanOrEqual(cfg.torso.peakSpeedDegS * FP);
      // Every class reaches (within 1%) its own scaled peak: the multipliers really apply.
      expect(eye[k]).toBeGreaterThan(cfg.eyes.peakSpeedDegS * 0.99);
      expect(head[k]).toBeGreaterThan(cfg.head.peakSpeedDegS * 0.99);
      expect(torso[k]).toBeGreaterThan(cfg.torso.peakSpeedDegS * 0.99);
    }
  });
});

describe('RealisationSystem: eyes first, head later, blinks before the head', () => {
  // Static targets at random bearings within reach of eyes + head (+-120 degrees), at or below
  // eye level, switching every 0.5-3 s (entity gazes as a behaviour would write them).
  const { rig, slots, scripts } = scriptedRig(5, 6, { minS: 0.5, maxS: 3, maxBearingDeg: 120 });
  const recs = run(rig, slots, 600);
  const cfg = rig.ctx.config.realisation;

  /**
   * The head movements (rest to rest, head relative to the body) over `minDeg`, each with the
   * scripted shift that started it (the last one before its onset) and whether a later shift
   * redirected it before it came to rest.
   */
  function largeMovements(minDeg: number) {
    const out: { rec: PoseRecorder; shift: ScriptedShift; move: HeadMovement; single: boolean }[] = [];
    recs.forEach((rec, k) => {
      const shifts = scripts[k]!.shifts;
      for (const move of headMovements(rec, DT)) {
        if (move.amplitudeDeg <= minDeg) continue;
        let j = -1;
        for (let s = 0; s < shifts.length; s++) if (shifts[s]!.time <= move.onset + 1e-9) j = s;
        expect(j).toBeGreaterThanOrEqual(0);
        const next = shifts[j + 1];
        out.push({ rec, shift: shifts[j]!, move, single: next === undefined || next.time >= move.settle });
      }
    });
    return out;
  }

  it('for large shifts, the eyes start first and arrive on the target before the head settles', () => {
    const all = largeMovements(33);
    // Movements that a later shift redirected have no single target to arrive at: judged on the others.
    const single = all.filter((m) => m.single);
    expect(single.length).toBeGreaterThan(100);
    expect(single.length).toBeGreaterThan(0.5 * all.length);
    for (const { rec, shift, move } of single) {
      // The step in which the shift was detected: the eyes already move in it, the head only later.
      const i0 = rec.t.findIndex((t) => t >= shift.time - 1e-9);
      expect(Math.hypot(rec.eyeYaw[i0]! - rec.eyeYaw[i0 - 1]!, rec.eyePitch[i0]! - rec.eyePitch[i0 - 1]!)).toBeGreaterThan(0);
      expect(rec.t[i0]! - DT).toBeLessThan(move.onset);
      // The line of sight reaches the target (within 1 degree) before the head comes to rest.
      let arrive = -1;
      for (let i = i0; i <= move.i1 && arrive < 0; i++) {
        if (Math.hypot(rec.gazeYaw(i) - shift.bearingDeg, rec.gazePitch(i) - shift.pitchDeg) < 1) arrive = i;
      }
      expect(arrive).toBeGreaterThan(-1);
      expect(rec.t[arrive]!).toBeLessThan(move.settle);
    }
  });

  it('starts every large head movement head.latencyS after its gaze shift (to one step)', () => {
    const all = largeMovements(33);
    for (const { shift, move } of all) {
      // Onset is the start of the first moving step.
      expect(move.onset - shift.time).toBeGreaterThanOrEqual(cfg.head.latencyS - DT - 1e-9);
      expect(move.onset - shift.time).toBeLessThanOrEqual(cfg.head.latencyS + DT + 1e-9);
    }
  });

  it('precedes at least 90% of head movements over 33 degrees with a blink starting 0-100 ms before the head moves', () => {
    const all = largeMovements(cfg.blinks.gazeShiftThresholdDeg);
    let covered = 0;
    for (const { rec, move } of all) {
      const uid = rig.world.uid[rec.slot]!;
      if (rig.blinks.some((b) => b.agent === uid && b.start <= move.onset + 1e-9 && b.start >= move.onset - 0.1 - 1e-9)) covered++;
    }
    // gazeShiftProbability is 0.97; with n > 500 movements a share under 90% would be more than
    // 9 binomial standard deviations (sqrt(0.97 * 0.03 / 500) = 0.8%) below it.
    expect(all.length).toBeGreaterThan(500);
    expect(covered / all.length).toBeGreaterThanOrEqual(0.9);
    // Small head movements do not get them: fewer gaze-evoked blinks than gaze shifts.
    const gazeEvoked = rig.blinks.filter((b) => b.cause === 'gaze-shift').length;
    const shifts = scripts.reduce((n, sc) => n + sc.shifts.length, 0);
    expect(gazeEvoked).toBeLessThan(0.9 * shifts);
  });

  it('times gaze-evoked blinks leadS before the head moves', () => {
    const out = largeMovements(cfg.blinks.gazeShiftThresholdDeg);
    const leads: number[] = [];
    for (const { rec, move } of out) {
      const uid = rig.world.uid[rec.slot]!;
      const b = rig.blinks.find((e) => e.agent === uid && e.cause === 'gaze-shift' && Math.abs(e.start - move.onset) < 0.1);
      if (b) leads.push(move.onset - b.start);
    }
    expect(leads.length).toBeGreaterThan(0.85 * out.length);
    for (const l of leads) expect(l).toBeCloseTo(cfg.blinks.leadS, 6);
  });

  it('has a spontaneous blink rate of 12-20 per minute over 10 simulated minutes, for every subject', () => {
    for (const s of slots) {
      const uid = rig.world.uid[s]!;
      const n = rig.blinks.filter((b) => b.agent === uid && b.cause === 'spontaneous').length;
      expect(n / 10).toBeGreaterThanOrEqual(12);
      expect(n / 10).toBeLessThanOrEqual(20);
    }
  });

  it('emits blinks lasting minDurationS..maxDurationS; the lid is closed only within them, closing faster than it opens', () => {
    const [rec] = recs;
    const uid = rig.world.uid[rec!.slot]!;
    const mine = rig.blinks.filter((b) => b.agent === uid).sort((a, b) => a.start - b.start);
    for (const b of mine) {
      expect(b.end - b.start).toBeGreaterThanOrEqual(cfg.blinks.minDurationS - 1e-9);
      expect(b.end - b.start).toBeLessThanOrEqual(cfg.blinks.maxDurationS + 1e-9);
    }
    // Blinks do not overlap in time (one starting during another replaces it), so one pointer suffices.
    let k = 0;
    let maxLid = 0;
    let closedOutside = 0;
    for (let i = 0; i < rec!.length; i++) {
      const t = rec!.t[i]!;
      while (k + 1 < mine.length && mine[k + 1]!.start <= t) k++;
      const b = mine[k];
      const inBlink = b !== undefined && b.start <= t && t < b.end;
      if (!inBlink && rec!.lid[i] !== 0) closedOutside++;
      maxLid = Math.max(maxLid, rec!.lid[i]!);
    }
    expect(closedOutside).toBe(0);
    expect(maxLid).toBeGreaterThan(0.99);
    // Fast close, slower open: for isolated long blinks, the lid peaks before the blink's midpoint.
    let isolated = 0;
    for (let j = 0; j < mine.length; j++) {
      const b = mine[j]!;
      if (b.end - b.start < 0.25) continue;
      if ((j > 0 && mine[j - 1]!.end > b.start) || (j + 1 < mine.length && mine[j + 1]!.start < b.end)) continue;
      let best = -1, tBest = 0;
      for (let i = 0; i < rec!.length; i++) if (rec!.t[i]! >= b.start && rec!.t[i]! < b.end && rec!.lid[i]! > best) { best = rec!.lid[i]!; tBest = rec!.t[i]!; }
      expect(tBest - b.start).toBeLessThan(b.end - tBest);
      expect(best).toBeGreaterThan(0.9);
      isolated++;
    }
    expect(isolated).toBeGreaterThan(10);
  });
});

describe('RealisationSystem: vertical movement', () => {
  const idleModes: GazeModeName[] = ['none', 'entity', 'ground', 'ahead', 'left', 'right', 'otherSide'];

  it.each(idleModes)('never pitches the gaze or the head up in idle mode %s, even at points above the eyes', (name) => {
    const { rig, slots } = scriptedRig(21, 3, { minS: 0.3, maxS: 2.5, maxBearingDeg: 180, mode: GazeMode[name], minH: 0, maxH: 10 });
    const w = rig.world;
    for (let i = 0; i < 90 * STEP_HZ; i++) {
      rig.step();
      for (const s of slots) {
        expect(w.headPitch[s]!).toBeLessThanOrEqual(0);
        expect(w.headPitch[s]! + w.eyePitch[s]!).toBeLessThanOrEqual(0);
      }
    }
  });

  it('lets only the random baseline look up', () => {
    const { rig, slots } = scriptedRig(21, 3, { minS: 0.3, maxS: 2.5, maxBearingDeg: 180, mode: GazeMode.random, minH: 0, maxH: 10 });
    let maxGazeUp = 0;
    for (let i = 0; i < 90 * STEP_HZ; i++) {
      rig.step();
      for (const s of slots) maxGazeUp = Math.max(maxGazeUp, rig.world.headPitch[s]! + rig.world.eyePitch[s]!);
    }
    expect(maxGazeUp / DEG).toBeGreaterThan(10);
  });

  it('looking at the ground pitches both the head and the eyes down, onto the point', () => {
    const rig = new RealisationRig(2);
    const s = rig.addPerson(0, 0, 30);
    rig.step();
    rig.gazeAt(s, GazeMode.ground, 0, 1.5, 0, 3);
    for (let i = 0; i < 3 * STEP_HZ; i++) rig.step();
    const w = rig.world;
    const want = Math.atan2(-w.lookH[s]!, 1.5);
    expect(w.headPitch[s]! / DEG).toBeLessThan(-10);
    expect(w.eyePitch[s]! / DEG).toBeLessThan(-5);
    expect(w.headPitch[s]! + w.eyePitch[s]!).toBeCloseTo(want, 6);
    expect(w.headYaw[s]! + w.eyeYaw[s]! + w.torsoYaw[s]!).toBeCloseTo(0, 6);
  });
});

describe('RealisationSystem: tracking and torso', () => {
  it('tracks a passing car with eyes and head while the gaze lasts, within the speed bounds', () => {
    const rig = new RealisationRig(4);
    const s = rig.addPerson(0, 0, 90); // facing +y, the road at y = 8
    rig.step();
    rig.world.speedClass[s] = 1;
    const w = rig.world;
    let carX = -12;
    const speed = 10;
    rig.behaviours.push({
      tick() {
        carX += speed * DT;
        w.gazePointX[s] = carX;
        w.gazePointY[s] = 8;
        w.gazePointH[s] = 1.62;
      },
    });
    w.gazeMode[s] = GazeMode.entity;
    w.gazeTarget[s] = 7;
    w.gazeStart[s] = rig.ctx.time;
    w.gazeEnd[s] = rig.ctx.time + 2.4;
    const rec = new PoseRecorder(w, s);
    let worst = 0;
    let headTravel = 0;
    for (let i = 0; i < 2.4 * STEP_HZ; i++) {
      rig.step();
      rec.sample(rig.ctx.time);
      const want = Math.atan2(8, carX) / DEG - 90;
      if (i > 0) headTravel += Math.abs(rec.headBodyYaw(i) - rec.headBodyYaw(i - 1));
      if (rig.ctx.time > 0.6) worst = Math.max(worst, Math.abs(rec.gazeYaw(i) - want));
    }
    // After the first saccade, the line of sight stays on the car (the car sweeps about 110 degrees).
    expect(worst).toBeLessThan(1);
    expect(headTravel).toBeGreaterThan(40);
  });

  it('turns the torso only for large, lasting shifts, at most at its peak speed', () => {
    const rig = new RealisationRig(6);
    const s = rig.addPerson(0, 0, 0);
    rig.step();
    rig.world.speedClass[s] = 2;
    const w = rig.world;
    // Large but short gazes (1 s < minGazeS): the torso stays put.
    for (let k = 0; k < 6; k++) {
      rig.gazeAt(s, GazeMode.entity, k % 2 ? 110 : -110, 5, 1.62, 1);
      for (let i = 0; i < STEP_HZ; i++) { rig.step(); expect(w.torsoYaw[s]).toBe(0); }
    }
    // Small but long gazes (30 degrees, 4 s): the torso stays put too.
    rig.gazeAt(s, GazeMode.entity, 30, 5, 1.62, 4);
    for (let i = 0; i < 4 * STEP_HZ; i++) { rig.step(); expect(w.torsoYaw[s]).toBe(0); }
    // Large and lasting (110 degrees, 5 s): the torso turns toward it, at most 12 deg/s.
    rig.gazeAt(s, GazeMode.entity, 110, 5, 1.62, 5);
    let prev = w.torsoYaw[s]!;
    for (let i = 0; i < 5 * STEP_HZ; i++) {
      rig.step();
      expect(Math.abs(w.torsoYaw[s]! - prev) / DT / DEG).toBeLessThanOrEqual(12 * FP);
      prev = w.torsoYaw[s]!;
    }
    expect(w.torsoYaw[s]! / DEG).toBeGreaterThan(30);
    // Head and eyes keep the target while the torso turns.
    expect((w.torsoYaw[s]! + w.headYaw[s]! + w.eyeYaw[s]!) / DEG).toBeCloseTo(110, 4);
  });
});

describe('RealisationSystem: people, events and determinism', () => {
  it('emits blink events for subjects only by default, but moves everyone\'s lids', () => {
    const rig = new RealisationRig(8);
    const subj = rig.addPerson(0, 0, 0, true);
    const amb = rig.addPerson(5, 0, 0, false);
    let ambLid = 0;
    for (let i = 0; i < 60 * STEP_HZ; i++) { rig.step(); ambLid = Math.max(ambLid, rig.world.lid[amb]!); }
    const agents = new Set(rig.blinks.map((b) => b.agent));
    expect(agents.has(rig.world.uid[subj]!)).toBe(true);
    expect(agents.has(rig.world.uid[amb]!)).toBe(false);
    expect(ambLid).toBeGreaterThan(0.5);

    const all = new RealisationRig(8, 'walking', { realisation: { blinks: { ambientEvents: true } } });
    all.addPerson(0, 0, 0, true);
    const amb2 = all.addPerson(5, 0, 0, false);
    for (let i = 0; i < 60 * STEP_HZ; i++) all.step();
    expect(all.blinks.some((b) => b.agent === all.world.uid[amb2]!)).toBe(true);
  });

  it('lets a walker looking ahead come to rest, and still turns its head when its facing turns', () => {
    const rig = new RealisationRig(12);
    const s = rig.addPerson(0, 0, 0, false);
    const w = rig.world;
    let facing = 0;
    // Like the crowd's ambient gaze: walk along the facing, look 3 m ahead at eye height.
    rig.behaviours.push({
      tick() {
        w.posX[s] = w.posX[s]! + 1.4 * Math.cos(w.bodyYaw[s]!) * DT;
        w.posY[s] = w.posY[s]! + 1.4 * Math.sin(w.bodyYaw[s]!) * DT;
        w.gazeMode[s] = GazeMode.ahead;
        w.gazePointX[s] = w.posX[s]! + 3 * Math.cos(facing);
        w.gazePointY[s] = w.posY[s]! + 3 * Math.sin(facing);
        w.gazePointH[s] = w.lookH[s]!;
      },
    });
    w.eyeYaw[s] = 10 * DEG;
    w.headYaw[s] = -20 * DEG;
    for (let i = 0; i < 3 * STEP_HZ; i++) rig.step();
    expect(w.headYaw[s]).toBe(0);
    expect(w.eyeYaw[s]).toBe(0);
    // The body turns 30 degrees right while the gaze point stays ahead of the old facing.
    w.bodyYaw[s] = -30 * DEG;
    for (let i = 0; i < 2 * STEP_HZ; i++) rig.step();
    expect((w.torsoYaw[s]! + w.headYaw[s]! + w.eyeYaw[s]!) / DEG).toBeCloseTo(30, 6);
    expect(w.headYaw[s]! / DEG).toBeGreaterThan(10);
    // And when the point follows the new facing, it comes back.
    facing = -30 * DEG;
    for (let i = 0; i < 2 * STEP_HZ; i++) rig.step();
    expect(Math.abs(w.headYaw[s]!) + Math.abs(w.eyeYaw[s]!)).toBeLessThan(1e-9);
  });

  it('applies a live configuration change from the next step (narrower eye range)', () => {
    const rig = new RealisationRig(13);
    const s = rig.addPerson(0, 0, 0);
    rig.step();
    rig.gazeAt(s, GazeMode.entity, 60, 5, 1.62, 10);
    for (let i = 0; i < 10; i++) rig.step();
    expect(Math.abs(rig.world.eyeYaw[s]!) / DEG).toBeGreaterThan(25);
    rig.ctx.config = configWith({ seed: 13, realisation: { eyes: { yawRangeDeg: 20 } } });
    for (let i = 0; i < 120; i++) {
      rig.step();
      expect(Math.abs(rig.world.eyeYaw[s]!) / DEG).toBeLessThanOrEqual(20 * FP);
    }
  });

  it('leaves non-persons untouched', () => {
    const rig = new RealisationRig(8);
    const car = rig.world.add({ kind: 4, x: 3, y: 3 }, 0);
    rig.world.gazeMode[car] = GazeMode.entity;
    for (let i = 0; i < 120; i++) rig.step();
    expect(rig.world.headYaw[car]).toBe(0);
    expect(rig.world.lid[car]).toBe(0);
  });

  it('is deterministic for a seed and re-initialises a reused slot for its new occupant', () => {
    const trace = (seed: number) => {
      const { rig, slots } = scriptedRig(seed, 3, { minS: 0.5, maxS: 3, maxBearingDeg: 150 });
      const recs = run(rig, slots, 20);
      rig.world.remove(slots[1]!);
      const again = rig.addPerson(100, 0, 0);
      expect(again).toBe(slots[1]);
      const after = run(rig, [again], 20);
      return { recs, after, blinks: rig.blinks, cls: slots.map((s) => rig.world.speedClass[s]) };
    };
    const a = trace(31);
    const b = trace(31);
    expect(JSON.stringify(a)).toBe(JSON.stringify(b));
    // The newcomer looks ahead at rest: none of the previous occupant's motion or blinks carry over.
    const r = a.after[0]!;
    expect(Math.abs(r.headYaw[0]!) + Math.abs(r.eyeYaw[0]!)).toBe(0);
    expect(r.lid[0]).toBe(0);
    const c = trace(32);
    expect(JSON.stringify(c.blinks)).not.toBe(JSON.stringify(a.blinks));
  });

  it('draws speed classes from the situation\'s mix (chi-square, 2 df, p = 0.001)', () => {
    for (const situation of ['waiting', 'walking'] as const) {
      const rig = new RealisationRig(9, situation);
      const n = 3000;
      for (let i = 0; i < n; i++) rig.addPerson(i, 0, 0, i % 10 === 0);
      rig.step();
      const counts = [0, 0, 0];
      for (let s = 0; s < n; s++) counts[rig.world.speedClass[s]!]!++;
      const mix = rig.ctx.config.realisation.speedClassMix[situation];
      const p = [mix.slow, mix.neutral, mix.fast];
      let chi2 = 0;
      for (let k = 0; k < 3; k++) chi2 += (counts[k]! - n * p[k]!) ** 2 / (n * p[k]!);
      expect(chi2).toBeLessThan(13.82);
    }
  });
});
