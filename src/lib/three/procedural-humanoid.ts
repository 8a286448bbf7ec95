import {
  Bone, BoxGeometry, BufferAttribute, CapsuleGeometry, Float32BufferAttribute, Group, Matrix4, MeshStandardMaterial,
  Skeleton, SkinnedMesh, SphereGeometry, Uint16BufferAttribute, type BufferGeometry,
} from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

/** Options of the built-in humanoid: its height, metres, and colours (hex). */
export interface ProceduralHumanoidOptions {
  heightM?: number;
  skin?: number;
  shirt?: number;
  trousers?: number;
  hair?: number;
  iris?: number;
}

/** Height the body below is modelled at, metres (scaled to `heightM`). */
const BASE_HEIGHT_M = 1.75;
/** Eyeball radius, metres (an adult's is about 12 mm). */
const EYE_R = 0.012;
/** An open upper lid covers the eyeball's top LID_OPEN_RAD (from the top); closing adds LID_CLOSE_RAD at its edge, radians. */
const LID_OPEN_RAD = (65 * Math.PI) / 180;
const LID_CLOSE_RAD = (85 * Math.PI) / 180;
/** Lid radius over the eyeball's: clear of the eyeball (and the iris) all through a blink's straight-line morph. */
const LID_R = 1.3;

/**
 * The skeleton: VRM humanoid bone names, parent, and the joint's offset from its parent in metres
 * (at 1.75 m), facing +Z with +Y up and the character's left at +X (glTF's convention). Every
 * bone's rest rotation is the identity, so its axes are the model's.
 */
const BONES: readonly [name: string, parent: string | null, x: number, y: number, z: number][] = [
  ['hips', null, 0, 0.95, 0],
  ['spine', 'hips', 0, 0.1, 0],
  ['chest', 'spine', 0, 0.13, 0],
  ['upperChest', 'chest', 0, 0.13, 0],
  ['neck', 'upperChest', 0, 0.14, 0],
  ['head', 'neck', 0, 0.08, 0],
  ['leftEye', 'head', 0.032, 0.11, 0.092],
  ['rightEye', 'head', -0.032, 0.11, 0.092],
  ['leftShoulder', 'upperChest', 0.03, 0.1, 0],
  ['leftUpperArm', 'leftShoulder', 0.14, -0.02, 0],
  ['leftLowerArm', 'leftUpperArm', 0.03, -0.28, 0],
  ['leftHand', 'leftLowerArm', 0.01, -0.25, 0],
  ['rightShoulder', 'upperChest', -0.03, 0.1, 0],
  ['rightUpperArm', 'rightShoulder', -0.14, -0.02, 0],
  ['rightLowerArm', 'rightUpperArm', -0.03, -0.28, 0],
  ['rightHand', 'rightLowerArm', -0.01, -0.25, 0],
  ['leftUpperLeg', 'hips', 0.09, -0.06, 0],
  ['leftLowerLeg', 'leftUpperLeg', 0, -0.42, 0],
  ['leftFoot', 'leftLowerLeg', 0, -0.41, 0],
  ['rightUpperLeg', 'hips', -0.09, -0.06, 0],
  ['rightLowerLeg', 'rightUpperLeg', 0, -0.42, 0],
  ['rightFoot', 'rightLowerLeg', 0, -0.41, 0],
];

/** Names of the blink morph targets (ARKit's). */
export const BLINK_MORPHS = { left: 'eyeBlinkLeft', right: 'eyeBlinkRight' } as const;

type Part = { geometry: BufferGeometry; bone: string };

/**
 * A rigged humanoid made in code, nothing downloaded: one SkinnedMesh on a standard humanoid
 * skeleton (VRM bone names, eyes included, every bone at identity rest rotation), with upper
 * eyelids that close by the morph targets `eyeBlinkLeft` and `eyeBlinkRight`. Each part is rigid
 * on one bone. Facing +Z, feet at the origin, `heightM` tall (default 1.75), eyes 0.13 m below
 * the top of the head as the simulation's people.
 */
