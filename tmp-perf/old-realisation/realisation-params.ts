import { NEVER_S } from './realisation-state';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { DEG } from '../../src/sim/math/det-math';

/**
 * The `realisation` section of the configuration converted once into the units the controllers
 * use: radians, radians per second, radians per second squared, seconds. Rebuilt whenever the
 * configuration object changes (live edits), never per person or per step.
 */
export interface RealisationParams {
  eyeYawRange: number;
  eyeUp: number;
  eyeDown: number;
  eyePeak: number;
  eyeAccel: number;
  headYawRange: number;
  headUp: number;
  headDown: number;
  headPeak: number;
  headAccel: number;
  /** Seconds from gaze-shift detection to head (and torso) movement onset. */
  headLatencyS: number;
  /** Head alignment in [0, 1] (Pejsa et al. 2015). */
  headAlignment: number;
  torsoYawRange: number;
  torsoPeak: number;
  torsoAccel: number;
  torsoThreshold: number;
  torsoMinGazeS: number;
  /** Peak-speed multipliers indexed by speed class (0 slow, 1 neutral, 2 fast). */
  speedScale: Float64Array;
  blinkShiftThreshold: number;
  blinkShiftProbability: number;
  blinkLeadS: number;
  /** Mean interval between spontaneous blinks, seconds (NEVER_S when the rate is 0). */
  spontaneousMeanS: number;
  refractoryS: number;
  blinkMinS: number;
  blinkMaxS: number;
  closeFraction: number;
  ambientEvents: boolean;
}

/** Converts `config.realisation` (degrees, per minute) into controller units (radians, seconds). */
export function realisationParams(cfg: SimConfig): RealisationParams {
  const r = cfg.realisation;
  const sc = new Float64Array(3);
  sc[0] = r.speedClass.slow;
  sc[1] = r.speedClass.neutral;
  sc[2] = r.speedClass.fast;
  return {
    eyeYawRange: r.eyes.yawRangeDeg * DEG,
    eyeUp: r.eyes.upDeg * DEG,
    eyeDown: r.eyes.downDeg * DEG,
    eyePeak: r.eyes.peakSpeedDegS * DEG,
    eyeAccel: r.eyes.accelDegS2 * DEG,
    headYawRange: r.head.yawRangeDeg * DEG,
    headUp: r.head.upDeg * DEG,
    headDown: r.head.downDeg * DEG,
    headPeak: r.head.peakSpeedDegS * DEG,
    headAccel: r.head.accelDegS2 * DEG,
    headLatencyS: r.head.latencyS,
    headAlignment: r.head.alignment,
    torsoYawRange: r.torso.yawRangeDeg * DEG,
    torsoPeak: r.torso.peakSpeedDegS * DEG,
    torsoAccel: r.torso.accelDegS2 * DEG,
    torsoThreshold: r.torso.thresholdDeg * DEG,
    torsoMinGazeS: r.torso.minGazeS,
    speedScale: sc,
    blinkShiftThreshold: r.blinks.gazeShiftThresholdDeg * DEG,
    blinkShiftProbability: r.blinks.gazeShiftProbability,
    blinkLeadS: r.blinks.leadS,
    spontaneousMeanS: r.blinks.spontaneousPerMin > 0 ? Math.min(60 / r.blinks.spontaneousPerMin, NEVER_S) : NEVER_S,
    refractoryS: r.blinks.refractoryS,
    blinkMinS: r.blinks.minDurationS,
    blinkMaxS: r.blinks.maxDurationS,
    closeFraction: r.blinks.closeFraction,
    ambientEvents: r.blinks.ambientEvents,
  };
}
