import { Matrix4, Object3D, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { writeYawPitchMatrix } from '../../src/render/coords';

/** Sim heading (yaw CCW from +x) as a three.js direction: sim (cos, sin) on the ground -> three (cos, 0, -sin). */
const simDir = (yaw: number) => new Vector3(Math.cos(yaw), 0, -Math.sin(yaw));

describe('sim -> three coordinates', () => {
  it('rotation.y = yaw turns a model facing +X toward the sim heading (positive yaw turns left)', () => {
    for (const yaw of [0, 0.3, Math.PI / 2, 2.5, -1.2, Math.PI]) {
      const o = new Object3D();
      o.rotation.y = yaw;
      o.updateMatrixWorld();
      const fwd = new Vector3(1, 0, 0).transformDirection(o.matrixWorld);
      expect(fwd.distanceTo(simDir(yaw))).toBeLessThan(1e-12);
    }
    // Sim yaw +90 degrees faces sim +y, which is three -z.
    const o = new Object3D();
    o.rotation.y = Math.PI / 2;
    o.updateMatrixWorld();
    const f = new Vector3(1, 0, 0).transformDirection(o.matrixWorld);
    expect(f.z).toBeCloseTo(-1, 12);
  });

  it('writeYawPitchMatrix equals T * Ry(yaw) * Rz(pitch) * S built with three.js', () => {
    const cases = [
      [1, 2, -3, 0.4, 0.2, 1, 1, 1],
      [-5, 0.5, 7, -2.1, -0.6, 0.9, 1.2, 0.8],
      [0, 0, 0, Math.PI, 0.9, 2, 1, 3],
    ] as const;
    for (const [x, h, z, yaw, pitch, sx, sy, sz] of cases) {
      const out = new Float32Array(16);
      writeYawPitchMatrix(out, 0, x, h, z, yaw, pitch, sx, sy, sz);
      const ref = new Matrix4()
        .makeTranslation(x, h, z)
        .multiply(new Matrix4().makeRotationY(yaw))
        .multiply(new Matrix4().makeRotationZ(pitch))
        .multiply(new Matrix4().makeScale(sx, sy, sz));
      for (let i = 0; i < 16; i++) expect(out[i]).toBeCloseTo(ref.elements[i]!, 5);
    }
  });

  it('positive pitch raises the forward axis (looking up), negative looks down', () => {
    const out = new Float32Array(16);
    writeYawPitchMatrix(out, 0, 0, 0, 0, 1.0, 0.5, 1, 1, 1);
    const fwd = new Vector3(1, 0, 0).applyMatrix4(new Matrix4().fromArray(out));
    expect(fwd.y).toBeCloseTo(Math.sin(0.5), 6);
    // The horizontal part still points along the sim heading.
    const flat = new Vector3(fwd.x, 0, fwd.z).normalize();
    expect(flat.distanceTo(simDir(1.0))).toBeLessThan(1e-6);
    writeYawPitchMatrix(out, 0, 0, 0, 0, 0, -0.4, 1, 1, 1);
    expect(new Vector3(1, 0, 0).applyMatrix4(new Matrix4().fromArray(out)).y).toBeCloseTo(-Math.sin(0.4), 6);
  });
});
