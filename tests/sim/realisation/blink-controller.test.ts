import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { EventBus } from '../../../src/sim/events/event-bus';
import type { BlinkEvent } from '../../../src/sim/events/gaze-event';
import { DEG } from '../../../src/sim/math/det-math';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { BlinkController } from '../../../src/sim/realisation/blink-controller';
import { realisationParams } from '../../../src/sim/realisation/realisation-params';
import { RealisationState } from '../../../src/sim/realisation/realisation-state';
import { World } from '../../../src/sim/world/world';

/** One person's lids driven by the controller alone, with spontaneous blinks switched off unless asked. */
function lids(patch: object = { spontaneousPerMin: 0 }) {
  const p = realisationParams(configWith({ realisation: { blinks: patch } }));
  const world = new World(4);
  const slot = world.add({ kind: 0, x: 0, y: 0 }, 0);
  const st = new RealisationState();
  st.grow(4);
  st.blinkRng[slot] = new RngStreams(1).stream('blinks');
  st.blinkStart[slot] = -Infinity;
  st.blinkEnd[slot] = -Infinity;
  st.pendingBlinkAt[slot] = -1;
  const events = new EventBus();
  const seen: BlinkEvent[] = [];
  events.on((e) => { if (e.type === 'blink') seen.push(e.blink); });
  const bc = new BlinkController();
  bc.initSpontaneous(st, slot, 0, p);
  return { p, world, slot, st, events, seen, bc };
}

describe('BlinkController', () => {
  it('schedules a gaze-evoked blink leadS before the head starts, only for head movements over the threshold', () => {
    const { p, world, slot, st, events, seen, bc } = lids({ spontaneousPerMin: 0, gazeShiftProbability: 1 });
    bc.onGazeShift(st, slot, 1, 1.05, 30 * DEG, p);
    expect(st.pendingBlinkAt[slot]).toBe(-1); // none pending
    bc.onGazeShift(st, slot, 1, 1.05, 40 * DEG, p);
    expect(st.pendingBlinkAt[slot]).toBeCloseTo(1.01, 12);
    // Nothing before its time; then it starts exactly at the scheduled time.
    bc.update(world, st, slot, 1.0, p, true, events);
    expect(seen).toHaveLength(0);
    bc.update(world, st, slot, 1 + 1 / 60, p, true, events);
    expect(seen).toHaveLength(1);
    expect(seen[0]!.start).toBeCloseTo(1.01, 12);
    expect(seen[0]!.cause).toBe('gaze-shift');
    expect(seen[0]!.agent).toBe(world.uid[slot]);
    expect(world.lid[slot]).toBeGreaterThan(0);
  });

  it('a later shift replaces a pending blink (or cancels it when its head movement is small)', () => {
    const { p, slot, st, bc } = lids({ spontaneousPerMin: 0, gazeShiftProbability: 1 });
    bc.onGazeShift(st, slot, 1, 1.05, 40 * DEG, p);
    bc.onGazeShift(st, slot, 1.02, 1.07, 10 * DEG, p);
    expect(st.pendingBlinkAt[slot]).toBe(-1); // none pending
  });

  it('blinks with gazeShiftProbability (binomial, 4 standard deviations)', () => {
    const { p, slot, st, bc } = lids();
    const n = 4000;
    let yes = 0;
    for (let i = 0; i < n; i++) {
      bc.onGazeShift(st, slot, i, i + 0.05, 50 * DEG, p);
      if (st.pendingBlinkAt[slot]! >= 0) yes++;
    }
    const q = p.blinkShiftProbability;
    expect(Math.abs(yes / n - q)).toBeLessThan(4 * Math.sqrt((q * (1 - q)) / n));
  });

  it('closes the lids fully over the first closeFraction of the blink and reopens them over the rest', () => {
    const { p, slot, st, bc } = lids();
    st.blinkStart[slot] = 2;
    st.blinkEnd[slot] = 2.3;
    st.blinkFrom[slot] = 0;
    const cf = p.closeFraction;
    expect(bc.lidAt(st, slot, 1.99, p)).toBe(0);
    expect(bc.lidAt(st, slot, 2, p)).toBe(0);
    expect(bc.lidAt(st, slot, 2 + 0.3 * cf, p)).toBeCloseTo(1, 12);
    expect(bc.lidAt(st, slot, 2.3, p)).toBe(0);
    // Monotone up, then down.
    let prev = -1;
    for (let t = 2; t <= 2 + 0.3 * cf; t += 0.001) { const l = bc.lidAt(st, slot, t, p); expect(l).toBeGreaterThanOrEqual(prev); prev = l; }
    for (let t = 2 + 0.3 * cf + 0.001; t < 2.3; t += 0.001) { const l = bc.lidAt(st, slot, t, p); expect(l).toBeLessThanOrEqual(prev); prev = l; }
  });

  it('defers a spontaneous blink that falls due during another until that one ends', () => {
    const { p, world, slot, st, events, seen, bc } = lids({ spontaneousPerMin: 16 });
    const due = st.nextSpontaneousAt[slot]!;
    st.blinkStart[slot] = due - 0.1;
    st.blinkEnd[slot] = due + 0.2;
    for (let t = due; t < due + 0.5; t += 1 / 60) bc.update(world, st, slot, t, p, true, events);
    expect(seen).toHaveLength(1);
    expect(seen[0]!.cause).toBe('spontaneous');
    expect(seen[0]!.start).toBeCloseTo(due + 0.2, 12);
    // The renewal clock runs from the scheduled time, not the deferred start.
    expect(st.nextSpontaneousAt[slot]!).toBeGreaterThanOrEqual(due + p.refractoryS);
  });
});
