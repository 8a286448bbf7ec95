import binsJson from '../../data/annotation/export-bins.json';
import { datan2, DEG, wrapAngle } from '../sim/math/det-math';
import { table1KeyOf } from '../report/table1-report';
import { table2RowOf } from '../report/table2-mapping';
import type { Trace, TraceGaze, TraceTrack } from '../trace/trace-format';
import { cellValue, LINGUISTIC_TYPES, parseCellValue, ROW_VALUE, SCHEME_PROPERTY, TIER_TYPE, tierId, vocabularies, type Situation, type TierType } from './annotation-scheme';
import type { EafAnnotation, EafDocument, EafMedia, EafTier, EafTimeSlot } from './eaf-document';

/** How realised angles are binned into the scheme's categories (data/annotation/export-bins.json). */
export interface ExportBins {
  eyes: { centerYawDeg: number; centerPitchDeg: number };
  head: { centerYawDeg: number; centerPitchDeg: number };
  torso: { forwardDeg: number };
  movement: { head: { minSpeedDegS: number }; torso: { minSpeedDegS: number } };
  direction: { sideDeg: number; downDeg: number };
}
export const EXPORT_BINS: ExportBins = binsJson;

export interface TraceToEafOptions {
  /** The observing camera's ground position (metres; the scene's `camera`): torso tiers are coded relative to the line to it. */
  camera?: { x: number; y: number } | null;
  /** A linked media file (a recording of the same run). */
  media?: EafMedia | null;
  bins?: ExportBins;
}

/** What an export wrote, for the command line's summary. */
export interface EafExport {
  doc: EafDocument;
  subjects: number;
  annotations: number;
  /** Gazes shorter than half a millisecond (no annotation: EAF times are whole milliseconds). */
  droppedZeroLength: number;
  /** Parts of the scheme not written, and why. */
  notes: string[];
}

const ms = (s: number) => Math.round(s * 1000);

/** One annotation to be placed: times in ms, value, and for a symbolic child the child's value. */
interface Span {
  start: number;
  end: number;
  value: string;
  child?: string;
}

/** The value of a waiting subject's gaze at no target, from its realised direction (yaw left positive, pitch up positive, degrees). */
export function directionValue(yawDeg: number, pitchDeg: number, bins: ExportBins['direction']): string {
  const down = pitchDeg < -bins.downDeg;
  const side = yawDeg > bins.sideDeg ? 'left' : yawDeg < -bins.sideDeg ? 'right' : null;
  if (down) return side === null ? 'ground' : `down-${side}`;
  return side ?? 'ahead';
}

/** The nine-way category `<up|center|down>-<left|center|right>` of a yaw and pitch (radians). */
export function nineWay(yaw: number, pitch: number, c: { centerYawDeg: number; centerPitchDeg: number }): string {
  const y = yaw / DEG;
  const p = pitch / DEG;
  const v = p > c.centerPitchDeg ? 'up' : p < -c.centerPitchDeg ? 'down' : 'center';
  const h = y > c.centerYawDeg ? 'left' : y < -c.centerYawDeg ? 'right' : 'center';
  return `${v}-${h}`;
}

/** Torso facing relative to the line from the subject to the camera: forward within forwardDeg, else left (counter-clockwise) or right. */
export function torsoValue(x: number, y: number, torsoWorldYaw: number, camera: { x: number; y: number }, forwardDeg: number): string {
  const d = wrapAngle(torsoWorldYaw - datan2(camera.y - y, camera.x - x)) / DEG;
  return Math.abs(d) <= forwardDeg ? 'forward' : d > 0 ? 'left' : 'right';
}

/** Index of the last sample at or before t (binary search), or 0. */
function sampleAt(t: readonly number[], time: number): number {
  let lo = 0;
  let hi = t.length - 1;
  if (hi < 0 || t[0]! > time) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid]! <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** Runs of equal category over a track's samples, as spans clipped to [from, to] ms. */
function categoryRuns(tr: TraceTrack, cat: (i: number) => string, from: number, to: number): Span[] {
  const out: Span[] = [];
  const n = tr.t.length;
  let i = 0;
  while (i < n) {
    const v = cat(i);
    let j = i + 1;
    while (j < n && cat(j) === v) j++;
    const start = Math.max(from, ms(tr.t[i]!));
    const end = Math.min(to, j < n ? ms(tr.t[j]!) : to);
    if (end > start) out.push({ start, end, value: v });
    i = j;
  }
  return out;
}

/**
 * Movement intervals of one joint over a track: maximal runs of sample intervals whose angular
 * speed (degrees per second, yaw and pitch together) is at least `minSpeed`, each with the speed
 * class of its fastest interval against the part's peak speed: below the midpoint between the
 * slow and neutral multipliers of the realisation, slow; below that between neutral and fast,
 * neutral; else fast. At the trace's sample rate a movement's peak is averaged over a sample.
 */
