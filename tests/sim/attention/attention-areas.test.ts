import { describe, expect, it } from 'vitest';
import { attentionArea } from '../../../src/sim/attention/attention-areas';
import { PerceivedSet, perceive, type PerceptionParams } from '../../../src/sim/attention/potential-targets';
import { configWith } from '../../../src/sim/config/defaults';
import { socialPerceptionParams } from '../../../src/sim/perception/social-perception';
import { View, visualFieldParams } from '../../../src/sim/perception/visual-field';
import { BruteForceIndex } from '../../../src/sim/spatial/brute-force-index';
import { NeighbourBuffer } from '../../../src/sim/spatial/neighbour-index';
import { World } from '../../../src/sim/world/world';
import { addObject, addPerson } from '../behaviour/gaze-test-world';
import { dcos, DEG, dsin } from '../../../src/sim/math/det-math';

describe('attention areas from social x visual perception (MODEL.md reading of Fig. 2)', () => {
  it('Area 1: central view and sensed; Area 2: peripheral and sensed', () => {
    expect(attentionArea(true, View.central)).toBe(1);
    expect(attentionArea(true, View.peripheral)).toBe(2);
  });
  it('Area 3: perceived by one system only', () => {
    expect(attentionArea(true, View.none)).toBe(3);
    expect(attentionArea(false, View.central)).toBe(3);
    expect(attentionArea(false, View.peripheral)).toBe(3);
  });
  it('not perceived by either system: no area', () => {
    expect(attentionArea(false, View.none)).toBe(0);
  });
});

describe('areas of entities around a subject facing +x', () => {
  const cfg = configWith({});
  const p: PerceptionParams = { social: socialPerceptionParams(cfg.perception), visual: visualFieldParams(cfg.perception.view), approachSpeedMps: 0.3 };
  function areaOf(distM: number, bearingDeg: number, headYawDeg = 0): number {
    const w = new World(8);
    const s = addPerson(w, 0, 0, { subject: true });
    w.headYaw[s] = headYawDeg * DEG;
    addObject(w, 'lamp', distM * dcos(bearingDeg * DEG), distM * dsin(bearingDeg * DEG));
    const buf = new NeighbourBuffer(8);
    new BruteForceIndex().query(w, 0, 0, 25, s, buf);
    const set = new PerceivedSet(4);
    perceive(w, s, buf, p, set);
    return set.count === 0 ? 0 : set.area[0]!;
  }
  it('2 m ahead is Area 1; 2 m at 80 degrees to the side is Area 2', () => {
    expect(areaOf(2, 0)).toBe(1);
    expect(areaOf(2, 80)).toBe(2);
    expect(areaOf(2, -80)).toBe(2);
  });
  it('10 m ahead (extra zone, seen only) is Area 3', () => {
    expect(areaOf(10, 0)).toBe(3);
  });
  it('1 m behind (sensed, not seen) is Area 3; 3 m behind (blind cone, not seen) is not perceived', () => {
    expect(areaOf(1, 180)).toBe(3);
    expect(areaOf(3, 180)).toBe(0);
  });
  it('with the head turned 120 degrees left, 3 m behind the body is seen but not sensed: Area 3', () => {
    expect(areaOf(3, 180, 120)).toBe(3);
  });
  it('beyond the perception range nothing is perceived', () => {
    expect(areaOf(26, 0)).toBe(0);
  });
});
