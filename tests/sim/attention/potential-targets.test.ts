import { describe, expect, it } from 'vitest';
import { PerceivedSet, perceive, perceiveReference, selectPotentialTargets, type PerceptionParams } from '../../../src/sim/attention/potential-targets';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { configWith } from '../../../src/sim/config/defaults';
import { socialPerceptionParams, Zone } from '../../../src/sim/perception/social-perception';
import { visualFieldParams } from '../../../src/sim/perception/visual-field';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { World } from '../../../src/sim/world/world';
import { addObject, addPerson } from '../behaviour/gaze-test-world';

const cfg = configWith({});
const p: PerceptionParams = { social: socialPerceptionParams(cfg.perception), visual: visualFieldParams(cfg.perception.view), approachSpeedMps: cfg.perception.approachSpeedMps };

/** Perceives around `s` and selects the potential targets; returns the set and the uids of the potential ones. */
function collect(w: World, s: number): { set: PerceivedSet; uids: number[] } {
  const buf = new NeighbourBuffer(8);
  new BruteForceIndex().query(w, w.posX[s]!, w.posY[s]!, cfg.perception.zones.rangeM, s, buf);
  const set = new PerceivedSet(4);
  perceive(w, s, buf, p, set);
  selectPotentialTargets(set, p.approachSpeedMps);
  const uids: number[] = [];
  for (let i = 0; i < set.count; i++) if (set.potential[i] === 1) uids.push(set.uid[i]!);
  return { set, uids };
}

describe('potential targets: gathered by area priority, then approaching entities (paper, Section 4)', () => {
  it('when Area 1 has entities, only they are collected (Areas 2 and 3 are not)', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const a1 = addObject(w, 'lamp', 2, 0); // ahead, social zone
    addObject(w, 'lamp', 0, 2); // 90 degrees left: peripheral, Area 2
    addObject(w, 'lamp', 12, 0); // extra zone: Area 3
    const { uids, set } = collect(w, s);
    expect(set.count).toBe(3);
    expect(set.bestArea).toBe(1);
    expect(uids).toEqual([w.uid[a1]]);
  });
  it('without Area 1, collection stops at Area 2', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const a2 = addObject(w, 'lamp', 0, 2);
    addObject(w, 'lamp', 12, 0);
    expect(collect(w, s).uids).toEqual([w.uid[a2]]);
  });
  it('with only Area 3 entities, they are all collected', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const a = addObject(w, 'lamp', 12, 0);
    const b = addObject(w, 'lamp', -1, 0); // 1 m behind: sensed, not seen
    expect(collect(w, s).uids).toEqual([w.uid[a], w.uid[b]]);
  });
  it('entities from the remaining areas approaching faster than 0.3 m/s are added', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const a1 = addObject(w, 'lamp', 2, 0);
    const fast = addPerson(w, 15, 0, { vx: -1.2, yaw: Math.PI }); // Area 3, closing at 1.2 m/s
    addPerson(w, 16, 0, { vx: -0.2, yaw: Math.PI }); // Area 3, closing at 0.2 m/s: below the threshold
    addPerson(w, 14, 0, { vx: 1.2 }); // receding
    const { uids, set } = collect(w, s);
    expect(uids).toEqual([w.uid[a1], w.uid[fast]]);
    const i = set.indexOf(fast, w.uid[fast]!);
    expect(set.approaching[i]).toBe(1);
    expect(set.closingMps[i]).toBeCloseTo(1.2, 12);
  });
  it('closing speed comes from the relative velocity: a subject walking toward a static object approaches it', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true, vx: 1.3 });
    addObject(w, 'lamp', 0, 2); // Area 2
    const ahead = addObject(w, 'shop', 12, 0); // Area 3 but the subject closes in at 1.3 m/s
    const { uids } = collect(w, s);
    expect(uids).toContain(w.uid[ahead]);
  });
  it('the subject itself is never a target; its own phone is in its intimate zone and perceivable even behind it', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const phone = addObject(w, 'phone', -0.5, 0, { owner: s }); // 0.5 m behind: would be personal, out of view
    const { set } = collect(w, s);
    expect(set.count).toBe(1);
    expect(set.slot[0]).toBe(phone);
    expect(set.zone[0]).toBe(Zone.intimate);
    for (let i = 0; i < set.count; i++) expect(set.slot[i]).not.toBe(s);
  });
  it('another person\'s bag is an ordinary object', () => {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    const o = addPerson(w, 2, 0);
    addObject(w, 'bag', 2, 0, { owner: o });
    const { set } = collect(w, s);
    expect(set.count).toBe(2);
    expect(set.zone[1]).toBe(Zone.social);
  });
});

describe('perceive (written out for speed) equals perceiveReference (the per-entity functions composed)', () => {
  it('on random crowds with own objects, every zone and view, moving entities, for several parameter sets', () => {
    const rng = new RngStreams(77).stream('perceive');
    const params: PerceptionParams[] = [
      p,
      // Blind cones covering everything, views covering everything, a short view range.
      { social: socialPerceptionParams({ ...cfg.perception, blindCones: { socialDeg: 360, publicDeg: 360 } }), visual: visualFieldParams({ centralDeg: 360, peripheralDeg: 360, rangeM: 6 }), approachSpeedMps: 0.3 },
      { social: socialPerceptionParams({ ...cfg.perception, blindCones: { socialDeg: 0, publicDeg: 200 } }), visual: visualFieldParams({ centralDeg: 10, peripheralDeg: 120, rangeM: 40 }), approachSpeedMps: 0.3 },
    ];
    const fields = ['slot', 'uid', 'kind', 'zone', 'area', 'view', 'distM', 'dx', 'dy', 'closingMps', 'potential', 'approaching', 'type', 'eligible', 'weight'] as const;
    let compared = 0;
    for (const pp of params) {
      const w = new World(16);
      for (let i = 0; i < 400; i++) {
        const x = (rng.next() - 0.5) * 60;
        const y = (rng.next() - 0.5) * 60;
        if (rng.next() < 0.5) addPerson(w, x, y, { yaw: rng.next() * 7, vx: rng.next() - 0.5, vy: rng.next() - 0.5, subject: rng.next() < 0.3 });
        else addObject(w, rng.next() < 0.5 ? 'lamp' : 'shop', x, y);
      }
      // Carried objects, some far from their owner (only ever in the owner's intimate zone).
      for (let i = 0; i < 40; i++) addObject(w, 'phone', (rng.next() - 0.5) * 60, (rng.next() - 0.5) * 60, { owner: Math.floor(rng.next() * 400) });
      for (let s = 0; s < 400; s += 3) {
        w.headYaw[s] = (rng.next() - 0.5) * 2;
        const buf = new NeighbourBuffer(8);
        new BruteForceIndex().query(w, w.posX[s]!, w.posY[s]!, pp.social.rangeM + (s % 2) * 20, s, buf);
        // Own objects beyond the query range too: the subject's phone may be anywhere.
        for (let e = 400; e < w.count; e++) if (w.owner[e] === s) buf.push(e);
        const a = new PerceivedSet(2);
        const b = new PerceivedSet(2);
        perceive(w, s, buf, pp, a);
        perceiveReference(w, s, buf, pp, b);
        expect(a.count).toBe(b.count);
        for (const f of fields) expect(Array.from(a[f].subarray(0, a.count))).toEqual(Array.from(b[f].subarray(0, b.count)));
        compared += a.count;
      }
    }
    expect(compared).toBeGreaterThan(5000);
  });
});
