import { Group } from 'three';
import { DEG } from '../sim/math/det-math';
import { overlaySlots, type OverlayFrame, type OverlayHelper, type OverlayMode } from './overlay-helper';
import { Palette, linearRgb } from './palette';
import { SectorInstances } from './sector-instances';
import { createSectorMaterial } from './sector-material';
import { OVERLAY_BASE_H } from './layout-view';

const CENTRAL = linearRgb(Palette.viewCentral);
const PERIPHERAL = linearRgb(Palette.viewPeripheral);

/**
 * Central and peripheral view cones (config.perception.view: full angles in degrees, range in
 * metres) about each person's head facing (body + torso + head yaw), drawn flat on the ground
 * as two sectors of the shared unit geometry per person.
 */
export class ViewConeHelper implements OverlayHelper {
  readonly name = 'view-cones';
  readonly object = new Group();
  mode: OverlayMode = 'off';
  private readonly peripheral: SectorInstances;
  private readonly central: SectorInstances;

  constructor() {
    this.object.name = this.name;
    this.peripheral = new SectorInstances('view-peripheral', createSectorMaterial(0.16), this.object, OVERLAY_BASE_H + 0.01, 3);
    this.central = new SectorInstances('view-central', createSectorMaterial(0.26), this.object, OVERLAY_BASE_H + 0.015, 4);
  }

  update(frame: OverlayFrame): void {
    const v = frame.config.perception.view;
    const w = frame.world;
    const list = overlaySlots(this.mode, frame);
    this.peripheral.begin(list.count);
    this.central.begin(list.count);
    const halfP = (v.peripheralDeg / 2) * DEG;
    const halfC = (v.centralDeg / 2) * DEG;
    for (let k = 0; k < list.count; k++) {
      const s = list.slots[k]!;
      const yaw = w.headWorldYaw(s);
      this.peripheral.push(w.posX[s]!, w.posY[s]!, yaw, 0.3, v.rangeM, halfP, 0, PERIPHERAL);
      this.central.push(w.posX[s]!, w.posY[s]!, yaw, 0.3, v.rangeM, halfC, 0, CENTRAL);
    }
    this.peripheral.end();
    this.central.end();
  }

  dispose(): void {
    this.peripheral.dispose();
    this.central.dispose();
    this.peripheral.material.dispose();
    this.central.material.dispose();
  }
}
