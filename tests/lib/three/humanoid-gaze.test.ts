import { beforeAll, describe, expect, it } from 'vitest';
import { Bone, Matrix4, Quaternion, SkinnedMesh, Vector3, type Object3D } from 'three';
import { clone as cloneSkinned } from 'three/examples/jsm/utils/SkeletonUtils.js';
import { VRMLoaderPlugin, type VRM } from '@pixiv/three-vrm';
import { BLINK_MORPHS, createProceduralHumanoid, HumanoidGaze, type GazeAngles } from '../../../src/lib/three';
import { configWith, mergeConfig } from '../../../src/sim/config/defaults';
import { calibratedPreset } from '../../../src/report/calibrated-defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Flag } from '../../../src/sim/world/world';
import { exportGlb, loadGlb, makeTestVrm } from './gltf-in-node';

const DEG = Math.PI / 180;
const UP = new Vector3(0, 1, 0);

/** A recorded track of realised angles: every subject of a bus-stop run, every half second for 40 s. */
function recordedTrack(): GazeAngles[] {
  const sim = new Simulation(configWith(mergeConfig(calibratedPreset(), { scene: 'busstop', seed: 2 })), getScene('busstop'));
  const w = sim.world, out: GazeAngles[] = [];
  for (let i = 1; i <= 40 * 60; i++) {
    sim.step();
    if (i % 30 !== 0) continue;
    for (let s = 0; s < w.count; s++) {
      if (!w.isActive(s) || !w.has(s, Flag.subject)) continue;
      out.push({ torsoYaw: w.torsoYaw[s]!, headYaw: w.headYaw[s]!, headPitch: w.headPitch[s]!, eyeYaw: w.eyeYaw[s]!, eyePitch: w.eyePitch[s]!, lid: w.lid[s]! });
    }
  }
  return out;
}

/** Rotation of `node` in the frame of `root`, from three's own world matrices. */
function rotationIn(root: Object3D, node: Object3D, out = new Quaternion()): Quaternion {
  const m = new Matrix4().copy(root.matrixWorld).invert().multiply(node.matrixWorld);
  const p = new Vector3(), s = new Vector3();
  m.decompose(p, out, s);
  return out;
}

/** Yaw then pitch in the root's frame for a character facing `fwd`: Yaw(yaw) * Pitch(pitch). */
function yawPitch(fwd: Vector3, yaw: number, pitch: number): Quaternion {
  const pitchAxis = new Vector3().crossVectors(fwd, UP).normalize();
  return new Quaternion().setFromAxisAngle(UP, yaw).multiply(new Quaternion().setFromAxisAngle(pitchAxis, pitch));
}

type Expect = Record<string, Quaternion>;
/** What each bone's turn from its rest must be for `a` (neck share s, torso shares 0.3, 0.3, 0.4 cumulative). */
function expected(a: GazeAngles, fwd: Vector3, neckShare: number): Expect {
  const T = a.torsoYaw;
  return {
    spine: yawPitch(fwd, 0.3 * T, 0), chest: yawPitch(fwd, 0.6 * T, 0), upperChest: yawPitch(fwd, T, 0),
    neck: yawPitch(fwd, T + neckShare * a.headYaw, neckShare * a.headPitch),
    head: yawPitch(fwd, T + a.headYaw, a.headPitch),
    leftEye: yawPitch(fwd, T + a.headYaw + a.eyeYaw, a.headPitch + a.eyePitch),
    rightEye: yawPitch(fwd, T + a.headYaw + a.eyeYaw, a.headPitch + a.eyePitch),
  };
}

/**
 * Largest angle (degrees) between each bone's measured turn from rest and the expected one, over
 * the track; with `eyesBySight` the eyes' by their line of sight only (a VRM look-at sets the eyes'
 * yaw and pitch in the head's frame, which leaves their roll about the line of sight its own).
 */
