import { describe, expect, it } from 'vitest';
import { parseUrlOptions } from '../../src/app/url-options';

const scenes = ['busstop', 'street'];

describe('parseUrlOptions', () => {
  it('reads the scene, crowd, seed, speed, pause, trace and overlay options', () => {
    const o = parseUrlOptions('?scene=busstop&scale=10&subjects=200&seed=7&speed=2&paused=1&trace=off&overlays=view-cones:all,blind-cones', scenes);
    expect(o).toMatchObject({ scene: 'busstop', scale: 10, subjects: 200, seed: 7, speed: 2, paused: true, trace: 'off', problems: [] });
    expect(o.overlays).toEqual({ 'view-cones': 'all', 'blind-cones': 'all' });
  });

  it('defaults to nothing set', () => {
    const o = parseUrlOptions('', scenes);
    expect(o).toMatchObject({ scene: null, scale: null, subjects: null, seed: null, speed: null, paused: false, trace: null, overlays: {}, problems: [] });
  });

  it('ignores bad values with a message naming the parameter, the value and what was expected', () => {
    const o = parseUrlOptions('?scene=moon&scale=-1&subjects=2.5&seed=x&overlays=cones:all,view-cones:sometimes', scenes);
    expect(o.scene).toBeNull();
    expect(o.scale).toBeNull();
    expect(o.subjects).toBeNull();
    expect(o.seed).toBeNull();
    expect(o.overlays).toEqual({});
    expect(o.problems.join('\n')).toMatch(/scene=moon.*busstop, street/);
    expect(o.problems.join('\n')).toMatch(/scale=-1.*\(0, 1000\]/);
    expect(o.problems.join('\n')).toMatch(/subjects=2\.5.*integer/);
    expect(o.problems.join('\n')).toMatch(/seed=x/);
    expect(o.problems.join('\n')).toMatch(/"cones:all"/);
    expect(o.problems.join('\n')).toMatch(/"view-cones:sometimes"/);
  });
});
