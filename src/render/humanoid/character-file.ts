import { Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { VRMLoaderPlugin, type VRM } from '@pixiv/three-vrm';
import { HumanoidGaze } from '../../lib/three';
import { disposeTree, eyesOf, modelHeight, type DrivenCharacter } from './driven-character';

/** Largest character file read, bytes (a detailed VRM is 10-30 MB). */
export const MAX_CHARACTER_BYTES = 100 * 1024 * 1024;

/**
 * A user's character file (GLB, or VRM 0.x / 1.0 through three-vrm) as a DrivenCharacter. A VRM
 * is driven through its humanoid, look-at and expressions; any other GLB through its bones by
 * name (VRM, Mixamo, VRoid, Rigify, Biped) and its blink morph targets. Rejects with a message
 * naming the file and what was missing; the file's own text never reaches markup.
 */
export async function loadCharacterFile(name: string, data: ArrayBuffer): Promise<DrivenCharacter> {
  if (data.byteLength > MAX_CHARACTER_BYTES) throw new Error(`${name}: ${(data.byteLength / 1048576).toFixed(0)} MB; expected a GLB or VRM file of at most ${MAX_CHARACTER_BYTES / 1048576} MB`);
  const head = new Uint8Array(data, 0, Math.min(4, data.byteLength));
  if (String.fromCharCode(...head) !== 'glTF') throw new Error(`${name}: not a binary glTF (GLB or VRM) file; expected the bytes "glTF" at its start`);
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  let gltf;
  try {
    gltf = await loader.parseAsync(data, '');
  } catch (e) {
    throw new Error(`${name}: could not be read as glTF (${e instanceof Error ? e.message : String(e)})`);
  }
  const vrm = gltf.userData.vrm as VRM | undefined;
  const root = vrm ? vrm.scene : gltf.scene;
  const rig = vrm ? HumanoidGaze.fromVRM(vrm) : new HumanoidGaze(root);
  if (rig.bones.head === undefined && rig.bones.neck === undefined) {
    disposeTree(root);
    throw new Error(`${name}: no head or neck bone found; expected a VRM humanoid or bones named like Head, Neck, Spine (VRM, Mixamo, VRoid, Rigify, Biped names)`);
  }
  root.traverse((o) => { o.frustumCulled = false; });
  const forward = vrm?.meta.metaVersion === '0' ? new Vector3(0, 0, -1) : new Vector3(0, 0, 1);
  const parts = [vrm ? `VRM ${vrm.meta.metaVersion === '0' ? '0.x' : '1.0'}` : 'GLB', `${Object.keys(rig.bones).length} gaze bones`, rig.blink ? rig.blink.description : 'no blink'];
  return {
    root, rig, heightM: modelHeight(root), forward: { x: forward.x, z: forward.z }, label: `${name} (${parts.join(', ')})`,
    // A VRM's eyes turn through its look-at: its raw eye bones show where they are.
    eyes: vrm ? eyesOf(vrm.humanoid.getRawBoneNode('leftEye'), vrm.humanoid.getRawBoneNode('rightEye')) : eyesOf(rig.bones.leftEye, rig.bones.rightEye),
    tick: (dt) => vrm?.update(dt),
    dispose: () => disposeTree(root),
  };
}
