import { Quaternion, Vector3, type Object3D } from 'three';
import type { RealisedAngles } from '../gaze-pose';
import defaults from '../../../data/defaults.json';
import humanoid from '../../../data/humanoid.json';
import { DEFAULT_BLINK_MORPHS, findBlinkMorphs, vrmExpressionBlink, type BlinkMorphNames, type BlinkTarget, type ExpressionManagerLike } from './blink-targets';
import { DEFAULT_BONE_NAMES, extendBoneNames, findGazeBones, type BoneNameTable, type GazeBoneName } from './humanoid-bones';

const DEG = Math.PI / 180;

/** The realised angles a humanoid takes (the library's GazePose and a trace's track have them). */
export type GazeAngles = RealisedAngles;

/** Largest angles the rig takes, degrees (inputs beyond them are clamped). Default: the simulation's ranges (data/defaults.json, realisation). */
export interface GazeLimitsDeg {
  torsoYaw: number;
  headYaw: number;
  headUp: number;
  headDown: number;
  eyeYaw: number;
  eyeUp: number;
  eyeDown: number;
}

export const DEFAULT_LIMITS_DEG: GazeLimitsDeg = {
  torsoYaw: defaults.realisation.torso.yawRangeDeg,
  headYaw: defaults.realisation.head.yawRangeDeg,
  headUp: defaults.realisation.head.upDeg,
  headDown: defaults.realisation.head.downDeg,
  eyeYaw: defaults.realisation.eyes.yawRangeDeg,
  eyeUp: defaults.realisation.eyes.upDeg,
  eyeDown: defaults.realisation.eyes.downDeg,
};

/** What the eyes of a VRM take instead of eye bones: its look-at, degrees relative to the head (three-vrm's VRMLookAt: yaw to the left, pitch down). */
export interface LookAtLike {
  yaw: number;
  pitch: number;
}

export interface HumanoidGazeOptions {
  /** Bones given directly (they win over the name table); null leaves a bone undriven. */
  bones?: Partial<Record<GazeBoneName, Object3D | null>>;
  /** Names tried before the default table (VRM, Mixamo, VRoid, Rigify, Biped names). */
  names?: BoneNameTable;
  /** The character's forward in its root's frame (default +Z, glTF's; VRM 0.x models face -Z). Up is +Y. */
  forward?: Vector3;
  /** Share of the head's yaw and pitch the neck takes (default data/humanoid.json). */
  neckShare?: number;
  /** Shares of the torso's yaw for spine, chest, upper chest (default data/humanoid.json); a missing bone's share goes to the next one up. */
  torsoShares?: { spine: number; chest: number; upperChest: number };
  limitsDeg?: Partial<GazeLimitsDeg>;
  /** Where lid closure goes; default: the model's blink morph targets (found by `blinkMorphs`), else its eyelid bones. */
  blink?: BlinkTarget | null;
  blinkMorphs?: BlinkMorphNames;
  /** How far an eyelid bone turns down when closed, degrees (default data/humanoid.json). */
  eyelidCloseDeg?: number;
  /** Eyes through a VRM look-at instead of eye bones. */
  lookAt?: LookAtLike | null;
}

/** What `HumanoidGaze.fromVRM` needs of a three-vrm VRM (VRM 0.x or 1.0). */
export interface VRMLike {
  scene: Object3D;
  humanoid: { getNormalizedBoneNode(name: string): Object3D | null | undefined };
  expressionManager?: ExpressionManagerLike | null;
  lookAt?: LookAtLike | null;
  meta?: { metaVersion?: string } | null;
}

function clamp(x: number, lo: number, hi: number): number {
  return x < lo ? lo : x > hi ? hi : x;
}

/** Roles of the driven nodes, in the order their targets are built. */
const ROLE = { none: 0, spine: 1, chest: 2, upperChest: 3, neck: 4, head: 5, leftEye: 6, rightEye: 7, leftUpperEyelid: 8, rightUpperEyelid: 9 } as const;

/**
 * Drives a skinned humanoid's bones from realised gaze angles: the torso's yaw spread over spine,
 * chest and upper chest, the head's yaw and pitch split between neck and head, the eyes (bones, or
 * a VRM's look-at), and the lids (blink morph targets, VRM expressions, or eyelid bones).
 *
 * Each bone turns from the pose under it: its rest pose, or what an animation (a walk cycle) wrote
 * into it since the last `apply`. The targets are rotations in the character root's frame about
 * its up axis (yaw) and its left-right axis (pitch), so that any bone axes work (Mixamo's, VRM's
 * normalised ones): the head's final orientation in the root frame is Yaw(torso + head) * Pitch(head)
 * applied to its base orientation, the eyes' Yaw(torso + head + eyes) * Pitch(head + eyes), as
 * in the simulation (src/sim/realisation). Per apply it allocates nothing.
 */