export function createProceduralHumanoid(options: ProceduralHumanoidOptions = {}): Group {
  const k = (options.heightM ?? BASE_HEIGHT_M) / BASE_HEIGHT_M;
  const bones = new Map<string, Bone>();
  const world = new Map<string, [number, number, number]>();
  for (const [name, parent, x, y, z] of BONES) {
    const b = new Bone();
    b.name = name;
    b.position.set(x * k, y * k, z * k);
    if (parent) bones.get(parent)!.add(b);
    bones.set(name, b);
    const p = parent ? world.get(parent)! : [0, 0, 0];
    world.set(name, [p[0] + x * k, p[1] + y * k, p[2] + z * k]);
  }
  const at = (bone: string, g: BufferGeometry, dx = 0, dy = 0, dz = 0): Part => {
    const o = world.get(bone)!;
    g.scale(k, k, k).translate(o[0] + dx * k, o[1] + dy * k, o[2] + dz * k);
    return { geometry: g, bone };
  };
  const limb = (r: number, len: number) => new CapsuleGeometry(r, len, 4, 10).translate(0, -len / 2 - r * 0.3, 0);
  const skin: Part[] = [
    at('head', new SphereGeometry(0.1, 24, 16).scale(0.92, 1.1, 1), 0, 0.1, 0.005),
    at('head', new BoxGeometry(0.022, 0.04, 0.03), 0, 0.085, 0.1),
    at('neck', new CapsuleGeometry(0.045, 0.07, 4, 10), 0, 0.05, 0),
    at('leftLowerArm', limb(0.035, 0.2)), at('rightLowerArm', limb(0.035, 0.2)),
    at('leftHand', new SphereGeometry(0.045, 10, 8).scale(0.7, 1.2, 0.5), 0, -0.05, 0),
    at('rightHand', new SphereGeometry(0.045, 10, 8).scale(0.7, 1.2, 0.5), 0, -0.05, 0),
  ];
  const shirt: Part[] = [
    at('spine', new CapsuleGeometry(0.14, 0.06, 4, 14).scale(1, 1, 0.7), 0, 0.06, 0),
    at('chest', new CapsuleGeometry(0.15, 0.05, 4, 14).scale(1, 1, 0.7), 0, 0.07, 0),
    at('upperChest', new CapsuleGeometry(0.16, 0.04, 4, 14).scale(1.05, 1, 0.68), 0, 0.06, 0),
    at('leftUpperArm', limb(0.045, 0.22)), at('rightUpperArm', limb(0.045, 0.22)),
  ];
  const trousers: Part[] = [
    at('hips', new CapsuleGeometry(0.15, 0.04, 4, 14).scale(1, 0.8, 0.72), 0, 0, 0),
    at('leftUpperLeg', limb(0.065, 0.32)), at('rightUpperLeg', limb(0.065, 0.32)),
    at('leftLowerLeg', limb(0.05, 0.33)), at('rightLowerLeg', limb(0.05, 0.33)),
    at('leftFoot', new BoxGeometry(0.09, 0.06, 0.24), 0, -0.05, 0.05), at('rightFoot', new BoxGeometry(0.09, 0.06, 0.24), 0, -0.05, 0.05),
  ];
  // Hair: a cap just outside the head's ellipsoid (same centre), down to the forehead.
  const hair: Part[] = [at('head', new SphereGeometry(0.1, 24, 10, 0, Math.PI * 2, 0, Math.PI * 0.4).scale(0.92 * 1.05, 1.1 * 1.04, 1.05), 0, 0.1, 0.005)];
  const eyeWhite: Part[] = [at('leftEye', new SphereGeometry(EYE_R, 16, 12)), at('rightEye', new SphereGeometry(EYE_R, 16, 12))];
  const iris: Part[] = [
    at('leftEye', new SphereGeometry(EYE_R * 0.5, 12, 8).scale(1, 1, 0.5), 0, 0, EYE_R * 0.9),
    at('rightEye', new SphereGeometry(EYE_R * 0.5, 12, 8).scale(1, 1, 0.5), 0, 0, EYE_R * 0.9),
  ];
  // Upper lids: the front half of a cap over each eyeball, on the head (they do not turn with the eye).
  const lidCap = () => new SphereGeometry(EYE_R * LID_R, 16, 8, 0, Math.PI, 0, LID_OPEN_RAD);
  const lids: Part[] = [at('leftEye', lidCap()), at('rightEye', lidCap())].map((p) => ({ ...p, bone: 'head' }));
  const groups = [skin, shirt, trousers, hair, eyeWhite, iris, lids];
  const boneList = BONES.map(([name]) => bones.get(name)!);
  const boneIndex = new Map(boneList.map((b, i) => [b.name, i]));
  const merged = groups.map((parts) => mergeGeometries(parts.map((p) => rigid(p.geometry, boneIndex.get(p.bone)!)))!);
  const geometry = mergeGeometries(merged, true)!;
  addBlinkMorphs(geometry, merged, lids, world);

  const mat = (color: number, roughness = 0.8) => new MeshStandardMaterial({ color, roughness });
  const materials = [
    mat(options.skin ?? 0xd9a882), mat(options.shirt ?? 0x4f7fa8), mat(options.trousers ?? 0x3b3f4a), mat(options.hair ?? 0x3a2a1e),
    mat(0xf4f1ea, 0.4), mat(options.iris ?? 0x3d2b1f, 0.3), mat(options.skin ?? 0xd9a882),
  ];
  ['skin', 'shirt', 'trousers', 'hair', 'eye-white', 'iris', 'eyelid'].forEach((n, i) => (materials[i]!.name = n));
  const mesh = new SkinnedMesh(geometry, materials);
  mesh.name = 'humanoid-body';
  const root = new Group();
  root.name = 'procedural-humanoid';
  root.add(bones.get('hips')!, mesh);
  root.updateMatrixWorld(true);
  mesh.bind(new Skeleton(boneList), new Matrix4());
  return root;
}

