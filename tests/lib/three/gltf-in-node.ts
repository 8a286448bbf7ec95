import type { Object3D } from 'three';
import { createProceduralHumanoid } from '../../../src/lib/three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';

/**
 * glTF in node without a browser: three's GLTFExporter reads its Blob through FileReader, which
 * node 20 lacks (Blob, TextDecoder and the rest exist); this FileReader does what the exporter
 * asks of it, from Blob.arrayBuffer().
 */
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((b) => { this.result = b; this.onloadend?.(); });
  }
  readAsDataURL(blob: Blob): void {
    void blob.arrayBuffer().then((b) => { this.result = `data:${blob.type};base64,${Buffer.from(b).toString('base64')}`; this.onloadend?.(); });
  }
}
const g = globalThis as { FileReader?: unknown };
g.FileReader ??= NodeFileReader;

/** `root` exported as a GLB (binary glTF). */
export async function exportGlb(root: Object3D): Promise<ArrayBuffer> {
  return (await new GLTFExporter().parseAsync(root, { binary: true })) as ArrayBuffer;
}

/** A GLB parsed by GLTFLoader; `register` adds plugins (three-vrm's VRMLoaderPlugin). */
export function loadGlb(data: ArrayBuffer, register?: (l: GLTFLoader) => void): Promise<GLTF> {
  const loader = new GLTFLoader();
  register?.(loader);
  return loader.parseAsync(data, '');
}

/** The JSON chunk of a GLB, edited by `edit`, written back (the binary chunk kept). */
export function editGlbJson(glb: ArrayBuffer, edit: (json: Record<string, unknown>) => void): ArrayBuffer {
  const view = new DataView(glb);
  const jsonLen = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, jsonLen))) as Record<string, unknown>;
  edit(json);
  let text = new TextEncoder().encode(JSON.stringify(json));
  const pad = (4 - (text.length % 4)) % 4;
  if (pad > 0) { const t = new Uint8Array(text.length + pad).fill(0x20); t.set(text); text = t; }
  const bin = new Uint8Array(glb, 20 + jsonLen);
  const out = new Uint8Array(12 + 8 + text.length + bin.length);
  const ov = new DataView(out.buffer);
  ov.setUint32(0, 0x46546c67, true);
  ov.setUint32(4, 2, true);
  ov.setUint32(8, out.length, true);
  ov.setUint32(12, text.length, true);
  ov.setUint32(16, 0x4e4f534a, true);
  out.set(text, 20);
  out.set(bin, 20 + text.length);
  return out.buffer;
}

/**
 * A minimal VRM 1.0 made from the built-in humanoid: its GLB plus the VRMC_vrm extension (meta,
 * humanoid bones by node, blink expressions bound to the lid morph targets, a bone look-at whose
 * range maps pass angles through unchanged), so that three-vrm can be tested without a download.
 */
export async function makeTestVrm(): Promise<ArrayBuffer> {
  return editGlbJson(await exportGlb(createProceduralHumanoid()), (json) => {
    const nodes = json.nodes as { name?: string; mesh?: number }[];
    const node = (name: string) => nodes.findIndex((n) => n.name === name);
    const human = ['hips', 'spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot',
      'leftShoulder', 'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightShoulder', 'rightUpperArm', 'rightLowerArm', 'rightHand'];
    const body = nodes.findIndex((n) => n.mesh !== undefined);
    const bind = (index: number) => ({ morphTargetBinds: [{ node: body, index, weight: 1 }], isBinary: false });
    const pass = { inputMaxValue: 90, outputScale: 90 };
    json.extensionsUsed = [...((json.extensionsUsed as string[]) ?? []), 'VRMC_vrm'];
    json.extensions = {
      VRMC_vrm: {
        specVersion: '1.0',
        meta: { name: 'procedural humanoid', authors: ['idle gaze sandbox'], licenseUrl: 'https://vrm.dev/licenses/1.0/' },
        humanoid: { humanBones: Object.fromEntries(human.map((h) => [h, { node: node(h) }])) },
        expressions: { preset: { blink: bind(0), blinkLeft: bind(0), blinkRight: bind(1) } },
        lookAt: { type: 'bone', offsetFromHeadBone: [0, 0.11, 0.09], rangeMapHorizontalInner: pass, rangeMapHorizontalOuter: pass, rangeMapVerticalDown: pass, rangeMapVerticalUp: pass },
      },
    };
  });
}
