import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PerceivedSet } from '../../../src/sim/attention/potential-targets';
import { DIRECTION_AREA, DIRECTION_ZONE, findInterrupter, interrupts } from '../../../src/sim/decision/watchfulness';
import { configWith } from '../../../src/sim/config/defaults';
import { Zone } from '../../../src/sim/perception/social-perception';
import { Kind } from '../../../src/sim/world/entity-kind';
import { addObject, addPerson, gazeEvents, harness } from '../behaviour/gaze-test-world';

const watch = configWith({}).watchfulness;

/** A set of eligible potential targets given as [slot, area, zone]. */
function setOf(rows: [number, number, number][]): PerceivedSet {
  const set = new PerceivedSet(4);
  for (const [slot, area, zone] of rows) {
    const i = set.push(slot, slot + 100, Kind.person, zone, area, 1, 1, 1, 0, 0);
    set.potential[i] = 1;
    set.eligible[i] = 1;
  }
  return set;
}
const prevOf = (slots: number[]) => Int32Array.from(slots.flatMap((s) => [s, s + 100]));

/** findInterrupter written plainly: each entry looked up in the last tick's list by a linear search. */
function naiveInterrupter(set: PerceivedSet, prev: Int32Array, prevCount: number, curArea: number, curZone: number, w: typeof watch): number {
  if (!w.enabled || (!w.higherArea && !w.closerZone)) return -1;
  let best = -1;
  for (let i = 0; i < set.count; i++) {
    let seen = false;
    for (let j = 0; j < prevCount; j++) if (prev[2 * j] === set.slot[i] && prev[2 * j + 1] === set.uid[i]) seen = true;
    if (seen || set.eligible[i] !== 1) continue;
    const a = set.area[i]!, z = set.zone[i]!;
    if (!((w.higherArea && a < curArea) || (w.closerZone && z < curZone))) continue;
    if (best < 0 || a < set.area[best]! || (a === set.area[best] && z < set.zone[best]!)) best = i;
  }
  return best;
}

describe('watchfulness: a newcomer in a higher-priority area or a closer zone can cut a gaze short', () => {
  it('finds the same interrupter as a plain linear lookup, for any perceived and previous lists', () => {
    const entry = fc.record({ area: fc.integer({ min: 1, max: 3 }), zone: fc.integer({ min: 0, max: 4 }), eligible: fc.boolean(), reused: fc.boolean() });
    fc.assert(fc.property(
      fc.uniqueArray(fc.nat(60), { maxLength: 25 }), fc.uniqueArray(fc.nat(60), { maxLength: 25 }), fc.array(entry, { minLength: 25, maxLength: 25 }),
      fc.integer({ min: 1, max: 4 }), fc.integer({ min: 0, max: 5 }), fc.boolean(), fc.boolean(),
      (cur, before, rows, curArea, curZone, higherArea, closerZone) => {
        const slots = [...cur].sort((x, y) => x - y);
        const set = new PerceivedSet(4);
        slots.forEach((slot, k) => {
          const r = rows[k]!;
          const i = set.push(slot, slot + 100, Kind.person, r.zone, r.area, 1, 1, 1, 0, 0);
          set.potential[i] = 1;
          set.eligible[i] = r.eligible ? 1 : 0;
        });
        // The last tick's list, ascending; some slots held by another entity then (another uid).
        const prevSlots = [...before].sort((x, y) => x - y);
        const prev = Int32Array.from(prevSlots.flatMap((s, k) => [s, rows[k]!.reused ? s + 500 : s + 100]));
        const w = { ...watch, higherArea, closerZone };
        expect(findInterrupter(set, prev, prevSlots.length, curArea, curZone, w)).toBe(naiveInterrupter(set, prev, prevSlots.length, curArea, curZone, w));
      }), { seed: 11, numRuns: 500 });
  });

  it('a new entity in a better area than the current target is found; one present at the last tick is not', () => {
    const set = setOf([[1, 1, Zone.social], [4, 1, Zone.social]]);
    expect(findInterrupter(set, prevOf([1]), 1, 2, Zone.social, watch)).toBe(1); // slot 4 is new
    expect(findInterrupter(set, prevOf([1, 4]), 2, 2, Zone.social, watch)).toBe(-1);
  });
  it('a slot reused by a different entity (new uid) counts as new', () => {
    const set = setOf([[1, 1, Zone.social]]);
    expect(findInterrupter(set, Int32Array.from([1, 999]), 1, 2, Zone.public, watch)).toBe(0);
  });
  it('a newcomer in the same area and a farther zone does not qualify; a closer zone does', () => {
    const set = setOf([[2, 1, Zone.public]]);
    expect(findInterrupter(set, prevOf([]), 0, 1, Zone.social, watch)).toBe(-1);
    const closer = setOf([[2, 1, Zone.personal]]);
    expect(findInterrupter(closer, prevOf([]), 0, 1, Zone.social, watch)).toBe(0);
  });
  it('each criterion can be switched off, and the whole check disabled', () => {
    const set = setOf([[2, 1, Zone.public]]);
    expect(findInterrupter(set, prevOf([]), 0, 2, Zone.social, { ...watch, higherArea: false })).toBe(-1);
    const closer = setOf([[2, 2, Zone.personal]]);
    expect(findInterrupter(closer, prevOf([]), 0, 2, Zone.social, { ...watch, closerZone: false })).toBe(-1);
    expect(findInterrupter(closer, prevOf([]), 0, 2, Zone.social, { ...watch, enabled: false })).toBe(-1);
  });
  it('during a direction gaze any new potential target qualifies; an ineligible one (in memory) never', () => {
    const set = setOf([[3, 3, Zone.extra]]);
    expect(findInterrupter(set, prevOf([]), 0, DIRECTION_AREA, DIRECTION_ZONE, watch)).toBe(0);
    set.eligible[0] = 0;
    expect(findInterrupter(set, prevOf([]), 0, DIRECTION_AREA, DIRECTION_ZONE, watch)).toBe(-1);
  });
  it('the best newcomer wins: best area, then closest zone', () => {
    const set = setOf([[1, 2, Zone.personal], [2, 1, Zone.public], [3, 1, Zone.social]]);
    expect(findInterrupter(set, prevOf([]), 0, DIRECTION_AREA, DIRECTION_ZONE, watch)).toBe(2);
  });
  it('no interruption before minGazeS; after it, with interruptProbability', () => {
    const always = { next: () => 0 };
    expect(interrupts(always, 0.1, { ...watch, minGazeS: 0.2 })).toBe(false);
    expect(interrupts(always, 0.2, { ...watch, minGazeS: 0.2 })).toBe(true);
    expect(interrupts({ next: () => 0.6 }, 1, { ...watch, interruptProbability: 0.5 })).toBe(false);
  });
});

