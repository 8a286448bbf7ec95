import type { SimConfig } from '../config/config-schema';
import { ENTITY_KINDS, KIND_COUNT } from '../world/entity-kind';
import type { Rng } from '../random/rng-streams';

/**
 * A subject's profile (paper, Section 4: personality and gender, preferences as a bias per kind;
 * Study 1's observations add a glance style). Drawn once per subject from its own stream.
 */
export interface ProfileDraw {
  extrovert: boolean;
  /** Short-glancer (true) or long-glancer (false). */
  shortGlancer: boolean;
}

/** Draws personality (P(extrovert) = extrovertShare), then glance style (P(short) = shortGlancerShare). Two draws. */
export function drawProfile(rng: Rng, p: SimConfig['profiles']): ProfileDraw {
  const extrovert = rng.next() < p.extrovertShare;
  const shortGlancer = rng.next() < p.shortGlancerShare;
  return { extrovert, shortGlancer };
}

/** The numbers a profile contributes to a decision. */
export interface ChoiceProfile {
  /** Multiplies the choice weight of people. */
  personChoiceScale: number;
  /** Multiplies the look probability of people (the result is capped at 1). */
  personLookScale: number;
  /** Choice weights are raised to this power: above 1 narrows the set picked from, below 1 spreads it. */
  choiceSharpness: number;
  /** Skew of the duration draw's CDF variable (u' = u^skew). */
  durationSkew: number;
  /** Multiplies the memory span. */
  memoryScale: number;
  /** Bias per entity kind (index = kind code), from config.profiles.preferences (missing kinds: 1). */
  preference: Float64Array;
}

/** Preference bias per kind code from the configuration (kinds not listed get 1). */
export function preferenceBiases(p: SimConfig['profiles']): Float64Array {
  const out = new Float64Array(KIND_COUNT).fill(1);
  for (let k = 0; k < KIND_COUNT; k++) {
    const v = p.preferences[ENTITY_KINDS[k]!];
    if (v !== undefined) out[k] = v;
  }
  return out;
}

/**
 * The four profile combinations (index: extrovert * 2 + shortGlancer), precomputed once per
 * configuration so that decisions read plain numbers.
 */
export function choiceProfiles(p: SimConfig['profiles']): ChoiceProfile[] {
  const pref = preferenceBiases(p);
  const out: ChoiceProfile[] = [];
  for (const extrovert of [false, true]) {
    for (const short of [false, true]) {
      const pers = extrovert ? p.personality.extrovert : p.personality.introvert;
      const style = short ? p.glanceStyle.short : p.glanceStyle.long;
      out.push({
        personChoiceScale: pers.personChoiceScale,
        personLookScale: pers.personLookScale,
        choiceSharpness: style.choiceSharpness,
        durationSkew: style.durationSkew,
        memoryScale: style.memoryScale,
        preference: pref,
      });
    }
  }
  return out;
}

/** Index into choiceProfiles() of a profile. */
export function profileIndex(extrovert: boolean, shortGlancer: boolean): number {
  return (extrovert ? 2 : 0) + (shortGlancer ? 1 : 0);
}

/** A profile that changes nothing (all scales 1): the paper's bare decision step, for tests and baselines. */
export function neutralProfile(): ChoiceProfile {
  return { personChoiceScale: 1, personLookScale: 1, choiceSharpness: 1, durationSkew: 1, memoryScale: 1, preference: new Float64Array(KIND_COUNT).fill(1) };
}
