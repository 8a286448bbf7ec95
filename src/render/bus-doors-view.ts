import { Group, MeshLambertMaterial } from 'three';
import { Kind } from '../sim/world/entity-kind';
import { Flag, type World } from '../sim/world/world';
import { writeYawPitchMatrix } from './coords';
import { InstancedPool } from './instanced-pool';
import { busDoorGeometry } from './prop-geometry';

/** Width of one door leaf, height of the door, metres. */
const LEAF_W = 0.6;
const DOOR_H = 2.3;

/**
 * The doors of every bus: two leaves per door that slide apart as the crowd system opens it
 * (opening 0 closed .. 1 open, read through `doorOpening(slot)`), on the bus's right side (the
 * kerb side in right-hand traffic), at the scene's door offsets along the bus from its centre
 * toward its front. One instanced mesh for all doors.
 */
export class BusDoorsView {
  readonly group = new Group();
  private readonly pool: InstancedPool;
  /** Door offsets along the bus from its centre toward the front, metres (scene vehicles.buses.doorOffsetsM). */
  offsetsM: readonly number[] = [];
  /** Door opening of the bus in a slot, 0..1, or null when the crowd does not say. */
  doorOpening: (slot: number) => number | null = () => null;

  constructor() {
    this.group.name = 'bus-doors';
    this.pool = new InstancedPool('bus-doors', busDoorGeometry(), new MeshLambertMaterial({ vertexColors: true }), this.group);
  }

  update(world: World): void {
    let n = 0;
    const offs = this.offsetsM;
    if (offs.length > 0) {
      for (let i = 0; i < world.count; i++) {
        if ((world.flags[i]! & Flag.active) === 0 || world.kind[i] !== Kind.bus) continue;
        const open = this.doorOpening(i);
        if (open === null) continue;
        this.pool.ensure(n + offs.length * 2);
        const yaw = world.bodyYaw[i]!;
        const fx = Math.cos(yaw);
        const fy = Math.sin(yaw);
        // Right of the facing: (sin, -cos).
        const side = world.halfWidth[i]! + 0.03;
        const rx = fy * side;
        const ry = -fx * side;
        for (const d of offs) {
          for (let leaf = -1; leaf <= 1; leaf += 2) {
            const along = d + leaf * (LEAF_W / 2 + open * LEAF_W * 0.95);
            const x = world.posX[i]! + fx * along + rx;
            const y = world.posY[i]! + fy * along + ry;
            writeYawPitchMatrix(this.pool.matrices, n * 16, x, 0.3, -y, yaw, 0, LEAF_W, DOOR_H, 0.05);
            n++;
          }
        }
      }
    }
    this.pool.commit(n);
  }

  dispose(): void {
    this.pool.dispose();
    this.pool.geometry.dispose();
    this.pool.material.dispose();
  }
}