export class HumanoidGaze {
  readonly root: Object3D;
  /** The bones found, by role. */
  readonly bones: Partial<Record<GazeBoneName, Object3D>>;
  readonly blink: BlinkTarget | null;
  readonly limitsDeg: GazeLimitsDeg;
  readonly neckShare: number;
  private readonly lookAt: LookAtLike | null;
  private readonly up = new Vector3(0, 1, 0);
  private readonly fwd: Vector3;
  private readonly pitchAxis: Vector3;
  private readonly leftAxis: Vector3;
  private readonly torsoCum: [number, number, number];
  private readonly lidCloseRad: number;
  /** The nodes on the way from the root to every driven bone, parents first. */
  private readonly nodes: Object3D[] = [];
  private readonly parentIdx: number[] = [];
  private readonly role: number[] = [];
  private readonly rest: Quaternion[] = [];
  private readonly written: Quaternion[] = [];
  private readonly baseW: Quaternion[] = [];
  private readonly finalW: Quaternion[] = [];
  private readonly q = new Quaternion();
  private readonly qa = new Quaternion();
  private readonly qb = new Quaternion();
  private readonly qHead = new Quaternion();
  private readonly targets: Quaternion[] = Array.from({ length: 10 }, () => new Quaternion());
  private readonly v = new Vector3();
  private readonly eyelids: boolean;

  constructor(root: Object3D, options: HumanoidGazeOptions = {}) {
    this.root = root;
    const found = findGazeBones(root, options.names ? extendBoneNames(options.names) : DEFAULT_BONE_NAMES);
    for (const [k, b] of Object.entries(options.bones ?? {}) as [GazeBoneName, Object3D | null][]) {
      if (b === null) delete found[k];
      else found[k] = b;
    }
    this.bones = found;
    this.lookAt = options.lookAt ?? null;
    if (this.lookAt) { delete found.leftEye; delete found.rightEye; }
    this.fwd = (options.forward ?? new Vector3(0, 0, 1)).clone().projectOnPlane(this.up).normalize();
    if (!(this.fwd.lengthSq() > 0.5)) throw new RangeError('HumanoidGaze: forward must not be vertical; expected a direction on the ground plane of the root');
    this.pitchAxis = new Vector3().crossVectors(this.fwd, this.up).normalize();
    this.leftAxis = new Vector3().crossVectors(this.up, this.fwd).normalize();
    this.limitsDeg = { ...DEFAULT_LIMITS_DEG, ...options.limitsDeg };
    this.neckShare = options.neckShare ?? humanoid.neckShare;
    const sh = options.torsoShares ?? humanoid.torsoShares;
    const present = [found.spine, found.chest, found.upperChest].map((b) => b !== undefined);
    const w = [sh.spine, sh.chest, sh.upperChest];
    // A missing bone's share goes to the next present one up (or down, for the top one).
    const eff = [0, 0, 0];
    let carry = 0;
    for (let i = 0; i < 3; i++) { carry += w[i]!; if (present[i]) { eff[i] = carry; carry = 0; } }
    if (carry > 0) for (let i = 2; i >= 0; i--) if (present[i]) { eff[i]! += carry; break; }
    const total = eff[0]! + eff[1]! + eff[2]! || 1;
    this.torsoCum = [eff[0]! / total, (eff[0]! + eff[1]!) / total, 1];
    this.lidCloseRad = (options.eyelidCloseDeg ?? humanoid.eyelidCloseDeg) * DEG;
    this.eyelids = found.leftUpperEyelid !== undefined || found.rightUpperEyelid !== undefined;
    this.blink = options.blink !== undefined ? options.blink : findBlinkMorphs(root, options.blinkMorphs ?? DEFAULT_BLINK_MORPHS);
    this.buildChain();
  }

  /** A VRM (three-vrm) driven through its normalised humanoid bones, look-at and expressions; call `vrm.update(dt)` after `apply`. */
  static fromVRM(vrm: VRMLike, options: HumanoidGazeOptions = {}): HumanoidGaze {
    const bones: Partial<Record<GazeBoneName, Object3D | null>> = {};
    for (const name of ['spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye'] as const) bones[name] = vrm.humanoid.getNormalizedBoneNode(name) ?? null;
    const blink = vrm.expressionManager ? vrmExpressionBlink(vrm.expressionManager) : null;
    return new HumanoidGaze(vrm.scene, {
      forward: vrm.meta?.metaVersion === '0' ? new Vector3(0, 0, -1) : new Vector3(0, 0, 1),
      lookAt: vrm.lookAt ?? null,
      blink: blink ?? findBlinkMorphs(vrm.scene),
      ...options,
      bones: { ...bones, ...options.bones },
    });
  }

  /** Whether a bone or the look-at drives the eyes, and whether anything closes the lids. */
  get drivesEyes(): boolean {
    return this.lookAt !== null || this.bones.leftEye !== undefined || this.bones.rightEye !== undefined;
  }
  get drivesLids(): boolean {
    return this.blink !== null || this.eyelids;
  }

