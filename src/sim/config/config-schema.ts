import { z } from 'zod';

// The page forbids eval by its Content Security Policy; zod must not try to compile validators.
z.config({ jitless: true });

/**
 * The schema of the simulation configuration: one typed object holding every parameter of the
 * model, with units in the field names (S seconds, M metres, Deg degrees, Hz per second,
 * Mps metres per second). Defaults live in data/defaults.json; data/README.md gives the source
 * of every number. The same schema validates imports in the panel and `--config` on the CLI,
 * and is published as JSON Schema in data/schema/config.schema.json.
 */

const prob = z.number().min(0).max(1);
const durationS = z.number().min(0).max(3600);
const positiveM = z.number().gt(0).max(10000);
const angleDeg = z.number().min(0).max(360);
const accelDegS2 = z.number().gt(0).max(1000000).describe('Peak angular acceleration, degrees per second squared');

/** Four values per target type (paper, Section 4), plus the observed average used by the triangular draw. */
export const targetRowSchema = z
  .object({
    choice: prob.describe('Choice Probability: relative weight of this type when one target is picked among the potential targets'),
    look: prob.describe('Look Probability: chance to actually look at the picked target'),
    minS: durationS.describe('Minimum gaze duration, seconds'),
    maxS: durationS.describe('Maximum gaze duration, seconds'),
    avgS: durationS.describe('Average gaze duration, seconds (mean of the triangular draw; must lie in [min, max])'),
  })
  .strict()
  .superRefine((row, ctx) => {
    if (row.minS > row.maxS) ctx.addIssue({ code: 'custom', path: ['minS'], message: `minimum ${row.minS} s is above maximum ${row.maxS} s; expected minS <= maxS` });
    if (row.avgS < row.minS || row.avgS > row.maxS) ctx.addIssue({ code: 'custom', path: ['avgS'], message: `average ${row.avgS} s is outside [${row.minS}, ${row.maxS}] s; expected minS <= avgS <= maxS` });
  });

const durationRangeSchema = z
  .object({ minS: durationS, maxS: durationS, avgS: durationS })
  .strict()
  .superRefine((row, ctx) => {
    if (row.minS > row.maxS) ctx.addIssue({ code: 'custom', path: ['minS'], message: `minimum ${row.minS} s is above maximum ${row.maxS} s; expected minS <= maxS` });
    if (row.avgS < row.minS || row.avgS > row.maxS) ctx.addIssue({ code: 'custom', path: ['avgS'], message: `average ${row.avgS} s is outside [${row.minS}, ${row.maxS}] s; expected minS <= avgS <= maxS` });
  });

const fallbackWeightsSchema = z
  .object({ ground: prob, ahead: prob, left: prob, right: prob, otherSide: prob })
  .strict()
  .describe('Relative weights of the fallback directions (never up, up-left or up-right: paper, Study 2)');

const fallbackSchema = z
  .object({
    weights: fallbackWeightsSchema,
    groundOnDecline: prob.describe('Chance that a declined look (gaze aversion) goes to the ground first (paper, Study 2)'),
    durations: z.object({ ground: durationRangeSchema, other: durationRangeSchema }).strict(),
  })
  .strict()
  .superRefine((f, ctx) => {
    const w = f.weights;
    if (w.ground + w.ahead + w.left + w.right + w.otherSide <= 0) ctx.addIssue({ code: 'custom', path: ['weights'], message: 'all fallback weights are zero; expected at least one weight above 0' });
  });

const distributionSchema = z.enum(['uniform', 'triangular']).describe('uniform(min, max) as in the paper, or triangular on [min, max] with mean avgS');

const samplingSchema = z
  .enum(['stratified', 'independent'])
  .describe("How a run's look decisions and gaze durations are drawn: stratified per decision-table type and fallback direction (each draw keeps its distribution; a run's look shares and mean durations follow the table closely) or independently per draw");

const zoneRowSchema = z.object({ object: targetRowSchema, person: targetRowSchema }).strict();

export const ZONE_NAMES = ['intimate', 'personal', 'social', 'public', 'extra'] as const;
export type ZoneName = (typeof ZONE_NAMES)[number];

const waitingTableSchema = z
  .object({ intimate: zoneRowSchema, personal: zoneRowSchema, social: zoneRowSchema, public: zoneRowSchema, extra: zoneRowSchema })
  .strict()
  .superRefine((t, ctx) => {
    let total = 0;
    for (const zn of ZONE_NAMES) total += t[zn].object.choice + t[zn].person.choice;
    if (total <= 0) ctx.addIssue({ code: 'custom', path: [], message: 'all choice probabilities are zero; expected at least one above 0' });
  });

