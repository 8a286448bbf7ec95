import { Mesh, MeshBasicMaterial, RingGeometry } from 'three';
import type { World } from '../sim/world/world';
import { Palette } from './palette';
import { OVERLAY_BASE_H } from './layout-view';

/** A bright ring under the selected person (one mesh, moved each frame). */
export class SelectionMarker {
  readonly object: Mesh;

  constructor() {
    this.object = new Mesh(
      new RingGeometry(0.42, 0.55, 32).rotateX(-Math.PI / 2),
      new MeshBasicMaterial({ color: Palette.selection, transparent: true, opacity: 0.95, depthWrite: false, toneMapped: false }),
    );
    this.object.name = 'selection-marker';
    this.object.renderOrder = 10;
    this.object.visible = false;
  }

  update(world: World, slot: number): void {
    if (slot < 0 || !world.isActive(slot)) {
      this.object.visible = false;
      return;
    }
    this.object.visible = true;
    this.object.position.set(world.posX[slot]!, OVERLAY_BASE_H + 0.04, -world.posY[slot]!);
  }

  dispose(): void {
    this.object.geometry.dispose();
    (this.object.material as MeshBasicMaterial).dispose();
  }
}