function movementRuns(tr: TraceTrack, yaw: readonly number[], pitch: readonly number[] | null, minSpeed: number, peakDegS: number, cls: { slow: number; neutral: number; fast: number }, from: number, to: number): Span[] {
  const m = [cls.slow, cls.neutral, cls.fast].sort((a, b) => a - b);
  const t1 = ((m[0]! + m[1]!) / 2) * peakDegS;
  const t2 = ((m[1]! + m[2]!) / 2) * peakDegS;
  const out: Span[] = [];
  let runStart = -1;
  let peak = 0;
  const close = (endIdx: number) => {
    const start = Math.max(from, ms(tr.t[runStart]!));
    const end = Math.min(to, ms(tr.t[endIdx]!));
    if (end > start) out.push({ start, end, value: peak < t1 ? 'slow' : peak < t2 ? 'neutral' : 'fast' });
    runStart = -1;
    peak = 0;
  };
  for (let i = 1; i < tr.t.length; i++) {
    const dt = tr.t[i]! - tr.t[i - 1]!;
    const dy = wrapAngle(yaw[i]! - yaw[i - 1]!) / DEG;
    const dp = pitch ? (pitch[i]! - pitch[i - 1]!) / DEG : 0;
    const speed = dt > 0 ? Math.sqrt(dy * dy + dp * dp) / dt : 0;
    if (speed >= minSpeed) {
      if (runStart < 0) runStart = i - 1;
      if (speed > peak) peak = speed;
    } else if (runStart >= 0) close(i - 1);
  }
  if (runStart >= 0) close(tr.t.length - 1);
  return out;
}

/** Spreads possibly overlapping spans over as few tiers as needed (first tier whose last span has ended). */
function spreadOverTiers(spans: Span[]): Span[][] {
  const tiers: Span[][] = [];
  for (const s of [...spans].sort((a, b) => a.start - b.start || a.end - b.end)) {
    const t = tiers.find((x) => x[x.length - 1]!.end <= s.start);
    if (t) t.push(s);
    else tiers.push([s]);
  }
  return tiers;
}

/**
 * The identity of a gaze's target for the gaze-target-id tier: the entity (`person-17`), the
 * fallback direction the model chose (`ground`, `left`, ...: ahead, left and right are all Table
 * 2's Unknown, but a change between them is a gaze shift), or for a random gaze its own direction.
 */
function targetIdOf(g: TraceGaze): string {
  if (g.direction === 'entity' && g.targetId !== null) return `${g.targetKind ?? 'entity'}-${g.targetId}`;
  return g.direction === 'random' ? `random-${g.id}` : g.direction;
}

/** The gaze-target value of a gaze (null: no annotation, a `none` gaze). */
function gazeValue(g: TraceGaze, situation: Situation, track: TraceTrack | undefined, bins: ExportBins): string | null {
  if (g.direction === 'none') return null;
  if (situation === 'walking') {
    const row = table2RowOf(g);
    return row === null ? null : ROW_VALUE[row];
  }
  const key = table1KeyOf(g);
  if (key !== null) {
    const [zone, type] = key.split('.') as [Parameters<typeof cellValue>[0], Parameters<typeof cellValue>[1]];
    return cellValue(zone, type);
  }
  if (g.direction === 'ground' || g.direction === 'ahead' || g.direction === 'left' || g.direction === 'right') return g.direction;
  // Other directions (the other side of the street, the random baseline): the realised direction in mid-gaze.
  if (!track || track.t.length === 0) return 'ahead';
  const i = sampleAt(track.t, (g.start + g.end) / 2);
  const yaw = wrapAngle(track.torsoYaw[i]! + track.headYaw[i]! + track.eyeYaw[i]!) / DEG;
  const pitch = (track.headPitch[i]! + track.eyePitch[i]!) / DEG;
  return directionValue(yaw, pitch, bins.direction);
}

/**
 * A trace as an ELAN document of the annotation scheme (docs/annotation-scheme.md): for every
 * subject, an observation tier (the time it was in the run), its gazes (gaze-target, with the
 * target's identity on a gaze-target-id tier), for waiting subjects the potential targets present
 * (the trace's presence intervals, as many tiers as overlap), and from its sampled track the
 * realised eye, head and torso angles binned into the paper's categories, the movements of head
 * and torso with their speed, and the eyelid closures (blinks). Times in milliseconds from the
 * start of the run. Deterministic: the same trace gives the same document.
 */
