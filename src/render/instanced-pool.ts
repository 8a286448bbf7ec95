import { Color, DynamicDrawUsage, InstancedMesh, type BufferGeometry, type Material, type Object3D } from 'three';

/** Smallest power of two >= n (at least `min`). */
export function nextPowerOfTwo(n: number, min = 16): number {
  let c = min;
  while (c < n) c *= 2;
  return c;
}

/**
 * An InstancedMesh whose capacity grows by powers of two: `ensure(n)` reallocates (rarely) when n
 * exceeds the capacity, so a crowd of any size costs one draw call and steady-state frames allocate
 * nothing. The geometry and material are shared and kept across reallocations.
 */
export class InstancedPool {
  mesh: InstancedMesh;
  private readonly parent: Object3D;
  private readonly withColor: boolean;

  constructor(
    readonly name: string,
    public geometry: BufferGeometry,
    readonly material: Material,
    parent: Object3D,
    options: { color?: boolean; initial?: number; renderOrder?: number; shadows?: boolean } = {},
  ) {
    this.parent = parent;
    this.withColor = options.color ?? false;
    this.mesh = this.allocate(nextPowerOfTwo(options.initial ?? 16));
    if (options.renderOrder !== undefined) this.mesh.renderOrder = options.renderOrder;
    parent.add(this.mesh);
  }

  get capacity(): number {
    return this.mesh.instanceMatrix.count;
  }

  /** Makes room for at least n instances (reallocating to the next power of two if needed). */
  ensure(n: number): void {
    if (n <= this.capacity) return;
    const old = this.mesh;
    const next = this.allocate(nextPowerOfTwo(n));
    next.renderOrder = old.renderOrder;
    next.visible = old.visible;
    this.parent.remove(old);
    old.dispose();
    this.mesh = next;
    this.parent.add(next);
  }

  /** Draws the instances with another geometry (level of detail); the caller keeps and disposes both. */
  setGeometry(g: BufferGeometry): void {
    this.geometry = g;
    this.mesh.geometry = g;
  }

  /** Sets the number of instances drawn and flags the buffers for upload; hides the mesh when empty. */
  commit(count: number): void {
    const m = this.mesh;
    m.count = count;
    m.instanceMatrix.clearUpdateRanges();
    m.instanceMatrix.addUpdateRange(0, count * 16);
    m.instanceMatrix.needsUpdate = true;
    if (m.instanceColor) {
      m.instanceColor.clearUpdateRanges();
      m.instanceColor.addUpdateRange(0, count * 3);
      m.instanceColor.needsUpdate = true;
    }
    m.visible = count > 0;
  }

  /** Raw matrix storage (16 floats per instance). */
  get matrices(): Float32Array {
    return this.mesh.instanceMatrix.array as Float32Array;
  }

  /** Raw colour storage (3 floats per instance); only for pools created with `color: true`. */
  get colors(): Float32Array {
    return this.mesh.instanceColor!.array as Float32Array;
  }

  dispose(): void {
    this.parent.remove(this.mesh);
    this.mesh.dispose();
  }

  private allocate(capacity: number): InstancedMesh {
    const m = new InstancedMesh(this.geometry, this.material, capacity);
    m.name = this.name;
    m.instanceMatrix.setUsage(DynamicDrawUsage);
    if (this.withColor) {
      m.setColorAt(0, WHITE);
      m.instanceColor!.setUsage(DynamicDrawUsage);
    }
    m.count = 0;
    // Instances move every frame: the cached bounding sphere would be stale, so never cull.
    m.frustumCulled = false;
    m.visible = false;
    return m;
  }
}

const WHITE = new Color(1, 1, 1);