/** `g` as a non-indexed part weighted fully to bone `bone` (skinIndex, skinWeight), positions and normals only. */
function rigid(g: BufferGeometry, bone: number): BufferGeometry {
  const flat = g.index ? g.toNonIndexed() : g;
  for (const name of Object.keys(flat.attributes)) if (name !== 'position' && name !== 'normal') flat.deleteAttribute(name);
  const n = flat.getAttribute('position').count;
  const idx = new Uint16Array(n * 4);
  const w = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) { idx[i * 4] = bone; w[i * 4] = 1; }
  flat.setAttribute('skinIndex', new Uint16BufferAttribute(idx, 4));
  flat.setAttribute('skinWeight', new Float32BufferAttribute(w, 4));
  return flat;
}

/**
 * The two blink morph targets (relative, positions and normals): each upper lid slides down over
 * its eyeball, every vertex's angle from the top (about the eyeball's centre) stretched from
 * LID_OPEN_RAD to LID_OPEN_RAD + LID_CLOSE_RAD at the edge, so the closed lid covers the eye from
 * above; every other vertex stays. `merged` are the material groups in order (the lids last).
 */
function addBlinkMorphs(geometry: BufferGeometry, merged: BufferGeometry[], lids: Part[], world: Map<string, [number, number, number]>): void {
  const pos = geometry.getAttribute('position') as BufferAttribute;
  const nor = geometry.getAttribute('normal') as BufferAttribute;
  const total = pos.count;
  let start = 0;
  for (let i = 0; i < merged.length - 1; i++) start += merged[i]!.getAttribute('position').count;
  const left = new Float32Array(total * 3), right = new Float32Array(total * 3);
  const leftN = new Float32Array(total * 3), rightN = new Float32Array(total * 3);
  const stretch = (LID_OPEN_RAD + LID_CLOSE_RAD) / LID_OPEN_RAD;
  const eyes = ['leftEye', 'rightEye'];
  let v = start;
  lids.forEach((lid, li) => {
    // The merged lid is the part made non-indexed (see rigid).
    const n = lid.geometry.index ? lid.geometry.index.count : lid.geometry.getAttribute('position').count;
    const o = world.get(eyes[li]!)!;
    const out = li === 0 ? left : right, outN = li === 0 ? leftN : rightN;
    for (let j = 0; j < n; j++, v++) {
      const x = pos.getX(v) - o[0], y = pos.getY(v) - o[1], z = pos.getZ(v) - o[2];
      const r = Math.hypot(x, y, z), h = Math.hypot(x, z);
      const t = Math.atan2(h, y) * stretch;
      // Same azimuth and radius, the angle from the top stretched (a sphere's normal is its radius).
      const k = h > 0 ? Math.sin(t) / h : 0;
      const cx = x * k * r, cy = r * Math.cos(t), cz = z * k * r;
      out[v * 3] = cx - x; out[v * 3 + 1] = cy - y; out[v * 3 + 2] = cz - z;
      outN[v * 3] = cx / r - nor.getX(v); outN[v * 3 + 1] = cy / r - nor.getY(v); outN[v * 3 + 2] = cz / r - nor.getZ(v);
    }
  });
  const l = new Float32BufferAttribute(left, 3), r = new Float32BufferAttribute(right, 3);
  l.name = BLINK_MORPHS.left;
  r.name = BLINK_MORPHS.right;
  geometry.morphAttributes.position = [l, r];
  geometry.morphAttributes.normal = [new Float32BufferAttribute(leftN, 3), new Float32BufferAttribute(rightN, 3)];
  geometry.morphTargetsRelative = true;
}