  private buildChain(): void {
    const index = new Map<Object3D, number>();
    const visit = (o: Object3D): number => {
      if (o === this.root) return -1;
      const seen = index.get(o);
      if (seen !== undefined) return seen;
      if (!o.parent) throw new Error(`HumanoidGaze: bone "${o.name}" is not under the root "${this.root.name}"`);
      const p = visit(o.parent);
      const i = this.nodes.length;
      this.nodes.push(o);
      this.parentIdx.push(p);
      this.role.push(ROLE.none);
      this.rest.push(o.quaternion.clone());
      this.written.push(new Quaternion(NaN, NaN, NaN, NaN));
      this.baseW.push(new Quaternion());
      this.finalW.push(new Quaternion());
      index.set(o, i);
      return i;
    };
    for (const [name, bone] of Object.entries(this.bones) as [GazeBoneName, Object3D][]) this.role[visit(bone)] = ROLE[name];
  }

  private yawPitch(out: Quaternion, yaw: number, pitch: number): Quaternion {
    out.setFromAxisAngle(this.up, yaw);
    return out.multiply(this.qa.setFromAxisAngle(this.pitchAxis, pitch));
  }

  /** Turns the bones and closes the lids for `a` (clamped to the limits). */
  apply(a: GazeAngles): void {
    const L = this.limitsDeg;
    const T = clamp(a.torsoYaw, -L.torsoYaw * DEG, L.torsoYaw * DEG);
    const hy = clamp(a.headYaw, -L.headYaw * DEG, L.headYaw * DEG);
    const hp = clamp(a.headPitch, -L.headDown * DEG, L.headUp * DEG);
    const ey = clamp(a.eyeYaw, -L.eyeYaw * DEG, L.eyeYaw * DEG);
    const ep = clamp(a.eyePitch, -L.eyeDown * DEG, L.eyeUp * DEG);
    const lid = clamp(a.lid, 0, 1);
    const t = this.targets, c = this.torsoCum;
    const hasNeck = this.bones.neck !== undefined, hasHead = this.bones.head !== undefined;
    const ns = !hasHead ? 1 : hasNeck ? this.neckShare : 0;
    t[ROLE.spine].setFromAxisAngle(this.up, c[0] * T);
    t[ROLE.chest].setFromAxisAngle(this.up, c[1] * T);
    t[ROLE.upperChest].setFromAxisAngle(this.up, T);
    this.yawPitch(t[ROLE.neck]!, T + ns * hy, ns * hp);
    this.yawPitch(this.qHead, T + hy, hp);
    t[ROLE.head].copy(this.qHead);
    this.yawPitch(t[ROLE.leftEye]!, T + hy + ey, hp + ep);
    t[ROLE.rightEye].copy(t[ROLE.leftEye]!);
    t[ROLE.leftUpperEyelid].copy(this.qHead).multiply(this.qb.setFromAxisAngle(this.pitchAxis, -this.lidCloseRad * lid));
    t[ROLE.rightUpperEyelid].copy(t[ROLE.leftUpperEyelid]!);
    const n = this.nodes.length;
    for (let i = 0; i < n; i++) {
      const node = this.nodes[i]!, p = this.parentIdx[i]!, r = this.role[i]!;
      const cur = node.quaternion;
      if (r === ROLE.none) {
        if (p < 0) { this.baseW[i]!.copy(cur); this.finalW[i]!.copy(cur); }
        else { this.baseW[i]!.multiplyQuaternions(this.baseW[p]!, cur); this.finalW[i]!.multiplyQuaternions(this.finalW[p]!, cur); }
        continue;
      }
      // The pose under the gaze: the rest, unless something else wrote the bone since our last apply.
      const base = cur.equals(this.written[i]!) ? this.rest[i]! : cur;
      const bw = this.baseW[i]!;
      if (p < 0) bw.copy(base);
      else bw.multiplyQuaternions(this.baseW[p]!, base);
      const fw = this.finalW[i]!.multiplyQuaternions(t[r]!, bw);
      if (p < 0) cur.copy(fw);
      else cur.copy(this.q.copy(this.finalW[p]!).invert().multiply(fw));
      this.written[i]!.copy(cur);
    }
    if (this.lookAt) this.applyLookAt(T + hy + ey, hp + ep);
    this.blink?.set(lid, lid);
  }

  /** The eyes' direction Yaw(gazeYaw) * Pitch(gazePitch) * forward, in the head's frame, as a VRM look-at's degrees. */
  private applyLookAt(gazeYaw: number, gazePitch: number): void {
    const d = this.v.copy(this.fwd).applyQuaternion(this.yawPitch(this.q, gazeYaw, gazePitch)).applyQuaternion(this.qb.copy(this.qHead).invert());
    this.lookAt!.yaw = Math.atan2(d.dot(this.leftAxis), d.dot(this.fwd)) / DEG;
    this.lookAt!.pitch = -Math.asin(Math.max(-1, Math.min(1, d.dot(this.up)))) / DEG;
  }

  /** Puts every driven bone back to its rest rotation and opens the lids. */
  reset(): void {
    for (let i = 0; i < this.nodes.length; i++) if (this.role[i] !== ROLE.none) this.nodes[i]!.quaternion.copy(this.rest[i]!);
    if (this.lookAt) { this.lookAt.yaw = 0; this.lookAt.pitch = 0; }
    this.blink?.set(0, 0);
  }
}
