import { Group } from 'three';
import { overlaySlots, type OverlayFrame, type OverlayHelper, type OverlayMode } from './overlay-helper';
import { Palette, linearRgb } from './palette';
import { SectorInstances } from './sector-instances';
import { createSectorMaterial } from './sector-material';
import { OVERLAY_BASE_H } from './layout-view';

const ZONE_COLORS = Palette.zones.map(linearRgb);
/** Width of each drawn ring, metres. */
const RING_W = 0.07;

/**
 * Hall's five proxemic zones about each person (config.perception.zones, metres): a thin ring
 * at the outer edge of intimate, personal, social, public and extra (the perception range),
 * each a full-circle sector of the shared unit geometry.
 */
export class ProxemicRingsHelper implements OverlayHelper {
  readonly name = 'proxemic-rings';
  readonly object = new Group();
  mode: OverlayMode = 'off';
  private readonly rings: SectorInstances;

  constructor() {
    this.object.name = this.name;
    this.rings = new SectorInstances('proxemic-rings', createSectorMaterial(0.75), this.object, OVERLAY_BASE_H + 0.025, 6);
  }

  update(frame: OverlayFrame): void {
    const z = frame.config.perception.zones;
    const radii = [z.intimateM, z.personalM, z.socialM, z.publicM, z.rangeM];
    const w = frame.world;
    const list = overlaySlots(this.mode, frame);
    this.rings.begin(list.count * 5);
    for (let k = 0; k < list.count; k++) {
      const s = list.slots[k]!;
      for (let r = 0; r < 5; r++) {
        const R = radii[r]!;
        this.rings.push(w.posX[s]!, w.posY[s]!, 0, Math.max(0, R - RING_W / 2), R + RING_W / 2, Math.PI, 0, ZONE_COLORS[r]!);
      }
    }
    this.rings.end();
  }

  dispose(): void {
    this.rings.dispose();
    this.rings.material.dispose();
  }
}
