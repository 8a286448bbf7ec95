import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { inBlindCone, sensedSocially, socialPerceptionParams, Zone, zoneOf } from '../../../src/sim/perception/social-perception';
import { dcos, DEG, dsin } from '../../../src/sim/math/det-math';

const params = (patch: unknown = {}) => socialPerceptionParams(configWith({ perception: patch }).perception);

/** Offset of an entity `distM` metres away at `bearingDeg` from a subject facing +x (positive = left). */
function at(distM: number, bearingDeg: number): [number, number] {
  return [distM * dcos(bearingDeg * DEG), distM * dsin(bearingDeg * DEG)];
}

/** Social sensing of an entity at a distance and bearing, for a subject facing +x. */
function sensed(distM: number, bearingDeg: number, p = params()): boolean {
  const [dx, dy] = at(distM, bearingDeg);
  return sensedSocially(zoneOf(distM, p), dx, dy, distM, 1, 0, p);
}

describe('proxemic zones (Hall 1966; defaults 0.45 / 1.2 / 3.6 / 7.6 m, range 25 m)', () => {
  const p = params();
  it('each zone starts at the previous radius (inclusive) and ends below its own', () => {
    expect(zoneOf(0, p)).toBe(Zone.intimate);
    expect(zoneOf(0.449, p)).toBe(Zone.intimate);
    expect(zoneOf(0.45, p)).toBe(Zone.personal);
    expect(zoneOf(1.199, p)).toBe(Zone.personal);
    expect(zoneOf(1.2, p)).toBe(Zone.social);
    expect(zoneOf(3.599, p)).toBe(Zone.social);
    expect(zoneOf(3.6, p)).toBe(Zone.public);
    expect(zoneOf(7.599, p)).toBe(Zone.public);
    expect(zoneOf(7.6, p)).toBe(Zone.extra);
  });
  it('extra reaches the perception range inclusive; beyond it nothing is perceived', () => {
    expect(zoneOf(25, p)).toBe(Zone.extra);
    expect(zoneOf(25.001, p)).toBe(Zone.none);
  });
  it('reads the radii from the configuration', () => {
    const q = params({ zones: { intimateM: 0.5, personalM: 1.5, socialM: 4, publicM: 8, rangeM: 10 } });
    expect(zoneOf(0.49, q)).toBe(Zone.intimate);
    expect(zoneOf(1.4, q)).toBe(Zone.personal);
    expect(zoneOf(3.9, q)).toBe(Zone.social);
    expect(zoneOf(7.9, q)).toBe(Zone.public);
    expect(zoneOf(10.5, q)).toBe(Zone.none);
  });
});

describe('social sensing and the blind cones behind the body (paper: 90 and 150 degrees)', () => {
  it('an entity straight behind at 3 m (social zone) is never sensed; at 1 m (personal) it is', () => {
    expect(sensed(3, 180)).toBe(false);
    expect(sensed(1, 180)).toBe(true);
    expect(sensed(0.3, 180)).toBe(true);
  });
  it('intimate and personal are sensed all around', () => {
    const p = params();
    for (let b = -180; b < 180; b += 15) {
      expect(sensed(0.3, b, p)).toBe(true);
      expect(sensed(1, b, p)).toBe(true);
    }
  });
  it('the social blind cone spans 45 degrees either side of straight behind', () => {
    expect(sensed(2, 180 - 44)).toBe(false);
    expect(sensed(2, -(180 - 44))).toBe(false);
    expect(sensed(2, 180 - 46)).toBe(true);
    expect(sensed(2, -(180 - 46))).toBe(true);
    expect(sensed(2, 0)).toBe(true);
  });
  it('the public blind cone spans 75 degrees either side of straight behind', () => {
    expect(sensed(5, 180 - 74)).toBe(false);
    expect(sensed(5, 180 - 76)).toBe(true);
    expect(sensed(5, -(180 - 74))).toBe(false);
    // At the same bearing (60 degrees off behind), the social zone is sensed, the public is not.
    expect(sensed(2, 120)).toBe(true);
    expect(sensed(5, 120)).toBe(false);
  });
  it('the extra zone is seen only, never sensed, even straight ahead', () => {
    expect(sensed(10, 0)).toBe(false);
    expect(sensed(24, 90)).toBe(false);
  });
  it('the cone follows the facing vector given (the body facing)', () => {
    const p = params();
    // Subject facing +y: straight behind is -y.
    expect(sensedSocially(Zone.social, 0, -3, 3, 0, 1, p)).toBe(false);
    expect(sensedSocially(Zone.social, 0, 3, 3, 0, 1, p)).toBe(true);
    expect(sensedSocially(Zone.social, -3, 0, 3, 0, 1, p)).toBe(true);
  });
  it('cone angles come from the configuration: 0 degrees senses all, 360 degrees none', () => {
    const none = params({ blindCones: { socialDeg: 0, publicDeg: 0 } });
    expect(sensed(3, 180, none)).toBe(true);
    expect(sensed(5, 180, none)).toBe(true);
    const all = params({ blindCones: { socialDeg: 360, publicDeg: 360 } });
    expect(sensed(3, 0, all)).toBe(false);
    expect(sensed(5, 0, all)).toBe(false);
    expect(sensed(1, 0, all)).toBe(true);
  });
  it('inBlindCone treats the cone edge as outside (sensed)', () => {
    const half = dcos(45 * DEG);
    const [dx, dy] = at(2, 135.0000001);
    expect(inBlindCone(dx, dy, 2, 1, 0, half)).toBe(true);
    const [ex, ey] = at(2, 134.9999);
    expect(inBlindCone(ex, ey, 2, 1, 0, half)).toBe(false);
  });
});
