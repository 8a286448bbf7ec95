import { Group, MeshBasicMaterial, RingGeometry } from 'three';
import { Flag, GazeMode, type World } from '../sim/world/world';
import { writeYawPitchMatrix } from './coords';
import { InstancedPool } from './instanced-pool';
import { Palette } from './palette';
import { OVERLAY_BASE_H } from './layout-view';

/**
 * A ring on the ground around every entity a subject is looking at (gazeMode entity), sized to
 * the entity's footprint; one instanced ring for all of them. Several subjects looking at the
 * same entity draw overlapping rings, which reads as a stronger highlight.
 */
export class GazeTargetHighlight {
  readonly object = new Group();
  private readonly pool: InstancedPool;
  enabled = true;
  drawn = 0;

  constructor() {
    this.object.name = 'gaze-target-highlight';
    const ring = new RingGeometry(0.86, 1, 32).rotateX(-Math.PI / 2);
    const mat = new MeshBasicMaterial({ color: Palette.targetHighlight, transparent: true, opacity: 0.8, depthWrite: false, toneMapped: false });
    this.pool = new InstancedPool('gaze-target-rings', ring, mat, this.object, { renderOrder: 7 });
  }

  update(world: World): void {
    let n = 0;
    if (this.enabled) {
      this.pool.ensure(world.count);
      const m = this.pool.matrices;
      const need = Flag.active | Flag.subject;
      for (let i = 0; i < world.count; i++) {
        if ((world.flags[i]! & need) !== need || world.gazeMode[i] !== GazeMode.entity) continue;
        const t = world.gazeTarget[i]!;
        if (t < 0 || t >= world.count || !world.isActive(t)) continue;
        const r = Math.max(world.radius[t]!, world.halfLength[t]!, world.halfWidth[t]!, 0.2) + 0.1;
        writeYawPitchMatrix(m, n * 16, world.posX[t]!, OVERLAY_BASE_H + 0.03, -world.posY[t]!, 0, 0, r, 1, r);
        n++;
      }
    }
    this.pool.commit(n);
    this.drawn = n;
  }

  dispose(): void {
    this.pool.dispose();
    this.pool.geometry.dispose();
    this.pool.material.dispose();
  }
}
