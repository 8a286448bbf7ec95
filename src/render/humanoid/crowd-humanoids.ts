import { Group, type Camera } from 'three';
import type { GazeAngles } from '../../lib/three';
import { Flag, type World } from '../../sim/world/world';
import { readRealisedAngles } from '../../lib/gaze-pose';
import { builtInCharacter, placeOnSlot, type DrivenCharacter } from './driven-character';

/** Most humanoids drawn at once (each is a skinned mesh of its own: 7 draw calls). */
export const MAX_CROWD_HUMANOIDS = 8;
/** Only subjects this near the camera get one, metres. */
export const CROWD_HUMANOID_RANGE_M = 30;

const NEED = Flag.active | Flag.person | Flag.subject;

/**
 * The built-in humanoid for the subjects nearest the camera (up to MAX_CROWD_HUMANOIDS within
 * CROWD_HUMANOID_RANGE_M, standing ones: a seated person keeps its block figure), placed and posed
 * from the world every frame; their block figures are hidden through `hidden` (PeopleView's mask).
 */
export class CrowdHumanoids {
  readonly group = new Group();
  enabled = false;
  private readonly pool: DrivenCharacter[][] = [[], [], []];
  private readonly pose: GazeAngles = { torsoYaw: 0, headYaw: 0, headPitch: 0, eyeYaw: 0, eyePitch: 0, lid: 0 };
  private nearSlots = new Int32Array(MAX_CROWD_HUMANOIDS);
  private nearD2 = new Float64Array(MAX_CROWD_HUMANOIDS);

  constructor() {
    this.group.name = 'crowd-humanoids';
  }

  /**
   * Places the humanoids for this frame and marks the slots they stand for in `hidden` (cleared
   * first, grown to the world). `seatedHeightM`: the crowd's seated height (those keep their figures).
   */
  update(world: World, camera: Camera, seatedHeightM: number, hidden: Uint8Array<ArrayBuffer>): Uint8Array<ArrayBuffer> {
    const mask = hidden.length >= world.capacity ? hidden : new Uint8Array(world.capacity);
    mask.fill(0);
    for (const list of this.pool) for (const c of list) c.root.visible = false;
    let n = 0;
    if (this.enabled) {
      const cx = camera.position.x, cy = -camera.position.z, R2 = CROWD_HUMANOID_RANGE_M * CROWD_HUMANOID_RANGE_M;
      // The nearest subjects, by insertion into a short sorted list.
      for (let s = 0; s < world.count; s++) {
        if ((world.flags[s]! & NEED) !== NEED || Math.abs(world.height[s]! - seatedHeightM) < 0.005) continue;
        const dx = world.posX[s]! - cx, dy = world.posY[s]! - cy, d2 = dx * dx + dy * dy;
        if (d2 > R2 || (n === MAX_CROWD_HUMANOIDS && d2 >= this.nearD2[n - 1]!)) continue;
        let k = Math.min(n, MAX_CROWD_HUMANOIDS - 1);
        while (k > 0 && this.nearD2[k - 1]! > d2) { this.nearD2[k] = this.nearD2[k - 1]!; this.nearSlots[k] = this.nearSlots[k - 1]!; k--; }
        this.nearD2[k] = d2;
        this.nearSlots[k] = s;
        if (n < MAX_CROWD_HUMANOIDS) n++;
      }
    }
    const used = [0, 0, 0];
    for (let k = 0; k < n; k++) {
      const s = this.nearSlots[k]!, g = world.gender[s]!;
      const list = this.pool[g]!;
      let c = list[used[g]!];
      if (!c) { c = builtInCharacter(g); list.push(c); this.group.add(c.root); }
      used[g]!++;
      this.show(c, world, s, mask);
    }
    return mask;
  }

  private show(c: DrivenCharacter, world: World, s: number, mask: Uint8Array): void {
    placeOnSlot(c, world, s, world.height[s]!);
    c.rig.apply(readRealisedAngles(world, s, this.pose));
    c.root.visible = true;
    mask[s] = 1;
  }

  dispose(): void {
    for (const list of this.pool) for (const c of list) c.dispose();
  }
}
