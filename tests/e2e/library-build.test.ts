import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';

/** The built library (npm run build writes dist-lib/), imported the way a host imports it: by the package's exports. */
const root = process.cwd();
const pkg = JSON.parse(readFileSync(resolve(root, 'package.json'), 'utf8')) as { exports: Record<string, { types: string; import: string }> };

describe('The library as built (dist-lib, package.json exports)', () => {
  it('every export has its ES module and type declarations; the core imports neither three nor the DOM', () => {
    expect(Object.keys(pkg.exports).sort()).toEqual(['.', './three']);
    for (const e of Object.values(pkg.exports)) {
      expect(existsSync(resolve(root, e.import)), e.import).toBe(true);
      expect(existsSync(resolve(root, e.types)), e.types).toBe(true);
    }
    const core = readFileSync(resolve(root, pkg.exports['.']!.import), 'utf8');
    const imports = [...core.matchAll(/^import .* from ["']([^"']+)["']/gm)].map((m) => m[1]);
    expect(imports.filter((m) => !m!.startsWith('./'))).toEqual([]);
    expect(core).not.toMatch(/\bdocument\.|\bwindow\.|from ["']three/);
    const types = readFileSync(resolve(root, pkg.exports['.']!.types), 'utf8');
    for (const name of ['IdleGaze', 'HostInputError', 'newGazePose', 'PersonSpec', 'ObjectSpec', 'GazePose']) expect(types).toContain(name);
    const threeTypes = readFileSync(resolve(root, pkg.exports['./three']!.types), 'utf8');
    for (const name of ['HumanoidGaze', 'createProceduralHumanoid', 'findGazeBones', 'DEFAULT_BONE_NAMES', 'findBlinkMorphs']) expect(threeTypes).toContain(name);
  });

  it('runs in plain node: a host world gets gazes, and the built-in humanoid is driven by them', async () => {
    const lib = (await import(pathToFileURL(resolve(root, pkg.exports['.']!.import)).href)) as typeof import('../../src/lib');
    const three = (await import(pathToFileURL(resolve(root, pkg.exports['./three']!.import)).href)) as typeof import('../../src/lib/three');
    const g = new lib.IdleGaze({ situation: 'waiting', seed: 3 });
    g.addPerson({ id: 'me', position: { x: 0, y: 0 }, facing: Math.PI / 2 });
    g.addObject({ id: 'bus-sign', kind: 'sign', position: { x: 1, y: 4 }, height: 2.5 });
    g.addPerson({ id: 'other', position: { x: -2, y: 2 }, subject: false });
    const gazes: string[] = [];
    g.on('gaze-start', (e) => gazes.push(e.target ?? e.direction));
    const body = three.createProceduralHumanoid();
    const rig = new three.HumanoidGaze(body);
    const head = rig.bones.head!;
    const turns = new Set<string>();
    for (let i = 0; i < 30 * 60; i++) {
      g.step();
      rig.apply(g.pose('me'));
      turns.add(head.quaternion.toArray().map((x) => x.toFixed(2)).join());
    }
    expect(gazes.length).toBeGreaterThan(3);
    expect(gazes.some((t) => t === 'bus-sign' || t === 'other')).toBe(true);
    expect(turns.size).toBeGreaterThan(10);
  });
});
