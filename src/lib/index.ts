/**
 * Idle gaze as a library (no DOM, no three.js): `IdleGaze` runs the sandbox's simulation core on
 * a world the host owns. The three.js humanoid adapter is the separate entry `./three/index.ts`.
 */
export { IdleGaze, type HostBlink, type HostGaze, type IdleGazeEventName, type IdleGazeEvents, type IdleGazeOptions } from './idle-gaze';
export { HostInputError, type EntityUpdate, type GroundVector, type ObjectKind, type ObjectSpec, type PersonSpec } from './host-entities';
export { newGazePose, type GazePose, type RealisedAngles } from './gaze-pose';
export type { PresetName } from '../ui/presets';
export type { SimConfig } from '../sim/config/config-schema';
export type { GazeModeName } from '../sim/world/world';
export { defaultConfig } from '../sim/config/defaults';
