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

/**
 * The subject ordinal k of a `subject#k` stream key (World.streamKey, optionally prefixed as in
 * `street:subject#17`), or -1 for any other key (passers-by `person#k`, `uid:n`).
 */
export function subjectOrdinal(streamKey: string | undefined): number {
  if (streamKey === undefined) return -1;
  const m = /(?:^|:)subject#(\d+)$/.exec(streamKey);
  return m ? Number(m[1]) : -1;
}

/** The 32 bits of an ordinal 0 <= k < 2^32 in reverse order (the base-2 radical inverse of k, times 2^32), unsigned. */
export function reverseBits32(k: number): number {
  let x = k >>> 0;
  let r = 0;
  for (let i = 0; i < 32; i++) {
    r = ((r << 1) | (x & 1)) >>> 0;
    x >>>= 1;
  }
  return r;
}

/**
 * Point of subject ordinal k in [0, 1): the base-2 radical inverse of k (van der Corput: 0, 1/2,
 * 1/4, 3/4, ...) with a digital shift, its 32 binary digits XORed with the run's `shiftBits`,
 * plus `jitter` in [0, 1) below the last digit. Any 2^m consecutive ordinals have distinct low m
 * bits, so their points fall into the 2^m intervals of width 2^-m one each (the XOR permutes the
 * intervals); with shiftBits uniform on 32-bit integers and jitter uniform, every single point is
 * uniform on [0, 1).
 */
export function stratifiedPoint(k: number, shiftBits: number, jitter: number): number {
  return (((reverseBits32(k) ^ shiftBits) >>> 0) + jitter) / 4294967296;
}

/** Name of the run-level stream that gives the stratified assignment its digital shift (its first two draws, the same for every subject of a run). */
export const PROFILE_OFFSET_STREAM = 'profiles:assignment';

/**
 * The profile cell of a point u in [0, 1) of the cumulative distribution over the four cells, in
 * the order of profileIndex(): introvert-long, introvert-short, extrovert-long, extrovert-short,
 * with P(extrovert) = extrovertShare and P(short) = shortGlancerShare independent of each other.
 */
export function profileAt(u: number, p: SimConfig['profiles']): ProfileDraw {
  const pe = p.extrovertShare, ps = p.shortGlancerShare;
  let c = (1 - pe) * (1 - ps);
  if (u < c) return { extrovert: false, shortGlancer: false };
  c += (1 - pe) * ps;
  if (u < c) return { extrovert: false, shortGlancer: true };
  c += pe * (1 - ps);
  if (u < c) return { extrovert: true, shortGlancer: false };
  // Guard the rounding of the cumulative sums: u below 1 with no extrovert-short mass left.
  if (pe * ps === 0) return pe > 0 ? { extrovert: true, shortGlancer: false } : ps > 0 ? { extrovert: false, shortGlancer: true } : { extrovert: false, shortGlancer: false };
  return { extrovert: true, shortGlancer: true };
}

/**
 * A person's profile. Always consumes two draws of its own stream `rng` (so that later draws of
 * that stream, such as the tick phase, do not depend on the assignment mode).
 *
 * - `profiles.assignment: "independent"`, and every person who is not a subject: personality with
 *   P(extrovert) = extrovertShare, then glance style with P(short) = shortGlancerShare, from those
 *   two draws (independent Bernoulli draws per person).
 * - `"stratified"` (subjects, whose `streamKey` is `subject#k`): the point stratifiedPoint(k) of
 *   the cumulative distribution over the four cells (see profileAt), with one digital shift per
 *   run drawn from the stream PROFILE_OFFSET_STREAM of `streams`. Any 2^m consecutive ordinals
 *   fall into 2^m distinct intervals of width 2^-m, so every run of consecutive subjects (the
 *   first 9 at the bus stop, or those who replace them) meets the configured shares about as
 *   exactly as its size allows (exactly, for every 4 with the default shares of 0.5), while the
 *   shift keeps every subject's marginal distribution the configured one and independent of all
 *   other streams. Why: with 9 subjects,
 *   independent draws leave the number of short-glancers with a standard deviation of 1.5, and the
 *   tables' cells swing with it (data/README.md, "Subject profiles").
 *
 * Without `streamKey` and `streams` (older callers), the draw is independent.
 */
export function drawProfile(rng: Rng, p: SimConfig['profiles'], streamKey?: string, streams?: RngStreamSource): ProfileDraw {
  const a = rng.next();
  const b = rng.next();
  const k = p.assignment === 'stratified' && streams !== undefined ? subjectOrdinal(streamKey) : -1;
  if (k < 0) return { extrovert: a < p.extrovertShare, shortGlancer: b < p.shortGlancerShare };
  const run = streams!.stream(PROFILE_OFFSET_STREAM);
  const shiftBits = Math.floor(run.next() * 4294967296) >>> 0;
  return profileAt(stratifiedPoint(k, shiftBits, run.next()), p);
}

/** What drawProfile needs of the simulation's streams (RngStreams). */
export interface RngStreamSource {
  stream(name: string): Rng;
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
