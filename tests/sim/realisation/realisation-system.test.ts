import { describe, expect, it } from 'vitest';
import { DEG } from '../../../src/sim/math/det-math';
import { GazeMode, type GazeModeName } from '../../../src/sim/world/world';
import { GazeScript, RealisationRig } from './realisation-rig';
import { headMovements, PoseRecorder } from './realisation-recorder';

const STEP_HZ = 60;
const DT = 1 / STEP_HZ;
/** Relative slack for comparing speeds computed from rounded doubles. */
const FP = 1 + 1e-9;

/** Runs `seconds` of simulated time, recording every person in `slots` after each step. */
function run(rig: RealisationRig, slots: number[], seconds: number): PoseRecorder[] {
  const recs = slots.map((s) => new PoseRecorder(rig.world, s));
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
    let maxEyeYaw = 0, maxEyeUp = 0, maxEyeDown = 0, maxHeadYaw = 0, maxTorso = 0;
    for (const r of recs) {
      for (let i = 0; i < r.length; i++) {
        expect(Math.abs(r.eyeYaw[i]!)).toBeLessThanOrEqual(cfg.eyes.yawRangeDeg * FP);
        expect(r.eyePitch[i]!).toBeLessThanOrEqual(cfg.eyes.upDeg * FP);
        expect(r.eyePitch[i]!).toBeGreaterThanOrEqual(-cfg.eyes.downDeg * FP);
        expect(Math.abs(r.headYaw[i]!)).toBeLessThanOrEqual(cfg.head.yawRangeDeg * FP);
        expect(r.headPitch[i]!).toBeLessThanOrEqual(cfg.head.upDeg * FP);
        expect(r.headPitch[i]!).toBeGreaterThanOrEqual(-cfg.head.downDeg * FP);
        expect(Math.abs(r.torso[i]!)).toBeLessThanOrEqual(cfg.torso.yawRangeDeg * FP);
        maxEyeYaw = Math.max(maxEyeYaw, Math.abs(r.eyeYaw[i]!));
        maxEyeUp = Math.max(maxEyeUp, r.eyePitch[i]!);
        maxEyeDown = Math.max(maxEyeDown, -r.eyePitch[i]!);
        maxHeadYaw = Math.max(maxHeadYaw, Math.abs(r.headYaw[i]!));
        maxTorso = Math.max(maxTorso, Math.abs(r.torso[i]!));
      }
    }
    // The limits are actually hit, so the checks above are not vacuous.
    expect(maxEyeYaw).toBeCloseTo(cfg.eyes.yawRangeDeg, 6);
    expect(maxEyeUp).toBeCloseTo(cfg.eyes.upDeg, 6);
    expect(maxHeadYaw).toBeGreaterThan(60);
    expect(maxEyeDown).toBeGreaterThan(10);
    expect(maxTorso).toBeGreaterThan(10);
  });

  it('never moves eyes, head or torso faster than their peak speed times the speed-class multiplier', () => {
    const seenEye = [0, 0, 0], seenHead = [0, 0, 0], seenTorso = [0, 0, 0];
    for (const r of recs) {
      const k = rig.world.speedClass[r.slot]!;
      const m = scaleOf(k);
      for (let i = 1; i < r.length; i++) {
        const eye = Math.hypot(r.eyeYaw[i]! - r.eyeYaw[i - 1]!, r.eyePitch[i]! - r.eyePitch[i - 1]!) / DT;
        const head = Math.hypot(r.headYaw[i]! - r.headYaw[i - 1]!, r.headPitch[i]! - r.headPitch[i - 1]!) / DT;
        const torso = Math.abs(r.torso[i]! - r.torso[i - 1]!) / DT;
        expect(eye).toBeLessThanOrEqual(cfg.eyes.peakSpeedDegS * m * FP);
        expect(head).toBeLessThanOrEqual(cfg.head.peakSpeedDegS * m * FP);
        expect(torso).toBeLessThanOrEqual(cfg.torso.peakSpeedDegS * m * FP);
        seenEye[k] = Math.max(seenEye[k]!, eye / m);
        seenHead[k] = Math.max(seenHead[k]!, head / m);
        seenTorso[k] = Math.max(seenTorso[k]!, torso / m);
      }
    }
    // Every class reaches (within 1%) its own scaled peak: the multipliers really apply.
    for (let k = 0; k < 3; k++) {
      expect(seenEye[k]).toBeGreaterThan(cfg.eyes.peakSpeedDegS * 0.99);
      expect(seenHead[k]).toBeGreaterThan(cfg.head.peakSpeedDegS * 0.99);
      expect(seenTorso[k]).toBeGreaterThan(cfg.torso.peakSpeedDegS * 0.99);
    }
  });
});

