import type { Bone, Object3D } from 'three';

/** The bones the gaze drives, by their VRM humanoid names. */
export const GAZE_BONES = ['spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye', 'leftUpperEyelid', 'rightUpperEyelid'] as const;
export type GazeBoneName = (typeof GAZE_BONES)[number];

/** A bone-name table: for each gaze bone, the node names that may hold it (first match wins). */
export type BoneNameTable = Partial<Record<GazeBoneName, readonly string[]>>;

/**
 * The common naming schemes, matched after `normalizeBoneName` (case, separators and the
 * `mixamorig:` prefix with or without its colon, which three's GLTFLoader drops): VRM humanoid
 * names, Mixamo's (`mixamorig:Spine`, `Spine1`, `Spine2`, `Neck`, `Head`, `LeftEye`), VRoid's raw
 * bones (`J_Bip_C_Spine`, `J_Adj_L_FaceEye`), Blender/Rigify-style (`spine.001`, `eye.L`), and
 * 3ds Max Biped (`Bip01 Spine1`). Extend it with `extendBoneNames`.
 */
export const DEFAULT_BONE_NAMES: Required<BoneNameTable> = {
  spine: ['spine', 'mixamorigspine', 'jbipcspine', 'bip01spine', 'bip001spine', 'spine01', 'spine001'],
  chest: ['chest', 'mixamorigspine1', 'spine1', 'jbipcchest', 'bip01spine1', 'bip001spine1', 'spine02', 'spine002'],
  upperChest: ['upperchest', 'mixamorigspine2', 'spine2', 'jbipcupperchest', 'bip01spine2', 'bip001spine2', 'spine03', 'spine003'],
  neck: ['neck', 'mixamorigneck', 'jbipcneck', 'bip01neck', 'bip001neck', 'neck01'],
  head: ['head', 'mixamorighead', 'jbipchead', 'bip01head', 'bip001head'],
  leftEye: ['lefteye', 'mixamoriglefteye', 'eyel', 'eyeleft', 'leye', 'jadjlfaceeye', 'jbiplfaceeye', 'bip01leye', 'lefteyeball', 'eyeballl'],
  rightEye: ['righteye', 'mixamorigrighteye', 'eyer', 'eyeright', 'reye', 'jadjrfaceeye', 'jbiprfaceeye', 'bip01reye', 'righteyeball', 'eyeballr'],
  leftUpperEyelid: ['leftuppereyelid', 'lefteyelid', 'eyelidl', 'eyelidupperl', 'uppereyelidl', 'lideyel', 'lidupperl'],
  rightUpperEyelid: ['rightuppereyelid', 'righteyelid', 'eyelidr', 'eyelidupperr', 'uppereyelidr', 'lideyer', 'lidupperr'],
};

/** A node name reduced for matching: lower case, letters and digits only (`mixamorig:LeftEye` and `mixamorigLeftEye` -> `mixamoriglefteye`). */
export function normalizeBoneName(name: string): string {
  return name.toLowerCase().replace(/[^a-z0-9]/g, '');
}

/** The default table with the user's names added in front (theirs are tried first). */
export function extendBoneNames(extra: BoneNameTable, base: BoneNameTable = DEFAULT_BONE_NAMES): BoneNameTable {
  const out: BoneNameTable = { ...base };
  for (const k of Object.keys(extra) as GazeBoneName[]) out[k] = [...(extra[k] ?? []), ...(base[k] ?? [])];
  return out;
}

/**
 * Finds the gaze bones under `root` by the table: for each bone, the first name of its list that
 * some node has (bones before other nodes, then traversal order). Missing bones are left out.
 */
export function findGazeBones(root: Object3D, table: BoneNameTable = DEFAULT_BONE_NAMES): Partial<Record<GazeBoneName, Object3D>> {
  const byName = new Map<string, Object3D>();
  root.traverse((o) => {
    const n = normalizeBoneName(o.name);
    // A bone wins over another node of the same name (a mesh called Head).
    const seen = byName.get(n);
    if (n.length > 0 && (!seen || (!(seen as Bone).isBone && (o as Bone).isBone))) byName.set(n, o);
  });
  const out: Partial<Record<GazeBoneName, Object3D>> = {};
  for (const bone of GAZE_BONES) {
    for (const name of table[bone] ?? []) {
      const o = byName.get(normalizeBoneName(name));
      if (o) { out[bone] = o; break; }
    }
  }
  return out;
}
