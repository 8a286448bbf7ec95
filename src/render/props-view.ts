import { Group, MeshLambertMaterial, type BufferGeometry } from 'three';
import { KIND_COUNT, Kind } from '../sim/world/entity-kind';
import { Flag, type World } from '../sim/world/world';
import { writeYawPitchMatrix } from './coords';
import { InstancedPool } from './instanced-pool';
import { Palette, linearRgb } from './palette';
import {
  bagGeometry,
  benchGeometry,
  binGeometry,
  busGeometry,
  carGeometry,
  facadeGeometry,
  lampGeometry,
  phoneGeometry,
  picketGeometry,
  shelterGeometry,
  shopGeometry,
  signGeometry,
} from './prop-geometry';

/** How a kind's unit model is fitted to an entity: see prop-geometry.ts. */
type Fit = 'box' | 'round' | 'pole' | 'carried';

interface KindSpec {
  geometry: () => BufferGeometry;
  fit: Fit;
  /** Per-instance colour from the uid (facades, cars), or none (vertex colours only). */
  colors?: readonly number[];
}

const SPECS: Partial<Record<number, KindSpec>> = {
  [Kind.facade]: { geometry: facadeGeometry, fit: 'box', colors: [Palette.facade, Palette.facadeAlt, 0xd3c3b0, 0xcfd1c8, 0xd9c7c0] },
  [Kind.shop]: { geometry: shopGeometry, fit: 'box' },
  [Kind.shelter]: { geometry: shelterGeometry, fit: 'box' },
  [Kind.bench]: { geometry: benchGeometry, fit: 'box' },
  [Kind.sign]: { geometry: signGeometry, fit: 'pole' },
  [Kind.bin]: { geometry: binGeometry, fit: 'round' },
  [Kind.lamp]: { geometry: lampGeometry, fit: 'pole' },
  [Kind.picket]: { geometry: picketGeometry, fit: 'pole' },
  [Kind.car]: { geometry: carGeometry, fit: 'box', colors: Palette.car },
  [Kind.bus]: { geometry: busGeometry, fit: 'box' },
  [Kind.phone]: { geometry: phoneGeometry, fit: 'carried' },
  [Kind.bag]: { geometry: bagGeometry, fit: 'carried' },
};


/**
 * Every non-person entity of the world (facades, shops, shelter, benches, sign, bins, lamps,
 * pickets, cars, buses, carried phones and bags), one InstancedMesh per kind fitted to the
 * entity's size and orientation. One pass over the world's slots per frame; nothing allocated.
 */
export class PropsView {
  readonly group = new Group();
  private readonly pools: (InstancedPool | null)[] = [];
  private readonly counts = new Int32Array(KIND_COUNT);
  private readonly palettes: ([number, number, number][] | null)[] = [];
  private readonly material = new MeshLambertMaterial({ vertexColors: true });

  constructor() {
    this.group.name = 'props';
    for (let k = 0; k < KIND_COUNT; k++) {
      const spec = SPECS[k];
      if (!spec) {
        this.pools.push(null);
        this.palettes.push(null);
        continue;
      }
      this.pools.push(new InstancedPool(`kind-${k}`, spec.geometry(), this.material, this.group, { color: spec.colors !== undefined }));
      this.palettes.push(spec.colors ? spec.colors.map(linearRgb) : null);
    }
  }

  /** Number of drawn instances of a kind code in the last update. */
  count(kind: number): number {
    return this.counts[kind] ?? 0;
  }

  update(world: World): void {
    const n = world.count;
    const counts = this.counts;
    counts.fill(0);
    // First pass: counts per kind, to size the pools (grows rarely, by powers of two).
    for (let i = 0; i < n; i++) {
      if ((world.flags[i]! & Flag.active) === 0) continue;
      counts[world.kind[i]!]!++;
    }
    for (let k = 0; k < KIND_COUNT; k++) this.pools[k]?.ensure(counts[k]!);
    counts.fill(0);
    const { flags, kind, posX, posY, bodyYaw, radius, halfLength, halfWidth, height, lookH, uid } = world;
    for (let i = 0; i < n; i++) {
      if ((flags[i]! & Flag.active) === 0) continue;
      const k = kind[i]!;
      const pool = this.pools[k];
      if (!pool) continue;
      const spec = SPECS[k]!;
      const j = counts[k]!++;
      const r = radius[i]!;
      const hl = halfLength[i]! > 0 ? halfLength[i]! : r;
      const hw = halfWidth[i]! > 0 ? halfWidth[i]! : r;
      const h = height[i]!;
      const x = posX[i]!;
      const z = -posY[i]!;
      const yaw = bodyYaw[i]!;
      const m = pool.matrices;
      switch (spec.fit) {
        case 'box':
          writeYawPitchMatrix(m, j * 16, x, 0, z, yaw, 0, 2 * hl, h, 2 * hw);
          break;
        case 'round':
          writeYawPitchMatrix(m, j * 16, x, 0, z, yaw, 0, 2 * r, h, 2 * r);
          break;
        case 'pole':
          writeYawPitchMatrix(m, j * 16, x, 0, z, yaw, 0, 1, h, 1);
          break;
        case 'carried': {
          const base = Math.max(0, lookH[i]! - 0.1);
          writeYawPitchMatrix(m, j * 16, x, base, z, yaw, 0, 1, 1, 1);
          break;
        }
      }
      const pal = this.palettes[k];
      if (pal) {
        const c = pal[uid[i]! % pal.length]!;
        const col = pool.colors;
        col[j * 3] = c[0];
        col[j * 3 + 1] = c[1];
        col[j * 3 + 2] = c[2];
      }
    }
    for (let k = 0; k < KIND_COUNT; k++) this.pools[k]?.commit(counts[k]!);
  }

  dispose(): void {
    for (const p of this.pools) {
      if (!p) continue;
      p.dispose();
      p.geometry.dispose();
    }
    this.material.dispose();
  }
}