describe('RealisationSystem: eyes first, head later, blinks before the head', () => {
  // Static targets at random bearings within reach of eyes + head (+-120 degrees), at or below
  // eye level, switching every 0.5-3 s (entity gazes as a behaviour would write them).
  const { rig, slots, scripts } = scriptedRig(5, 6, { minS: 0.5, maxS: 3, maxBearingDeg: 120 });
  const recs = run(rig, slots, 600);
  const cfg = rig.ctx.config.realisation;

  /** The head movements over `minDeg` caused by exactly one scripted gaze shift, with that shift. */
  function singleShiftMovements(minDeg: number) {
    const out: { rec: PoseRecorder; shift: (typeof scripts)[number]['shifts'][number]; move: ReturnType<typeof headMovements>[number] }[] = [];
    let merged = 0;
    let total = 0;
    recs.forEach((rec, k) => {
      const shifts = scripts[k]!.shifts;
      for (const move of headMovements(rec, DT)) {
        if (move.amplitudeDeg <= minDeg) continue;
        total++;
        // The shift that started it: the last one before the onset.
        let j = -1;
        for (let s = 0; s < shifts.length; s++) if (shifts[s]!.time <= move.onset + 1e-9) j = s;
        const next = shifts[j + 1];
        // Exclude movements that a later shift redirected before they came to rest.
        if (j < 0 || (next !== undefined && next.time < move.settle)) { merged++; continue; }
        out.push({ rec, shift: shifts[j]!, move });
      }
    });
    return { out, merged, total };
  }

  it('for large shifts, the eyes start first and arrive on the target before the head settles', () => {
    const { out, total } = singleShiftMovements(33);
    expect(out.length).toBeGreaterThan(100);
    expect(out.length).toBeGreaterThan(0.6 * total);
    let checked = 0;
    for (const { rec, shift, move } of out) {
      // Index of the step in which the shift was detected.
      const i0 = rec.t.findIndex((t) => t >= shift.time - 1e-9);
      // Eyes: the first movement after the shift happens in the step of the shift itself.
      const eyeOnset = rec.t.findIndex((t, i) => i > i0 - 1 && i > 0 && Math.hypot(rec.eyeYaw[i]! - rec.eyeYaw[i - 1]!, rec.eyePitch[i]! - rec.eyePitch[i - 1]!) > 1e-6);
      expect(rec.t[eyeOnset]! - DT).toBeLessThan(move.onset);
      // The line of sight reaches the target (within 1 degree) before the head comes to rest.
      let arrive = -1;
      for (let i = i0; i <= move.i1 + 1 && i < rec.length; i++) {
        if (Math.hypot(rec.gazeYaw(i) - shift.bearingDeg, rec.gazePitch(i) - shift.pitchDeg) < 1) { arrive = i; break; }
      }
      expect(arrive).toBeGreaterThan(-1);
      expect(rec.t[arrive]!).toBeLessThan(move.settle);
      checked++;
    }
    expect(checked).toBe(out.length);
  });

  it('the head starts moving head.latencyS after the gaze shift', () => {
    const { out } = singleShiftMovements(33);
    for (const { shift, move } of out) {
      // Movement onset is the start of the first moving step: detection time + latency, to one step.
      expect(move.onset - shift.time).toBeGreaterThanOrEqual(cfg.head.latencyS - DT - 1e-9);
      expect(move.onset - shift.time).toBeLessThanOrEqual(cfg.head.latencyS + DT + 1e-9);
    }
  });

  it('precedes at least 90% of head movements over 33 degrees with a blink starting 0-100 ms before the head moves', () => {
    const { out } = singleShiftMovements(cfg.blinks.gazeShiftThresholdDeg);
    let covered = 0;
    for (const { rec, move } of out) {
      const uid = rig.world.uid[rec.slot]!;
      const lead = rig.blinks.some((b) => b.agent === uid && b.start <= move.onset + 1e-9 && b.start >= move.onset - 0.1 - 1e-9);
      if (lead) covered++;
    }
    // gazeShiftProbability is 0.97: with n > 100 movements, fewer than 90% would be a > 3-sigma event.
    expect(out.length).toBeGreaterThan(100);
    expect(covered / out.length).toBeGreaterThanOrEqual(0.9);
    // And small head movements do not get them: a gaze-evoked blink needs a planned head movement over 33 deg.
    const gazeEvoked = rig.blinks.filter((b) => b.cause === 'gaze-shift').length;
    const shifts = scripts.reduce((n, s) => n + s.shifts.length, 0);
    expect(gazeEvoked).toBeLessThan(shifts);
  });

  it('times gaze-evoked blinks leadS before the head moves', () => {
    const { out } = singleShiftMovements(cfg.blinks.gazeShiftThresholdDeg);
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
    let k = 0;
    let maxLid = 0;
    for (let i = 0; i < rec!.length; i++) {
      const t = rec!.t[i]!;
      while (k < mine.length && mine[k]!.end <= t) k++;
      const inBlink = mine.some((b) => b.start <= t && t < b.end);
      if (!inBlink) expect(rec!.lid[i]).toBe(0);
      maxLid = Math.max(maxLid, rec!.lid[i]!);
    }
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
