import { Box3, type Object3D } from 'three';
import { createProceduralHumanoid, HumanoidGaze, rotationYOf, type ProceduralHumanoidOptions } from '../../lib/three';
import { Gender } from '../../sim/world/entity-kind';
import type { World } from '../../sim/world/world';
import { Palette } from '../palette';

/**
 * A rigged character the sandbox drives as one of its people: its scene graph, its gaze rig,
 * its height at scale 1 (to fit a person's) and the way it faces at rotation 0.
 */
export interface DrivenCharacter {
  readonly root: Object3D;
  readonly rig: HumanoidGaze;
  /** Height of the model at scale 1, metres (top of the head over the lowest point). */
  readonly heightM: number;
  /** Forward of the model at rotation 0, three.js ground axes (glTF +Z; VRM 0.x -Z). */
  readonly forward: { x: number; z: number };
  /** Its eyes (the face view frames them), or null when the model has none. */
  readonly eyes: readonly [Object3D, Object3D] | null;
  /** What it is, for the status line: "built-in humanoid" or the file's name and kind. */
  readonly label: string;
  /** Per-frame work of the model itself (a VRM's update: look-at, expressions, springs), wall seconds. */
  tick(dtS: number): void;
  dispose(): void;
}

/** The built-in procedural humanoid as a DrivenCharacter, shirt by gender as the block figures' torsos. */
export function builtInCharacter(gender = 0, options: ProceduralHumanoidOptions = {}): DrivenCharacter {
  const shirt = gender === Gender.female ? Palette.female : gender === Gender.male ? Palette.male : Palette.unknownGender;
  const trousers = gender === Gender.female ? Palette.femaleLegs : Palette.maleLegs;
  const root = createProceduralHumanoid({ heightM: 1, shirt, trousers, ...options });
  const rig = new HumanoidGaze(root);
  return {
    root, rig, heightM: 1, forward: { x: 0, z: 1 }, label: 'built-in humanoid', eyes: eyesOf(rig.bones.leftEye, rig.bones.rightEye),
    tick: () => undefined,
    dispose: () => disposeTree(root),
  };
}

/** Both eyes, or null. */
export function eyesOf(left: Object3D | null | undefined, right: Object3D | null | undefined): readonly [Object3D, Object3D] | null {
  return left && right ? [left, right] : null;
}

/** Height of `root` at its current scale, metres (bounding box of its meshes). */
export function modelHeight(root: Object3D): number {
  root.updateMatrixWorld(true);
  const box = new Box3().setFromObject(root, true);
  return Math.max(1e-3, box.max.y - box.min.y);
}

/** Stands `c` where the person in `slot` is, facing its body's facing, scaled to `heightM` (sim -> three: (x, h, -y), yaw about +Y). */
export function placeOnSlot(c: DrivenCharacter, world: World, slot: number, heightM: number): void {
  const s = heightM / c.heightM;
  c.root.position.set(world.posX[slot]!, 0, -world.posY[slot]!);
  c.root.rotation.set(0, rotationYOf(world.bodyYaw[slot]!, c.forward), 0);
  c.root.scale.setScalar(s);
}

/** Disposes every geometry and material under `root`. */
export function disposeTree(root: Object3D): void {
  root.traverse((o) => {
    const m = o as Partial<{ geometry: { dispose(): void }; material: { dispose(): void } | { dispose(): void }[] }>;
    m.geometry?.dispose();
    if (Array.isArray(m.material)) m.material.forEach((x) => x.dispose());
    else m.material?.dispose();
  });
}