function worstErrorDeg(rig: HumanoidGaze, bones: Record<string, Object3D>, track: GazeAngles[], fwd: Vector3, neckShare: number, after?: () => void, eyesBySight = false): number {
  const root = rig.root;
  root.updateMatrixWorld(true);
  const rest = Object.fromEntries(Object.entries(bones).map(([k, b]) => [k, rotationIn(root, b).clone()]));
  let worst = 0;
  const q = new Quaternion();
  for (const a of track) {
    rig.apply(a);
    after?.();
    root.updateMatrixWorld(true);
    const e = expected(a, fwd, neckShare);
    for (const [k, b] of Object.entries(bones)) {
      const turn = rotationIn(root, b, q).multiply(rest[k]!.clone().invert());
      const err = eyesBySight && k.endsWith('Eye') ? fwd.clone().applyQuaternion(turn).angleTo(fwd.clone().applyQuaternion(e[k]!)) / DEG : turn.angleTo(e[k]!) / DEG;
      worst = Math.max(worst, err);
    }
  }
  return worst;
}

const DRIVEN = ['spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye'] as const;
function bonesByName(root: Object3D, names: Record<string, string>): Record<string, Object3D> {
  return Object.fromEntries(Object.entries(names).map(([k, n]) => [k, root.getObjectByName(n)!]));
}
const SAME_NAMES = Object.fromEntries(DRIVEN.map((n) => [n, n]));

let track: GazeAngles[] = [];
beforeAll(() => {
  track = recordedTrack();
});

