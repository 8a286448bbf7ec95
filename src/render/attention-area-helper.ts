import { Group, type ShaderMaterial } from 'three';
import { DEG } from '../sim/math/det-math';
import { overlaySlots, type OverlayFrame, type OverlayHelper, type OverlayMode } from './overlay-helper';
import { createAttentionAreaMaterial } from './attention-area-material';
import { SectorInstances } from './sector-instances';
import { OVERLAY_BASE_H } from './layout-view';

const NO_COLOR: readonly [number, number, number] = [1, 1, 1];

/**
 * Attention areas 1, 2 and 3 shaded around each person (see attention-area-material.ts): one
 * disc per person over the shared unit geometry, in the body frame, carrying the head's yaw
 * relative to the body; zone radii, blind cones and view angles are uniforms from the config.
 */
export class AttentionAreaHelper implements OverlayHelper {
  readonly name = 'attention-areas';
  readonly object = new Group();
  mode: OverlayMode = 'off';
  private readonly discs: SectorInstances;
  private readonly material: ShaderMaterial;

  constructor() {
    this.object.name = this.name;
    this.material = createAttentionAreaMaterial(0.3);
    this.discs = new SectorInstances('attention-areas', this.material, this.object, OVERLAY_BASE_H + 0.005, 2);
  }

  update(frame: OverlayFrame): void {
    const p = frame.config.perception;
    const u = this.material.uniforms;
    u.uZones!.value.set(p.zones.intimateM, p.zones.personalM, p.zones.socialM, p.zones.publicM);
    u.uViewRange!.value = p.view.rangeM;
    u.uBlindHalf!.value.set((p.blindCones.socialDeg / 2) * DEG, (p.blindCones.publicDeg / 2) * DEG);
    u.uViewHalf!.value.set((p.view.centralDeg / 2) * DEG, (p.view.peripheralDeg / 2) * DEG);
    const outer = Math.max(p.view.rangeM, p.zones.publicM, p.zones.rangeM);
    const w = frame.world;
    const list = overlaySlots(this.mode, frame);
    this.discs.begin(list.count);
    for (let k = 0; k < list.count; k++) {
      const s = list.slots[k]!;
      const headRel = w.torsoYaw[s]! + w.headYaw[s]!;
      this.discs.push(w.posX[s]!, w.posY[s]!, w.bodyYaw[s]!, 0, outer, Math.PI, headRel, NO_COLOR);
    }
    this.discs.end();
  }

  dispose(): void {
    this.discs.dispose();
    this.material.dispose();
  }
}
