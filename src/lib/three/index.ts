/**
 * The three.js side of the library: drive a rigged humanoid (VRM, Mixamo, any GLB) from the
 * realised gaze angles, a built-in procedural humanoid, and conversions between three's frame and
 * the library's ground frame. Imports three; the core (`../index.ts`) does not.
 */
export { HumanoidGaze, DEFAULT_LIMITS_DEG, type GazeAngles, type GazeLimitsDeg, type HumanoidGazeOptions, type LookAtLike, type VRMLike } from './humanoid-gaze';
export { DEFAULT_BONE_NAMES, GAZE_BONES, extendBoneNames, findGazeBones, normalizeBoneName, type BoneNameTable, type GazeBoneName } from './humanoid-bones';
export { DEFAULT_BLINK_MORPHS, findBlinkMorphs, vrmExpressionBlink, type BlinkMorphNames, type BlinkTarget, type ExpressionManagerLike } from './blink-targets';
export { createProceduralHumanoid, BLINK_MORPHS, type ProceduralHumanoidOptions } from './procedural-humanoid';
export { facingOf, groundOf, rotationYOf, toThree } from './sim-frame';
