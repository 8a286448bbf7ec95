import { z } from 'zod';
import { simConfigSchema, ZONE_NAMES } from '../sim/config/config-schema';
import type { BlinkEvent, GazeEvent } from '../sim/events/gaze-event';
import { ENTITY_KINDS } from '../sim/world/entity-kind';
import { GAZE_MODE_NAMES, type GazeModeName } from '../sim/world/world';

/**
 * The trace of one run, format `idle-gaze-trace` version 1: the seed, the full configuration,
 * the people, every gaze and blink, the exposure summaries and intervals and the sampled tracks
 * of the subjects. Times are simulated seconds, distances metres, track angles radians (relative as in
 * the World: torso to body, head to torso, eyes to head), gaze bearings degrees. Numbers are
 * rounded to the fixed decimals of TRACE_DECIMALS so that the same run gives the same bytes.
 * The zod schema below is the source of data/schema/trace.schema.json.
 */

export const TRACE_FORMAT = 'idle-gaze-trace' as const;
export const TRACE_VERSION = 1 as const;

/** Decimals kept per quantity (deterministic rounding with det-math roundTo). */
export const TRACE_DECIMALS = {
  /** Simulated seconds: 0.1 ms. */
  time: 4,
  /** Metres: 1 mm. */
  metres: 3,
  /** Radians: 0.0001 rad (0.006 degrees). */
  radians: 4,
  /** Degrees: 0.01 degree. */
  degrees: 2,
  /** Probabilities: 1e-6. */
  probability: 6,
  /** Eyelid closure 0..1. */
  lid: 3,
} as const;

const finite = z.number().refine(Number.isFinite, 'expected a finite number');
const timeS = z.number().min(0).max(1e9);
const uid = z.number().int().min(1);

const gazeModeSchema = z.enum(GAZE_MODE_NAMES as unknown as [GazeModeName, ...GazeModeName[]]);
const kindSchema = z.enum(ENTITY_KINDS);

/** One gaze, exactly the fields of GazeEvent (src/sim/events/gaze-event.ts). */
export const traceGazeSchema = z
  .object({
    id: z.number().int().min(0),
    agent: uid,
    situation: z.enum(['waiting', 'walking']),
    start: timeS,
    end: timeS,
    plannedS: z.number().min(0).max(1e6),
    direction: gazeModeSchema,
    targetId: uid.nullable(),
    targetKind: kindSchema.nullable(),
    targetType: z.string().min(1).max(64),
    zone: z.enum(ZONE_NAMES).nullable(),
    area: z.union([z.literal(1), z.literal(2), z.literal(3)]).nullable(),
    distanceM: z.number().min(0).max(1e6).nullable(),
    bearingDeg: z.number().min(-360).max(360).nullable(),
    farSide: z.boolean(),
    reason: z.enum(['choice', 'fallback', 'interrupted']),
    endCause: z.enum(['elapsed', 'interrupted', 'lost', 'subject-left', 'run-end']).nullable(),
    choiceP: z.number().min(0).max(1).nullable(),
    lookP: z.number().min(0).max(1).nullable(),
    candidates: z.number().int().min(0),
    targetPoint: z.tuple([finite, finite, finite]),
  })
  .strict()
  .superRefine((g, ctx) => {
    if (g.end < g.start) ctx.addIssue({ code: 'custom', path: ['end'], message: `end ${g.end} s is before start ${g.start} s; expected end >= start` });
  });

export const traceBlinkSchema = z
  .object({ agent: uid, start: timeS, end: timeS, cause: z.enum(['gaze-shift', 'spontaneous']) })
  .strict()
  .superRefine((b, ctx) => {
    if (b.end < b.start) ctx.addIssue({ code: 'custom', path: ['end'], message: `end ${b.end} s is before start ${b.start} s; expected end >= start` });
  });

/** Exposure summary of one subject (SimEvent `exposure`): seconds per decision-table type present around it. */
export const traceExposureSchema = z
  .object({ agent: uid, time: timeS, exposureS: z.record(z.string().min(1).max(64), z.number().min(0).max(1e9)) })
  .strict();

/**
 * One interval during which a target of decision-table type `type` was present around a subject
 * (SimEvent `presence`): Table 1's "time present" as intervals, for annotation exports. A
 * subject's intervals of a type add up to its exposure summary of that type. Absent from traces
 * recorded before intervals were kept.
 */
