import type { Mesh, Object3D } from 'three';
import { normalizeBoneName } from './humanoid-bones';

/** Morph-target (blend-shape) names that close the lids, matched after normalizeBoneName: one eye, or both at once. */
export interface BlinkMorphNames {
  left: readonly string[];
  right: readonly string[];
  both: readonly string[];
}

/**
 * The common blend-shape names: ARKit (`eyeBlinkLeft`), VRM 0.x presets (`Blink_L`, `Blink`),
 * VRoid's (`Fcl_EYE_Close_L`), Character Creator / Daz style (`Eye_Blink_L`, `EyesClosed`).
 */
export const DEFAULT_BLINK_MORPHS: BlinkMorphNames = {
  left: ['eyeBlinkLeft', 'eyeBlink_L', 'blinkLeft', 'Blink_L', 'Eye_Blink_L', 'EyeClosed_L', 'Fcl_EYE_Close_L', 'leftEyeClosed'],
  right: ['eyeBlinkRight', 'eyeBlink_R', 'blinkRight', 'Blink_R', 'Eye_Blink_R', 'EyeClosed_R', 'Fcl_EYE_Close_R', 'rightEyeClosed'],
  both: ['blink', 'eyesClosed', 'eyeBlink', 'Fcl_EYE_Close', 'eyes_close', 'blinks'],
};

/** Where lid closure goes: set(left, right), each 0 open to 1 closed. */
export interface BlinkTarget {
  set(left: number, right: number): void;
  /** What it drives, for reports and tests (for example `morph eyeBlinkLeft, eyeBlinkRight on 1 mesh`). */
  readonly description: string;
}

type Influence = { mesh: Mesh; index: number };

/**
 * The blink morph targets of every mesh under `root` (a character may split its face over several
 * meshes): each eye's own targets when the model has both, else one target for both lids. Null
 * when the model has none.
 */
export function findBlinkMorphs(root: Object3D, names: BlinkMorphNames = DEFAULT_BLINK_MORPHS): BlinkTarget | null {
  const left: Influence[] = [], right: Influence[] = [], both: Influence[] = [];
  const found = new Set<string>();
  let meshes = 0;
  root.traverse((o) => {
    const m = o as Mesh;
    const dict = m.morphTargetDictionary;
    if (!dict || !m.morphTargetInfluences) return;
    const byNorm = new Map<string, [string, number]>();
    for (const [name, index] of Object.entries(dict)) byNorm.set(normalizeBoneName(name), [name, index]);
    const pick = (list: readonly string[], out: Influence[]): boolean => {
      for (const n of list) {
        const hit = byNorm.get(normalizeBoneName(n));
        if (hit) { out.push({ mesh: m, index: hit[1] }); found.add(hit[0]); return true; }
      }
      return false;
    };
    const l = pick(names.left, left), r = pick(names.right, right);
    const b = !(l && r) && pick(names.both, both);
    if (l || r || b) meshes++;
  });
  if (left.length + right.length + both.length === 0) return null;
  const description = `morph ${[...found].join(', ')} on ${meshes} mesh${meshes === 1 ? '' : 'es'}`;
  return {
    description,
    set(l: number, r: number): void {
      for (const t of left) t.mesh.morphTargetInfluences![t.index] = l;
      for (const t of right) t.mesh.morphTargetInfluences![t.index] = r;
      const m = Math.max(l, r);
      for (const t of both) t.mesh.morphTargetInfluences![t.index] = m;
    },
  };
}

/** What the blink needs of a VRM's expression manager (three-vrm's VRMExpressionManager has it). */
export interface ExpressionManagerLike {
  getExpression(name: string): unknown;
  setValue(name: string, weight: number): void;
}

/** Blinks through a VRM's expressions: `blinkLeft` and `blinkRight` when it has both, else `blink`. Null when it has neither. */
export function vrmExpressionBlink(em: ExpressionManagerLike): BlinkTarget | null {
  const has = (n: string) => em.getExpression(n) != null;
  if (has('blinkLeft') && has('blinkRight')) {
    return { description: 'VRM expressions blinkLeft, blinkRight', set: (l, r) => { em.setValue('blinkLeft', l); em.setValue('blinkRight', r); } };
  }
  if (has('blink')) return { description: 'VRM expression blink', set: (l, r) => em.setValue('blink', Math.max(l, r)) };
  return null;
}
