import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { View, viewClassOf, visualFieldParams } from '../../../src/sim/perception/visual-field';
import { dcos, DEG, dsin } from '../../../src/sim/math/det-math';

const params = (view: unknown = {}) => visualFieldParams(configWith({ perception: { view } }).perception.view);

/** View class of an entity at a distance and bearing (degrees, positive left) from a head facing `headDeg`. */
function viewAt(distM: number, bearingDeg: number, headDeg = 0, p = params()): number {
  const a = bearingDeg * DEG;
  const h = headDeg * DEG;
  return viewClassOf(distM * dcos(a), distM * dsin(a), distM, dcos(h), dsin(h), p);
}

describe('visual field about the head facing (defaults: central 60, peripheral 200 degrees, 25 m)', () => {
  it('central view is 30 degrees either side of the head facing', () => {
    expect(viewAt(5, 0)).toBe(View.central);
    expect(viewAt(5, 29)).toBe(View.central);
    expect(viewAt(5, -29)).toBe(View.central);
    expect(viewAt(5, 31)).toBe(View.peripheral);
    expect(viewAt(5, -31)).toBe(View.peripheral);
  });
  it('peripheral view reaches 100 degrees either side; behind it nothing is seen', () => {
    expect(viewAt(5, 99)).toBe(View.peripheral);
    expect(viewAt(5, -99)).toBe(View.peripheral);
    expect(viewAt(5, 101)).toBe(View.none);
    expect(viewAt(5, 180)).toBe(View.none);
  });
  it('nothing beyond the view range is seen', () => {
    expect(viewAt(25, 0)).toBe(View.central);
    expect(viewAt(25.01, 0)).toBe(View.none);
  });
  it('the cones turn with the head', () => {
    // Head turned 90 degrees left: an entity at bearing 90 is central, one straight ahead is peripheral.
    expect(viewAt(5, 90, 90)).toBe(View.central);
    expect(viewAt(5, 0, 90)).toBe(View.peripheral);
    expect(viewAt(5, -90, 90)).toBe(View.none);
  });
  it('angles and range come from the configuration', () => {
    const p = params({ centralDeg: 20, peripheralDeg: 120, rangeM: 10 });
    expect(viewAt(5, 11, 0, p)).toBe(View.peripheral);
    expect(viewAt(5, 9, 0, p)).toBe(View.central);
    expect(viewAt(5, 61, 0, p)).toBe(View.none);
    expect(viewAt(11, 0, 0, p)).toBe(View.none);
    const all = params({ centralDeg: 360, peripheralDeg: 360 });
    expect(viewAt(5, 180, 0, all)).toBe(View.central);
  });
});