export const tracePresenceSchema = z
  .object({ agent: uid, type: z.string().min(1).max(64), start: timeS, end: timeS })
  .strict()
  .superRefine((x, ctx) => {
    if (x.end < x.start) ctx.addIssue({ code: 'custom', path: ['end'], message: `end ${x.end} s is before start ${x.start} s; expected end >= start` });
  });

/** A subject's profile as the behaviour drew it (null when the behaviour does not expose one). */
export const traceProfileSchema = z
  .object({
    personality: z.enum(['extrovert', 'introvert']),
    glanceStyle: z.enum(['short', 'long']),
  })
  .strict();

export const tracePersonSchema = z
  .object({
    uid,
    kind: kindSchema,
    gender: z.enum(['female', 'male', 'none']),
    subject: z.boolean(),
    profile: traceProfileSchema.nullable(),
    bornS: timeS,
    /** Time the person left the scene, or null if present at the end of the run. */
    leftS: timeS.nullable(),
  })
  .strict();

/** Names of the sampled columns of a subject's track, in file order. */
export const TRACK_COLUMNS = ['t', 'x', 'y', 'bodyYaw', 'torsoYaw', 'headYaw', 'headPitch', 'eyeYaw', 'eyePitch', 'lid'] as const;
export type TrackColumn = (typeof TRACK_COLUMNS)[number];

const column = z.array(finite);

/** Sampled track of one subject as column arrays of equal length (t seconds, x/y metres, angles radians, lid 0..1). */
export const traceTrackSchema = z
  .object({
    agent: uid,
    t: column,
    x: column,
    y: column,
    bodyYaw: column,
    torsoYaw: column,
    headYaw: column,
    headPitch: column,
    eyeYaw: column,
    eyePitch: column,
    lid: column,
  })
  .strict()
  .superRefine((tr, ctx) => {
    const n = tr.t.length;
    for (const c of TRACK_COLUMNS) {
      if (tr[c].length !== n) ctx.addIssue({ code: 'custom', path: [c], message: `column ${c} has ${tr[c].length} samples, t has ${n}; expected equal lengths` });
    }
    for (let i = 1; i < n; i++) {
      if (!(tr.t[i]! > tr.t[i - 1]!)) {
        ctx.addIssue({ code: 'custom', path: ['t', i], message: `time ${tr.t[i]} s does not increase after ${tr.t[i - 1]} s; expected increasing sample times` });
        break;
      }
    }
  });

export const traceSchema = z
  .object({
    format: z.literal(TRACE_FORMAT),
    version: z.literal(TRACE_VERSION),
    seed: z.number().int().min(0).max(4294967295),
    scene: z.string().min(1).max(64),
    situation: z.enum(['waiting', 'walking']),
    /** Simulated seconds covered by the trace. */
    durationS: timeS,
    stepHz: z.number().int().min(1).max(1000),
    config: simConfigSchema,
    people: z.array(tracePersonSchema),
    gazes: z.array(traceGazeSchema),
    blinks: z.array(traceBlinkSchema),
    exposures: z.array(traceExposureSchema),
    presence: z.array(tracePresenceSchema).optional(),
    tracks: z.object({ sampleHz: z.number().min(0).max(1000), subjects: z.array(traceTrackSchema) }).strict(),
  })
  .strict()
  .describe('Trace of one idle-gaze simulation run (format idle-gaze-trace, version 1)');

export type Trace = z.infer<typeof traceSchema>;
export type TracePerson = z.infer<typeof tracePersonSchema>;
export type TraceProfile = z.infer<typeof traceProfileSchema>;
export type TraceGaze = z.infer<typeof traceGazeSchema>;
export type TraceBlink = z.infer<typeof traceBlinkSchema>;
export type TraceExposure = z.infer<typeof traceExposureSchema>;
export type TracePresence = z.infer<typeof tracePresenceSchema>;
export type TraceTrack = z.infer<typeof traceTrackSchema>;

// Compile-time checks: the trace's gaze and blink records are exactly the simulation's events.
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
const _gazeMatches: Same<TraceGaze, GazeEvent> = true;
const _blinkMatches: Same<TraceBlink, BlinkEvent> = true;
void _gazeMatches;
void _blinkMatches;