describe('HumanoidGaze: a rigged humanoid driven by the realised angles', () => {
  it('the built-in humanoid\'s bones reproduce a recorded track within 1 degree, head split between neck and head as configured', () => {
    expect(track.length).toBeGreaterThan(300);
    // The track moves every part: eyes and head both ways, the head down (ground), the torso.
    expect(Math.max(...track.map((a) => Math.abs(a.eyeYaw)))).toBeGreaterThan(10 * DEG);
    expect(Math.max(...track.map((a) => Math.abs(a.headYaw)))).toBeGreaterThan(20 * DEG);
    expect(Math.min(...track.map((a) => a.headPitch))).toBeLessThan(-5 * DEG);
    for (const neckShare of [0.5, 0.25]) {
      const h = createProceduralHumanoid();
      const rig = new HumanoidGaze(h, { neckShare });
      expect(Object.keys(rig.bones).sort()).toEqual([...DRIVEN].sort());
      expect(worstErrorDeg(rig, bonesByName(h, SAME_NAMES), track, new Vector3(0, 0, 1), neckShare)).toBeLessThan(1);
    }
  });

  it('blink morph weights follow the lid closure', () => {
    const h = createProceduralHumanoid();
    const rig = new HumanoidGaze(h);
    expect(rig.blink?.description).toBe('morph eyeBlinkLeft, eyeBlinkRight on 1 mesh');
    const mesh = h.getObjectByName('humanoid-body') as SkinnedMesh;
    const li = mesh.morphTargetDictionary![BLINK_MORPHS.left]!, ri = mesh.morphTargetDictionary![BLINK_MORPHS.right]!;
    const lids = track.map((a) => a.lid);
    expect(Math.max(...lids)).toBeGreaterThan(0.5);
    for (const a of track) {
      rig.apply(a);
      expect(mesh.morphTargetInfluences![li]).toBe(a.lid);
      expect(mesh.morphTargetInfluences![ri]).toBe(a.lid);
    }
  });

  it('limits are never exceeded, whatever the input', () => {
    const h = createProceduralHumanoid();
    const rig = new HumanoidGaze(h, { limitsDeg: { headYaw: 60 } });
    const L = rig.limitsDeg;
    const bones = bonesByName(h, SAME_NAMES);
    h.updateMatrixWorld(true);
    const rest = Object.fromEntries(Object.entries(bones).map(([k, b]) => [k, rotationIn(h, b).clone()]));
    const fwd = new Vector3(0, 0, 1), left = new Vector3(1, 0, 0);
    const dir = (k: string) => fwd.clone().applyQuaternion(rotationIn(h, bones[k]!).multiply(rest[k]!.clone().invert()));
    const yawOf = (d: Vector3) => Math.atan2(d.dot(left), d.dot(fwd)) / DEG;
    const pitchOf = (d: Vector3) => Math.asin(d.y) / DEG;
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    const eps = 1e-6;
    for (let i = 0; i < 400; i++) {
      rig.apply({ torsoYaw: rnd() * 3, headYaw: rnd() * 3, headPitch: rnd() * 2, eyeYaw: rnd() * 2, eyePitch: rnd() * 2, lid: rnd() * 3 });
      h.updateMatrixWorld(true);
      const chest = dir('upperChest'), head = dir('head'), eye = dir('leftEye');
      expect(Math.abs(yawOf(chest))).toBeLessThanOrEqual(L.torsoYaw + eps);
      expect(Math.abs(yawOf(head) - yawOf(chest))).toBeLessThanOrEqual(L.headYaw + eps);
      expect(pitchOf(head)).toBeLessThanOrEqual(L.headUp + eps);
      expect(pitchOf(head)).toBeGreaterThanOrEqual(-L.headDown - eps);
      expect(Math.abs(yawOf(eye) - yawOf(head))).toBeLessThanOrEqual(L.eyeYaw + eps);
      expect(pitchOf(eye) - pitchOf(head)).toBeLessThanOrEqual(L.eyeUp + eps);
      expect(pitchOf(eye) - pitchOf(head)).toBeGreaterThanOrEqual(-L.eyeDown - eps);
      const infl = (h.getObjectByName('humanoid-body') as SkinnedMesh).morphTargetInfluences!;
      expect(infl.every((x) => x >= 0 && x <= 1)).toBe(true);
    }
  });

  it('closes eyelid bones when the model has no blink morph targets', () => {
    const h = createProceduralHumanoid();
    const head = h.getObjectByName('head')!;
    const lids = (['leftUpperEyelid', 'rightUpperEyelid'] as const).map((name) => { const b = new Bone(); b.name = name; head.add(b); return b; });
    const rig = new HumanoidGaze(h, { blink: null, eyelidCloseDeg: 40 });
    expect(rig.drivesLids).toBe(true);
    h.updateMatrixWorld(true);
    const rest = lids.map((b) => rotationIn(h, b).clone());
    for (const lid of [0, 0.5, 1]) {
      rig.apply({ torsoYaw: 0.1, headYaw: 0.3, headPitch: -0.1, eyeYaw: 0, eyePitch: 0, lid });
      h.updateMatrixWorld(true);
      const headTurn = yawPitch(new Vector3(0, 0, 1), 0.4, -0.1);
      // Each lid turns with the head, then down about the left-right axis by lid x 40 degrees.
      const want = headTurn.clone().multiply(new Quaternion().setFromAxisAngle(new Vector3(-1, 0, 0), -40 * DEG * lid));
      lids.forEach((b, i) => expect(rotationIn(h, b).multiply(rest[i]!.clone().invert()).angleTo(want) / DEG).toBeLessThan(1e-3));
    }
  });

  it('respects a rest pose with arbitrary bone axes (Mixamo names, `mixamorig:` prefixed), and the pose an animation wrote', () => {
    const h = cloneSkinned(createProceduralHumanoid());
    const mixamo: Record<string, string> = { hips: 'Hips', spine: 'Spine', chest: 'Spine1', upperChest: 'Spine2', neck: 'Neck', head: 'Head', leftEye: 'LeftEye', rightEye: 'RightEye' };
    let seed = 3;
    const rnd = () => ((seed = (seed * 48271) % 2147483647) / 2147483647) * 2 - 1;
    h.traverse((o) => {
      if (!(o as Bone).isBone) return;
      if (mixamo[o.name]) o.name = `mixamorig:${mixamo[o.name]}`;
      // Bone axes of their own, as an exporter leaves them.
      o.quaternion.setFromAxisAngle(new Vector3(rnd(), rnd(), rnd()).normalize(), rnd() * 2);
    });
    const rig = new HumanoidGaze(h);
    const names = Object.fromEntries(DRIVEN.map((n) => [n, `mixamorig:${mixamo[n]}`]));
    expect(Object.fromEntries(Object.entries(rig.bones).map(([k, b]) => [k, b!.name]))).toEqual(names);
    const bones = bonesByName(h, names);
    const rest = DRIVEN.map((n) => bones[n]!.quaternion.clone());
    expect(worstErrorDeg(rig, bones, track.slice(0, 120), new Vector3(0, 0, 1), rig.neckShare)).toBeLessThan(1);
    // A zero pose puts every bone back on its rest.
    rig.apply({ torsoYaw: 0, headYaw: 0, headPitch: 0, eyeYaw: 0, eyePitch: 0, lid: 0 });
    DRIVEN.forEach((n, i) => expect(bones[n]!.quaternion.angleTo(rest[i]!)).toBeLessThan(1e-6));
    // An animation's pose of the head (written since the last apply) is the base the gaze turns from.
    const a: GazeAngles = { torsoYaw: 0, headYaw: 0.4, headPitch: -0.2, eyeYaw: 0, eyePitch: 0, lid: 0 };
    const head = bones.head!;
    const nod = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 0.3);
    head.quaternion.copy(rest[DRIVEN.indexOf('head')]!).premultiply(nod);
    h.updateMatrixWorld(true);
    const animated = rotationIn(h, head).clone();
    h.updateMatrixWorld(true);
    rig.apply(a);
    h.updateMatrixWorld(true);
    const turn = rotationIn(h, head).multiply(animated.clone().invert());
    expect(turn.angleTo(yawPitch(new Vector3(0, 0, 1), 0.4, -0.2)) / DEG).toBeLessThan(1);
  });

  it('a GLB exported by GLTFExporter from the built-in humanoid loads with GLTFLoader and is driven the same', async () => {
    const original = createProceduralHumanoid();
    const gltf = await loadGlb(await exportGlb(original));
    const loaded = gltf.scene;
    const a = new HumanoidGaze(original), b = new HumanoidGaze(loaded);
    expect(Object.keys(b.bones).sort()).toEqual([...DRIVEN].sort());
    // One primitive per material: every one carries the two targets.
    expect(b.blink?.description).toBe('morph eyeBlinkLeft, eyeBlinkRight on 7 meshes');
    const mesh = loaded.getObjectByProperty('type', 'SkinnedMesh') as SkinnedMesh;
    const li = mesh.morphTargetDictionary![BLINK_MORPHS.left]!;
    expect(worstErrorDeg(b, bonesByName(loaded, SAME_NAMES), track, new Vector3(0, 0, 1), b.neckShare, () => expect(mesh.morphTargetInfluences![li]).toBeGreaterThanOrEqual(0))).toBeLessThan(1);
    let worst = 0;
    for (const s of track.slice(0, 100)) {
      a.apply(s);
      b.apply(s);
      original.updateMatrixWorld(true);
      loaded.updateMatrixWorld(true);
      for (const n of DRIVEN) worst = Math.max(worst, rotationIn(original, original.getObjectByName(n)!).angleTo(rotationIn(loaded, loaded.getObjectByName(n)!)));
      expect(mesh.morphTargetInfluences![li]).toBeCloseTo(s.lid, 6);
    }
    expect(worst / DEG).toBeLessThan(1e-3);
  });

  it('works with a VRM 1.0 loaded by @pixiv/three-vrm: normalised bones, look-at eyes, blink expressions', async () => {
    const glb = await makeTestVrm();
    const gltf = await loadGlb(glb, (l) => l.register((parser) => new VRMLoaderPlugin(parser)));
    const vrm = gltf.userData.vrm as VRM;
    expect(vrm).toBeDefined();
    expect(vrm.meta.metaVersion).toBe('1');
    const rig = HumanoidGaze.fromVRM(vrm);
    expect(rig.drivesEyes && rig.drivesLids).toBe(true);
    expect(rig.blink?.description).toBe('VRM expressions blinkLeft, blinkRight');
    // Measured on the raw bones (the skeleton the mesh is skinned to), after vrm.update.
    const raw = Object.fromEntries(DRIVEN.map((n) => [n, vrm.humanoid.getRawBoneNode(n)!]));
    const mesh = vrm.scene.getObjectByProperty('type', 'SkinnedMesh') as SkinnedMesh;
    const li = mesh.morphTargetDictionary![BLINK_MORPHS.left]!;
    let lidWorst = 0;
    const worst = worstErrorDeg(rig, raw, track, new Vector3(0, 0, 1), rig.neckShare, () => vrm.update(1 / 60), true);
    for (const s of track.slice(0, 60)) {
      rig.apply(s);
      vrm.update(1 / 60);
      lidWorst = Math.max(lidWorst, Math.abs(mesh.morphTargetInfluences![li]! - s.lid));
    }
    expect(worst).toBeLessThan(1);
    expect(lidWorst).toBeLessThan(1e-6);
  });
});
