import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { getScene, sceneNames } from '../../../src/sim/scene/scene-registry';

describe('scene registry', () => {
  it('knows every scene file of data/scenes (a new file needs its line in scene-registry.ts)', () => {
    const files = readdirSync(join(__dirname, '..', '..', '..', 'data', 'scenes')).filter((f) => f.endsWith('.json')).map((f) => f.slice(0, -5));
    expect([...sceneNames()].sort()).toEqual(files.sort());
    for (const n of sceneNames()) expect(getScene(n).name).toBe(n);
  });

  it('knows the paper\'s two scenes with the study sizes, and the example metro platform', () => {
    expect(sceneNames()).toEqual(['busstop', 'street', 'metro']);
    expect(getScene('metro').situation).toBe('waiting');
    expect(getScene('busstop').defaultSubjects).toBe(9);
    expect(getScene('busstop').situation).toBe('waiting');
    expect(getScene('street').defaultSubjects).toBe(16);
    expect(getScene('street').situation).toBe('walking');
  });

  it('gives each scene a far-side y on the far sidewalk, across the road', () => {
    for (const name of sceneNames()) {
      const s = getScene(name);
      const far = s.layout.sidewalks.find((w) => w.side === 'far')!;
      expect(s.farSideY).toBeGreaterThanOrEqual(far.area.yMin);
      expect(s.farSideY).toBeLessThanOrEqual(far.area.yMax);
      expect(s.farSideY).toBeLessThan(s.layout.road.yMin);
    }
  });

  it('the street stretch is 30 m long (Study 2)', () => {
    const s = getScene('street');
    const r = s.routes.find((x) => x.id === s.subjects.route)!;
    const [a, b] = [r.points[0]!, r.points[r.points.length - 1]!];
    expect(Math.hypot(b[0] - a[0], b[1] - a[1])).toBeCloseTo(30, 9);
  });

  it('returns copies, so callers cannot change the registry', () => {
    const s = getScene('street');
    s.defaultSubjects = 1;
    expect(getScene('street').defaultSubjects).toBe(16);
  });

  it('names the known scenes for an unknown name', () => {
    expect(() => getScene('airport')).toThrow('Unknown scene "airport"; expected one of: busstop, street, metro');
  });
});
