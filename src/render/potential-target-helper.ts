import { Group, MeshBasicMaterial, RingGeometry } from 'three';
import { writeYawPitchMatrix } from './coords';
import { InstancedPool } from './instanced-pool';
import { overlaySlots, type OverlayFrame, type OverlayHelper, type OverlayMode } from './overlay-helper';
import { Palette, linearRgb } from './palette';
import { OVERLAY_BASE_H } from './layout-view';

const AREA_COLORS = [linearRgb(Palette.area1), linearRgb(Palette.area1), linearRgb(Palette.area2), linearRgb(Palette.area3)];
/** At most this many subjects are inspected per frame in `all` mode (inspection is not free). */
export const MAX_INSPECTED_SUBJECTS = 64;
/** At most this many markers in all (capacity of the marker pool grows up to it). */
const MAX_MARKERS = 4096;

/**
 * The current potential targets of a subject (from the gaze model's `inspect()`), each marked by
 * a ring on the ground around the target coloured by its attention area (1 red, 2 amber, 3
 * blue). One instanced ring geometry for every marker.
 */
export class PotentialTargetHelper implements OverlayHelper {
  readonly name = 'potential-targets';
  readonly object = new Group();
  mode: OverlayMode = 'off';
  private readonly pool: InstancedPool;
  /** Markers drawn in the last update. */
  drawn = 0;

  constructor() {
    this.object.name = this.name;
    const ring = new RingGeometry(0.78, 1, 32).rotateX(-Math.PI / 2);
    const mat = new MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.9, depthWrite: false, toneMapped: false });
    this.pool = new InstancedPool('potential-targets', ring, mat, this.object, { color: true, renderOrder: 8 });
  }

  update(frame: OverlayFrame): void {
    const w = frame.world;
    const list = overlaySlots(this.mode, frame);
    const subjects = Math.min(list.count, MAX_INSPECTED_SUBJECTS);
    let n = 0;
    for (let k = 0; k < subjects && n < MAX_MARKERS; k++) {
      const marks = frame.potentialTargets(list.slots[k]!);
      if (!marks) continue;
      this.pool.ensure(Math.min(MAX_MARKERS, n + marks.length));
      const m = this.pool.matrices;
      const col = this.pool.colors;
      for (let j = 0; j < marks.length && n < MAX_MARKERS; j++) {
        const t = marks[j]!.slot;
        if (t < 0 || t >= w.count || !w.isActive(t)) continue;
        const r = Math.max(w.radius[t]!, w.halfLength[t]!, w.halfWidth[t]!, 0.2) + 0.18;
        writeYawPitchMatrix(m, n * 16, w.posX[t]!, OVERLAY_BASE_H + 0.035, -w.posY[t]!, 0, 0, r, 1, r);
        const c = AREA_COLORS[marks[j]!.area] ?? AREA_COLORS[3]!;
        col[n * 3] = c[0];
        col[n * 3 + 1] = c[1];
        col[n * 3 + 2] = c[2];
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