const walkingTableSchema = z
  .object({ sameGender: targetRowSchema, oppositeGender: targetRowSchema, shops: targetRowSchema, cars: targetRowSchema, other: targetRowSchema })
  .strict()
  .superRefine((t, ctx) => {
    const total = t.sameGender.choice + t.oppositeGender.choice + t.shops.choice + t.cars.choice + t.other.choice;
    if (total <= 0) ctx.addIssue({ code: 'custom', path: [], message: 'all choice probabilities are zero; expected at least one above 0' });
  });

const mixSchema = z.object({ slow: prob, neutral: prob, fast: prob }).strict();

export const simConfigSchema = z
  .object({
    version: z.literal(1),
    seed: z.number().int().min(0).max(4294967295).describe('Seed of the simulation: same seed and configuration give the same trace'),
    scene: z.string().min(1).max(64).regex(/^[a-z0-9_-]+$/, 'expected a scene name of lowercase letters, digits, - or _').describe('Scene name, a file in data/scenes'),
    behaviour: z.enum(['model', 'none', 'random']).describe('model: the paper; none: no gaze (baseline); random: purely random gaze (baseline)'),
    stepHz: z.number().int().min(10).max(240).describe('Fixed simulation steps per simulated second'),
    perception: z
      .object({
        zones: z
          .object({ intimateM: positiveM, personalM: positiveM, socialM: positiveM, publicM: positiveM, rangeM: positiveM })
          .strict()
          .superRefine((zn, ctx) => {
            const order: [keyof typeof zn, number][] = [['intimateM', zn.intimateM], ['personalM', zn.personalM], ['socialM', zn.socialM], ['publicM', zn.publicM], ['rangeM', zn.rangeM]];
            for (let i = 1; i < order.length; i++) {
              if (order[i]![1] <= order[i - 1]![1]) ctx.addIssue({ code: 'custom', path: [order[i]![0]], message: `${order[i]![1]} m is not above ${order[i - 1]![0]} (${order[i - 1]![1]} m); expected increasing zone radii` });
            }
          }),
        blindCones: z.object({ socialDeg: angleDeg, publicDeg: angleDeg }).strict(),
        view: z
          .object({ centralDeg: angleDeg, peripheralDeg: angleDeg, rangeM: positiveM })
          .strict()
          .superRefine((v, ctx) => {
            if (v.centralDeg > v.peripheralDeg) ctx.addIssue({ code: 'custom', path: ['centralDeg'], message: `central view ${v.centralDeg} deg is wider than peripheral ${v.peripheralDeg} deg; expected centralDeg <= peripheralDeg` });
          }),
        approachSpeedMps: z.number().min(0).max(50),
      })
      .strict(),
    waiting: z.object({ updateHz: z.number().gt(0).max(60), durationDistribution: distributionSchema, sampling: samplingSchema, table: waitingTableSchema, fallback: fallbackSchema }).strict(),
    walking: z.object({ updateHz: z.number().gt(0).max(60), durationDistribution: distributionSchema, sampling: samplingSchema, table: walkingTableSchema, fallback: fallbackSchema }).strict(),
    memory: z.object({ spanS: durationS, capacity: z.number().int().min(0).max(64), ownObjectsExempt: z.boolean() }).strict(),
    watchfulness: z
      .object({ enabled: z.boolean(), interruptProbability: prob, minGazeS: durationS, higherArea: z.boolean(), closerZone: z.boolean() })
      .strict(),
    profiles: z
      .object({
        extrovertShare: prob,
        shortGlancerShare: prob,
        femaleShare: prob,
        assignment: z
          .enum(['stratified', 'independent'])
          .describe('How subjects get their personality and glance style: stratified over the subject ordinals (the shares met as exactly as the subject count allows) or an independent draw per subject'),
        personality: z
          .object({
            extrovert: z.object({ personLookScale: z.number().min(0).max(10), personChoiceScale: z.number().min(0).max(10) }).strict(),
            introvert: z.object({ personLookScale: z.number().min(0).max(10), personChoiceScale: z.number().min(0).max(10) }).strict(),
          })
          .strict(),
        glanceStyle: z
          .object({
            short: z.object({ durationSkew: z.number().gt(0).max(10), choiceSharpness: z.number().min(0).max(10), memoryScale: z.number().min(0).max(10) }).strict(),
            long: z.object({ durationSkew: z.number().gt(0).max(10), choiceSharpness: z.number().min(0).max(10), memoryScale: z.number().min(0).max(10) }).strict(),
          })
          .strict(),
        preferences: z.record(z.enum(['person', 'shop', 'lamp', 'picket', 'car', 'bus', 'bench', 'sign', 'bin', 'shelter', 'phone', 'bag', 'facade']), z.number().min(0).max(100)),
      })
      .strict(),
    realisation: z
      .object({
        eyes: z.object({ yawRangeDeg: angleDeg, upDeg: angleDeg, downDeg: angleDeg, peakSpeedDegS: z.number().gt(0).max(2000), accelDegS2: accelDegS2 }).strict(),
        head: z
          .object({
            yawRangeDeg: angleDeg,
            upDeg: angleDeg,
            downDeg: angleDeg,
            peakSpeedDegS: z.number().gt(0).max(2000),
            accelDegS2: accelDegS2,
            latencyS: durationS,
            alignment: prob.describe('Head alignment (Pejsa et al. 2015): 0 the head turns only as far as the eyes cannot reach, 1 the head faces the target'),
          })
          .strict(),
        torso: z.object({ yawRangeDeg: angleDeg, peakSpeedDegS: z.number().gt(0).max(2000), accelDegS2: accelDegS2, thresholdDeg: angleDeg, minGazeS: durationS }).strict(),
        speedClass: z.object({ slow: z.number().gt(0).max(1), neutral: z.number().gt(0).max(1), fast: z.number().gt(0).max(1) }).strict(),
        speedClassMix: z
          .object({ waiting: mixSchema, walking: mixSchema })
          .strict()
          .superRefine((m, ctx) => {
            for (const k of ['waiting', 'walking'] as const) {
              if (m[k].slow + m[k].neutral + m[k].fast <= 0) ctx.addIssue({ code: 'custom', path: [k], message: 'all speed-class shares are zero; expected at least one above 0' });
            }
          }),
        blinks: z
          .object({
            gazeShiftThresholdDeg: angleDeg,
            gazeShiftProbability: prob,
            leadS: durationS,
            spontaneousPerMin: z.number().min(0).max(120),
            refractoryS: durationS.describe('Shortest interval between two spontaneous blinks, seconds'),
            minDurationS: durationS,
            maxDurationS: durationS,
            closeFraction: z.number().gt(0).lt(1).describe('Share of a blink spent closing the lids (the rest reopens them)'),
            ambientEvents: z.boolean().describe('Also emit blink events for non-subjects (their lids move either way)'),
          })
          .strict()
          .superRefine((b, ctx) => {
            if (b.minDurationS > b.maxDurationS) ctx.addIssue({ code: 'custom', path: ['minDurationS'], message: `minimum ${b.minDurationS} s is above maximum ${b.maxDurationS} s; expected minDurationS <= maxDurationS` });
          }),
      })
      .strict(),
    directions: z
      .object({
        groundAheadM: positiveM.describe('Ground gaze: point on the ground this far ahead of the subject, metres'),
        levelDistanceM: positiveM.describe('Ahead, left, right and random gazes: point this far away at eye height, metres'),
        sideDeg: angleDeg.describe('Left and right gazes: yaw from the body facing, degrees'),
        otherSideM: positiveM.describe('Other-side gaze when the scene has no farSideY: point this far to the subject\'s left, metres'),
        otherSideAheadM: z.number().min(0).max(10000).describe('Other-side gaze: the point is also this far ahead along the facing, metres'),
      })
      .strict()
      .describe('Where the relative-direction (fallback) gazes point'),
    randomGaze: z
      .object({
        entityShare: prob.describe('Random baseline: chance to look at a uniformly random perceived entity (else a random direction)'),
        minS: durationS,
        maxS: durationS,
        yawRangeDeg: angleDeg.describe('Random direction: yaw uniform within +- this of the body facing, degrees'),
        upDeg: angleDeg.describe('Random direction: pitch up to this above level, degrees'),
        downDeg: angleDeg.describe('Random direction: pitch down to this below level, degrees'),
      })
      .strict()
      .superRefine((r, ctx) => {
        if (r.minS > r.maxS) ctx.addIssue({ code: 'custom', path: ['minS'], message: `minimum ${r.minS} s is above maximum ${r.maxS} s; expected minS <= maxS` });
      })
      .describe('The purely random gaze baseline (behaviour: random)'),
    crowd: z
      .object({
        scale: z.number().gt(0).max(1000).describe('Multiplies every crowd count and spawn rate of the scene'),
        subjects: z.number().int().min(0).max(200000).nullable().describe('Number of subjects; null keeps the scene default'),
        ambientGaze: z.enum(['facing', 'model']).describe('Gaze of non-subjects: their own facing, or the same model'),
      })
      .strict(),
    trace: z.object({ sampleHz: z.number().min(0).max(240), tracks: z.boolean() }).strict(),
  })
  .strict();

/** The whole configuration, as validated. */
export type SimConfig = z.infer<typeof simConfigSchema>;
export type TargetRow = z.infer<typeof targetRowSchema>;
export type WaitingTable = SimConfig['waiting']['table'];
export type WalkingTable = SimConfig['walking']['table'];
export type FallbackConfig = SimConfig['walking']['fallback'];
