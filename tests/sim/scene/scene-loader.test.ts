import { describe, expect, it } from 'vitest';
import busstopJson from '../../../data/scenes/busstop.json';
import streetJson from '../../../data/scenes/street.json';
import { loadScene, SceneError, validateScene } from '../../../src/sim/scene/scene-loader';

const copy = <T>(v: T): T => JSON.parse(JSON.stringify(v)) as T;

describe('loadScene', () => {
  it('loads both built-in scene files', () => {
    expect(loadScene(busstopJson).name).toBe('busstop');
    expect(loadScene(streetJson).situation).toBe('walking');
  });

  it('returns a fresh object that shares nothing with its input', () => {
    const input = copy(streetJson);
    const s = loadScene(input);
    s.layout.objects[0]!.x = 999;
    s.routes[0]!.points[0]![0] = 999;
    expect(input.layout.objects[0]!.x).not.toBe(999);
    expect(input.routes[0]!.points[0]![0]).not.toBe(999);
  });

  it('rejects a malformed file naming the field path, the value and what was expected', () => {
    const bad = copy(busstopJson) as unknown as { layout: { objects: { lengthM: unknown }[] } };
    bad.layout.objects[3]!.lengthM = -2;
    const before = JSON.stringify(bad);
    let err: unknown;
    try {
      loadScene(bad);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(SceneError);
    const se = err as SceneError;
    expect(se.issues).toHaveLength(1);
    expect(se.issues[0]!.path).toBe('layout.objects[3].lengthM');
    expect(se.issues[0]!.value).toBe(-2);
    expect(se.message).toContain('layout.objects[3].lengthM: got -2;');
    expect(se.message).toMatch(/greater than 0|>\s*0/);
    // The input is untouched.
    expect(JSON.stringify(bad)).toBe(before);
  });

  it('reports every problem at once, including references to unknown routes and lanes', () => {
    const bad = copy(busstopJson) as unknown as Record<string, unknown> & { pedestrians: { flows: { route: string }[] }; vehicles: { cars: { lanes: { lane: string }[] } }; farSideY?: unknown };
    bad.pedestrians.flows[1]!.route = 'nowhere';
    bad.vehicles.cars.lanes[0]!.lane = 'sky';
    delete bad.farSideY;
    const r = validateScene(bad);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const paths = r.issues.map((i) => i.path);
    expect(paths).toContain('farSideY');
    // Cross-references are checked once the structure is valid; fix the structure and look again.
    bad.farSideY = -9;
    const r2 = validateScene(bad);
    expect(r2.ok).toBe(false);
    if (r2.ok) return;
    const msgs = r2.issues.map((i) => i.message);
    expect(msgs.some((m) => m.startsWith('pedestrians.flows[1].route: got "nowhere"; unknown route "nowhere"; expected one of front, back'))).toBe(true);
    expect(msgs.some((m) => m.startsWith('vehicles.cars.lanes[0].lane: got "sky"; unknown lane "sky"; expected one of westbound, eastbound'))).toBe(true);
  });

  it('rejects a wrong situation, an unknown object kind and a bad rectangle', () => {
    const bad = copy(streetJson) as unknown as { situation: string; layout: { objects: { kind: string }[]; ground: { xMin: number; xMax: number } } };
    bad.situation = 'running';
    bad.layout.objects[0]!.kind = 'tree';
    bad.layout.ground.xMin = 100;
    const r = validateScene(bad);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const paths = r.issues.map((i) => i.path);
    expect(paths).toEqual(expect.arrayContaining(['situation', 'layout.objects[0].kind', 'layout.ground.xMax']));
  });

  it('requires the avoidance rate in Hz, above 0, naming the field', () => {
    for (const v of [0, -15, 'fast', undefined]) {
      const bad = copy(streetJson) as unknown as { pedestrians: { steering: Record<string, unknown> } };
      if (v === undefined) delete bad.pedestrians.steering.avoidanceRateHz;
      else bad.pedestrians.steering.avoidanceRateHz = v;
      const r = validateScene(bad);
      expect(r.ok).toBe(false);
      if (r.ok) return;
      expect(r.issues.map((i) => i.path)).toEqual(['pedestrians.steering.avoidanceRateHz']);
      expect(r.issues[0]!.message.startsWith('pedestrians.steering.avoidanceRateHz: got ')).toBe(true);
    }
    const ok = copy(streetJson) as unknown as { pedestrians: { steering: Record<string, unknown> } };
    ok.pedestrians.steering.avoidanceRateHz = 60;
    expect(validateScene(ok).ok).toBe(true);
  });

  it('rejects input that is not a scene at all', () => {
    expect(() => loadScene(null)).toThrow(SceneError);
    expect(() => loadScene('street')).toThrow(/\(root\)/);
  });
});
