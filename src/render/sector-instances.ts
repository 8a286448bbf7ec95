import { BufferGeometry, DynamicDrawUsage, InstancedBufferAttribute, InstancedMesh, type Material, type Object3D } from 'three';
import { writeYawPitchMatrix } from './coords';
import { nextPowerOfTwo } from './instanced-pool';
import { unitSectorGeometry } from './sector-geometry';

/**
 * A batch of flat ground sectors drawn with one InstancedMesh over the shared unit sector
 * geometry (its position and index buffers are shared by every overlay; only the per-instance
 * `aSector` attribute is this batch's own). Fill it each frame with begin() / push() / end();
 * capacity grows by powers of two, so steady-state frames allocate nothing.
 */
export class SectorInstances {
  mesh: InstancedMesh;
  private geometry: BufferGeometry;
  private sector: InstancedBufferAttribute;
  private n = 0;

  constructor(
    readonly name: string,
    readonly material: Material,
    private readonly parent: Object3D,
    /** Height of the overlay above the ground, metres (small, distinct per overlay to avoid z-fighting). */
    readonly heightM: number,
    renderOrder: number,
  ) {
    const { geometry, sector, mesh } = this.allocate(16);
    this.geometry = geometry;
    this.sector = sector;
    this.mesh = mesh;
    mesh.renderOrder = renderOrder;
    parent.add(mesh);
  }

  get count(): number {
    return this.n;
  }

  /** Starts a frame with room for at least `maxInstances`. */
  begin(maxInstances: number): void {
    this.n = 0;
    if (maxInstances <= this.sector.count) return;
    const old = this.mesh;
    const next = this.allocate(nextPowerOfTwo(maxInstances));
    next.mesh.renderOrder = old.renderOrder;
    this.parent.remove(old);
    old.dispose();
    this.geometry.dispose();
    this.geometry = next.geometry;
    this.sector = next.sector;
    this.mesh = next.mesh;
    this.parent.add(next.mesh);
  }

  /**
   * Adds one sector about the frame at sim ground point (x, y) with facing `yaw` (radians):
   * radii in metres, half-angle and yaw offset in radians, colour as linear RGB.
   */
  push(x: number, y: number, yaw: number, innerM: number, outerM: number, halfAngle: number, yawOffset: number, rgb: readonly [number, number, number]): void {
    const i = this.n;
    if (i >= this.sector.count) return;
    writeYawPitchMatrix(this.mesh.instanceMatrix.array as Float32Array, i * 16, x, this.heightM, -y, yaw, 0, 1, 1, 1);
    const s = this.sector.array as Float32Array;
    s[i * 4] = innerM;
    s[i * 4 + 1] = outerM;
    s[i * 4 + 2] = halfAngle;
    s[i * 4 + 3] = yawOffset;
    const c = this.mesh.instanceColor!.array as Float32Array;
    c[i * 3] = rgb[0];
    c[i * 3 + 1] = rgb[1];
    c[i * 3 + 2] = rgb[2];
    this.n++;
  }

  /** Uploads the frame's instances. */
  end(): void {
    const m = this.mesh;
    const n = this.n;
    m.count = n;
    m.visible = n > 0;
    for (const [attr, size] of [[m.instanceMatrix, 16], [this.sector, 4], [m.instanceColor!, 3]] as const) {
      attr.clearUpdateRanges();
      attr.addUpdateRange(0, n * size);
      attr.needsUpdate = true;
    }
  }

  dispose(): void {
    this.parent.remove(this.mesh);
    this.mesh.dispose();
    this.geometry.dispose();
  }

  private allocate(capacity: number): { geometry: BufferGeometry; sector: InstancedBufferAttribute; mesh: InstancedMesh } {
    const unit = unitSectorGeometry();
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', unit.getAttribute('position'));
    geometry.setIndex(unit.getIndex());
    const sector = new InstancedBufferAttribute(new Float32Array(capacity * 4), 4);
    sector.setUsage(DynamicDrawUsage);
    geometry.setAttribute('aSector', sector);
    const mesh = new InstancedMesh(geometry, this.material, capacity);
    mesh.name = this.name;
    mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    mesh.instanceColor = new InstancedBufferAttribute(new Float32Array(capacity * 3), 3);
    mesh.instanceColor.setUsage(DynamicDrawUsage);
    mesh.count = 0;
    mesh.visible = false;
    mesh.frustumCulled = false;
    return { geometry, sector, mesh };
  }
}