export function traceToEaf(trace: Trace, options: TraceToEafOptions = {}): EafExport {
  const bins = options.bins ?? EXPORT_BINS;
  const situation = trace.situation;
  const notes: string[] = [];
  const slots: { ms: number; id: string }[] = [];
  const slot = (t: number) => {
    const s = { ms: t, id: '' };
    slots.push(s);
    return s;
  };
  let nextAnnotation = 1;
  const annId = () => `a${nextAnnotation++}`;
  const vocab = vocabularies(situation);
  const cveId = (cv: string, value: string) => `cve_${cv}_${value}`;
  const cvOf = new Map<TierType, string | null>(LINGUISTIC_TYPES.map((l) => [l.id, l.cv]));
  type PendingAnnotation = { kind: 'alignable'; id: string; s1: { ms: number; id: string }; s2: { ms: number; id: string }; value: string; cveRef: string | null };
  const pendingTiers: { id: string; type: TierType; participant: string; parent: string | null; annotations: (PendingAnnotation | EafAnnotation)[] }[] = [];
  const addTier = (type: TierType, participant: string, spans: Span[], n = 1) => {
    const cv = cvOf.get(type) ?? null;
    const id = tierId(type, participant, n);
    const anns: PendingAnnotation[] = spans.map((s) => ({ kind: 'alignable', id: annId(), s1: slot(s.start), s2: slot(s.end), value: s.value, cveRef: cv === null ? null : cveId(cv, s.value) }));
    pendingTiers.push({ id, type, participant, parent: null, annotations: anns });
    return { id, anns };
  };

  const tracks = new Map<number, TraceTrack>(trace.tracks.subjects.map((t) => [t.agent, t]));
  let traceStart = Infinity;
  for (const t of trace.tracks.subjects) if (t.t.length > 0) traceStart = Math.min(traceStart, t.t[0]!);
  if (!Number.isFinite(traceStart)) traceStart = 0;
  const gazesBy = new Map<number, TraceGaze[]>();
  for (const g of trace.gazes) {
    let l = gazesBy.get(g.agent);
    if (!l) gazesBy.set(g.agent, (l = []));
    l.push(g);
  }
  const presenceBy = new Map<number, Span[]>();
  for (const x of trace.presence ?? []) {
    const m = /^(intimate|personal|social|public|extra)\.(object|person)$/.exec(x.type);
    if (!m) continue;
    let l = presenceBy.get(x.agent);
    if (!l) presenceBy.set(x.agent, (l = []));
    l.push({ start: ms(x.start), end: ms(x.end), value: cellValue(m[1] as 'social', m[2] as 'person') });
  }
  const blinksBy = new Map<number, Span[]>();
  for (const b of trace.blinks) {
    let l = blinksBy.get(b.agent);
    if (!l) blinksBy.set(b.agent, (l = []));
    l.push({ start: ms(b.start), end: ms(b.end), value: 'closed' });
  }
  const camera = options.camera ?? null;
  const cls = trace.config.realisation.speedClass;
  let dropped = 0;
  let subjects = 0;
  if (situation === 'waiting' && trace.presence === undefined) notes.push('no potential-target tiers: the trace has no presence intervals (recorded by an older version)');
  if (trace.tracks.subjects.length === 0) notes.push('no eyes, head, torso or movement tiers: the trace has no tracks (config.trace.tracks off)');
  if (camera === null) notes.push('no torso tiers: the scene has no camera position');
  notes.push('no eyes-movement tiers: a saccade (20-60 ms) is shorter than the trace\'s sample interval');

  for (const p of trace.people) {
    if (!p.subject) continue;
    const participant = String(p.uid);
    const from = ms(Math.max(p.bornS, traceStart));
    const to = ms(p.leftS ?? trace.durationS);
    if (!(to > from)) continue;
    subjects++;
    addTier(TIER_TYPE.observation, participant, [{ start: from, end: to, value: 'observed' }]);
    const track = tracks.get(p.uid);
    const gazes = [...(gazesBy.get(p.uid) ?? [])].sort((x, y) => x.start - y.start || x.id - y.id);
    const spans: Span[] = [];
    for (const g of gazes) {
      const value = gazeValue(g, situation, track, bins);
      if (value === null) continue;
      const start = Math.max(from, ms(g.start));
      const end = Math.min(to, ms(g.end));
      if (!(end > start)) {
        dropped++;
        continue;
      }
      spans.push({ start, end, value, child: targetIdOf(g) });
    }
    const gazeTier = addTier(TIER_TYPE.gazeTarget, participant, spans);
    pendingTiers.push({
      id: tierId(TIER_TYPE.gazeTargetId, participant),
      type: TIER_TYPE.gazeTargetId,
      participant,
      parent: gazeTier.id,
      annotations: gazeTier.anns.map((a, i) => ({ kind: 'ref', id: annId(), ref: a.id, previous: null, value: spans[i]!.child!, cveRef: null })),
    });
    if (situation === 'waiting') {
      // A gaze still open when the trace was taken (a live export) has no presence interval yet (it
      // is emitted when the gaze ends); a look at a target was picked, so its target was present for it.
      const open = gazes.filter((g) => g.endCause === null && g.direction === 'entity');
      const openSpans = spans.filter((x) => open.some((g) => Math.max(from, ms(g.start)) === x.start && parseCellValue(x.value)));
      const present = [...(presenceBy.get(p.uid) ?? []), ...openSpans.map((x) => ({ start: x.start, end: x.end, value: x.value }))]
        .map((s) => ({ ...s, start: Math.max(from, s.start), end: Math.min(to, s.end) }))
        .filter((s) => s.end > s.start);
      const spread = spreadOverTiers(present);
      if (spread.length === 0) addTier(TIER_TYPE.potentialTarget, participant, []);
      spread.forEach((tier, k) => addTier(TIER_TYPE.potentialTarget, participant, tier, k + 1));
    }
    if (track && track.t.length > 0) {
      addTier(TIER_TYPE.eyes, participant, categoryRuns(track, (i) => nineWay(track.eyeYaw[i]!, track.eyePitch[i]!, bins.eyes), from, to));
      addTier(TIER_TYPE.head, participant, categoryRuns(track, (i) => nineWay(track.headYaw[i]!, track.headPitch[i]!, bins.head), from, to));
      if (camera) addTier(TIER_TYPE.torso, participant, categoryRuns(track, (i) => torsoValue(track.x[i]!, track.y[i]!, track.bodyYaw[i]! + track.torsoYaw[i]!, camera, bins.torso.forwardDeg), from, to));
    }
    const lids = (blinksBy.get(p.uid) ?? []).map((s) => ({ ...s, start: Math.max(from, s.start), end: Math.min(to, s.end) })).filter((s) => s.end > s.start).sort((x, y) => x.start - y.start);
    // Merge blinks that touch or overlap once rounded to milliseconds (one tier holds no overlaps).
    const merged: Span[] = [];
    for (const s of lids) {
      const last = merged[merged.length - 1];
      if (last && s.start <= last.end) last.end = Math.max(last.end, s.end);
      else merged.push({ ...s });
    }
    addTier(TIER_TYPE.eyelids, participant, merged);
    if (track && track.t.length > 1) {
      const r = trace.config.realisation;
      addTier(TIER_TYPE.headMovement, participant, movementRuns(track, track.headYaw, track.headPitch, bins.movement.head.minSpeedDegS, r.head.peakSpeedDegS, cls, from, to));
      addTier(TIER_TYPE.torsoMovement, participant, movementRuns(track, track.torsoYaw, null, bins.movement.torso.minSpeedDegS, r.torso.peakSpeedDegS, cls, from, to));
    }
  }

  // Time slots in time order (ties in the order they were made), numbered in that order.
  const order = slots.map((s, i) => ({ s, i })).sort((x, y) => x.s.ms - y.s.ms || x.i - y.i);
  order.forEach(({ s }, k) => (s.id = `ts${k + 1}`));
  const timeSlots: EafTimeSlot[] = order.map(({ s }) => ({ id: s.id, ms: s.ms }));
  const tiers: EafTier[] = pendingTiers.map((t) => ({
    id: t.id,
    linguisticType: t.type,
    participant: t.participant,
    annotator: null,
    parent: t.parent,
    annotations: t.annotations.map((a): EafAnnotation => ('s1' in a ? { kind: 'alignable', id: a.id, slot1: a.s1.id, slot2: a.s2.id, value: a.value, cveRef: a.cveRef } : a)),
  }));
  const properties: [string, string][] = [
    ['lastUsedAnnotationId', String(nextAnnotation - 1)],
    [SCHEME_PROPERTY.situation, situation],
    [SCHEME_PROPERTY.scene, trace.scene],
    [SCHEME_PROPERTY.seed, String(trace.seed)],
  ];
  if (camera) properties.push([SCHEME_PROPERTY.camera, `${camera.x} ${camera.y}`]);
  const doc: EafDocument = {
    format: '3.0',
    author: 'Idle Gaze Sandbox',
    // A simulated run has no wall-clock date; a fixed one keeps the export deterministic.
    date: '1970-01-01T00:00:00Z',
    media: options.media ? [options.media] : [],
    properties,
    timeSlots,
    tiers,
    linguisticTypes: LINGUISTIC_TYPES.filter((l) => l.situations.includes(situation)).map((l) => ({
      id: l.id,
      timeAlignable: !l.symbolicAssociation,
      constraints: l.symbolicAssociation ? 'Symbolic_Association' : null,
      graphicReferences: false,
      vocabulary: l.cv,
    })),
    vocabularies: vocab.map((v) => ({ id: v.id, description: v.description, entries: v.entries.map((e) => ({ id: cveId(v.id, e.value), value: e.value, description: e.description })) })),
  };
  return { doc, subjects, annotations: nextAnnotation - 1, droppedZeroLength: dropped, notes };
}
