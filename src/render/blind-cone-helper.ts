import { Group } from 'three';
import { DEG } from '../sim/math/det-math';
import { overlaySlots, type OverlayFrame, type OverlayHelper, type OverlayMode } from './overlay-helper';
import { Palette, linearRgb } from './palette';
import { SectorInstances } from './sector-instances';
import { createSectorMaterial } from './sector-material';
import { OVERLAY_BASE_H } from './layout-view';

const SOCIAL = linearRgb(Palette.blindSocial);
const PUBLIC = linearRgb(Palette.blindPublic);

/**
 * The blind cones of social perception behind each person's body (paper: 90 degrees in the
 * social zone, 150 in the public zone; config.perception.blindCones): two annular sectors
 * centred on the body's backward direction, social from the personal to the social radius and
 * public from the social to the public radius.
 */
export class BlindConeHelper implements OverlayHelper {
  readonly name = 'blind-cones';
  readonly object = new Group();
  mode: OverlayMode = 'off';
  private readonly cones: SectorInstances;

  constructor() {
    this.object.name = this.name;
    this.cones = new SectorInstances('blind-cones', createSectorMaterial(0.38), this.object, OVERLAY_BASE_H + 0.02, 5);
  }

  update(frame: OverlayFrame): void {
    const p = frame.config.perception;
    const w = frame.world;
    const list = overlaySlots(this.mode, frame);
    this.cones.begin(list.count * 2);
    const halfS = (p.blindCones.socialDeg / 2) * DEG;
    const halfP = (p.blindCones.publicDeg / 2) * DEG;
    for (let k = 0; k < list.count; k++) {
      const s = list.slots[k]!;
      const yaw = w.bodyYaw[s]!;
      this.cones.push(w.posX[s]!, w.posY[s]!, yaw, p.zones.personalM, p.zones.socialM, halfS, Math.PI, SOCIAL);
      this.cones.push(w.posX[s]!, w.posY[s]!, yaw, p.zones.socialM, p.zones.publicM, halfP, Math.PI, PUBLIC);
    }
    this.cones.end();
  }

  dispose(): void {
    this.cones.dispose();
    this.cones.material.dispose();
  }
}