describe('watchfulness in the running behaviour', () => {
  /** A waiting subject gazing at a far lamp (uniform 2-20 s unless patched); a person steps in 2 m ahead at t = 3 s. */
  function scenario(patch: unknown) {
    const h = harness('waiting', {
      seed: 2,
      waiting: { table: { extra: { object: { look: 1, minS: 2, maxS: 20, avgS: 11 } }, social: { person: { look: 1 } } } },
      watchfulness: { interruptProbability: 1, minGazeS: 0.2 },
      ...(patch as object),
    });
    const w = h.ctx.world;
    const s = addPerson(w, 0, 0, { subject: true });
    const lamp = addObject(w, 'lamp', 10, 0);
    let person = -1;
    h.run(6, (hh) => {
      if (person < 0 && hh.ctx.time >= 3) person = addPerson(w, 2, 0, { yaw: Math.PI }, hh.ctx.time);
    });
    return { h, s, lamp, person, g: gazeEvents(h.events) };
  }

  it('the gaze at the far lamp is cut (endCause interrupted) and the newcomer looked at (reason interrupted)', () => {
    const { h, lamp, person, g } = scenario({});
    const w = h.ctx.world;
    expect(g[0]!.type).toBe('gaze-start');
    expect(g[0]!.gaze.targetId).toBe(w.uid[lamp]);
    const end = g.find((e) => e.type === 'gaze-end')!;
    expect(end.gaze.endCause).toBe('interrupted');
    expect(end.gaze.end).toBeGreaterThanOrEqual(3);
    expect(end.gaze.end).toBeLessThanOrEqual(4.05);
    const next = g[g.indexOf(end) + 1]!;
    expect(next.type).toBe('gaze-start');
    expect(next.gaze.reason).toBe('interrupted');
    expect(next.gaze.targetId).toBe(w.uid[person]);
    expect(next.gaze.start).toBe(end.gaze.end);
    expect(next.gaze.lookP).toBe(1);
  });

  it('the newcomer\'s look probability still applies: an avoided type (look 0) makes the subject avert instead', () => {
    const { g } = scenario({ waiting: { table: { extra: { object: { look: 1, minS: 2, maxS: 20, avgS: 11 } }, social: { person: { look: 0 } } } } });
    const end = g.find((e) => e.type === 'gaze-end')!;
    expect(end.gaze.endCause).toBe('interrupted');
    const next = g[g.indexOf(end) + 1]!;
    expect(next.gaze.direction).not.toBe('entity');
    expect(next.gaze.reason).toBe('fallback');
  });

  it('never before the type\'s minimum duration: a lamp gaze of min 20 s is not cut at 3 s', () => {
    const { g } = scenario({ waiting: { table: { extra: { object: { look: 1, minS: 20, maxS: 20, avgS: 20 } }, social: { person: { look: 1 } } } } });
    expect(g.filter((e) => e.type === 'gaze-end')).toEqual([]);
  });

  it('with watchfulness disabled the gaze runs its full 20 s', () => {
    const { g } = scenario({ watchfulness: { enabled: false }, waiting: { table: { extra: { object: { look: 1, minS: 20, maxS: 20, avgS: 20 } }, social: { person: { look: 1 } } } } });
    expect(g.filter((e) => e.type === 'gaze-end')).toEqual([]);
  });
});
