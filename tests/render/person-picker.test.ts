import { describe, expect, it } from 'vitest';
import { PICK_RADIUS_M, nearestPersonSlot } from '../../src/render/person-picker';
import { Kind } from '../../src/sim/world/entity-kind';
import { World } from '../../src/sim/world/world';

describe('nearestPersonSlot (the picking proxy)', () => {
  const w = new World(8);
  const a = w.add({ kind: Kind.person, x: 0, y: 0 }, 0);
  const b = w.add({ kind: Kind.person, x: 1, y: 0 }, 0);
  w.add({ kind: Kind.lamp, x: 0.2, y: 0 }, 0);

  it('picks the nearest person within the radius, never an object', () => {
    expect(nearestPersonSlot(w, 0.1, 0)).toBe(a);
    expect(nearestPersonSlot(w, 0.8, 0.1)).toBe(b);
    expect(nearestPersonSlot(w, 0.2, 0)).toBe(a);
  });

  it('returns -1 beyond the radius and ignores removed people', () => {
    expect(nearestPersonSlot(w, 0, PICK_RADIUS_M + 0.01)).toBe(-1);
    const w2 = new World(4);
    const s = w2.add({ kind: Kind.person, x: 0, y: 0 }, 0);
    w2.remove(s);
    expect(nearestPersonSlot(w2, 0, 0)).toBe(-1);
  });
});
