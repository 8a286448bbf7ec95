import { ZONE_NAMES } from '../sim/config/config-schema';
import { allowedValues, parseCellValue, rowOfValue, SCHEME_PROPERTY, TIER_TYPE, TIER_TYPES, WAITING_DIRECTIONS, type Situation, type TierType } from '../eaf/annotation-scheme';
import type { EafDocument, EafTier } from '../eaf/eaf-document';
import {
  OBSERVED_FORMAT, OBSERVED_VERSION, TABLE2_ALL_ROWS, TABLE2_ROWS, parseObservedTables,
  type ObservedSubject, type ObservedTable1Cell, type ObservedTable2Row, type ObservedTables, type Table2AnyRow,
} from './observed-tables';

/**
 * Observed tables from ELAN files of the annotation scheme (docs/annotation-scheme.md): Table 1
 * (waiting) or Table 2 (walking), gaze shifts per subject-second, blinks per minute and Study 1's
 * per-subject figures, computed exactly as the report computes them from a trace. A file that
 * breaks the scheme is refused with the file, the tier, the time and the value at fault.
 */

/** A file that does not follow the scheme: the message names the file, the tier, the time and the value. */
export class ObservationError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ObservationError';
  }
}

/** One EAF file to read: a name for messages (its file name) and the document. */
export interface EafSource {
  name: string;
  doc: EafDocument;
}

export interface ObserveOptions {
  /** The situation when the files do not say (their idle-gaze:situation property) and their values do not tell. */
  situation?: Situation;
  /** Name of the observation set (default: from the first file's name). */
  name?: string;
}

/** The observed tables and what was read around them. */
export interface EafObservation {
  observed: ObservedTables;
  /** Tiers of other linguistic types, skipped: `file: tier (type)`. */
  ignoredTiers: string[];
  /** The full gaze durations (seconds) per Table 1 cell value or Table 2 row (for min-max checks); empty for an observed-tables file. */
  durations: Record<string, number[]>;
}

interface Ann {
  start: number;
  end: number;
  value: string;
  id: string;
}

interface SubjectRecord {
  id: string;
  observation: Ann[];
  gazes: Ann[];
  /** Target identities by gaze annotation id (a gaze-target-id tier), when annotated. */
  targetIds: Map<string, string> | null;
  potential: Ann[];
  hasPotential: boolean;
  blinks: Ann[] | null;
}

const sec = (ms: number) => (ms / 1000).toFixed(3);
const span = (a: { start: number; end: number }) => `${sec(a.start)}-${sec(a.end)} s`;

/** The situation a document states or its values imply, or null. */
function situationOf(src: EafSource, forced: Situation | undefined): Situation {
  const where = src.name;
  const prop = src.doc.properties.find(([k]) => k === SCHEME_PROPERTY.situation)?.[1].trim();
  if (prop !== undefined && prop !== 'waiting' && prop !== 'walking') throw new ObservationError(`${where}: property ${SCHEME_PROPERTY.situation} is "${prop}"; expected waiting or walking`);
  if (forced && prop && prop !== forced) throw new ObservationError(`${where}: property ${SCHEME_PROPERTY.situation} says ${prop}, but --situation ${forced} was given`);
  if (forced) return forced;
  if (prop) return prop;
  let waiting = false;
  let walking = false;
  for (const t of src.doc.tiers) {
    if (t.linguisticType === TIER_TYPE.potentialTarget && t.annotations.length > 0) waiting = true;
    if (t.linguisticType !== TIER_TYPE.gazeTarget) continue;
    for (const a of t.annotations) {
      if (parseCellValue(a.value) || ((WAITING_DIRECTIONS as readonly string[]).includes(a.value) && a.value !== 'ground')) waiting = true;
      if (rowOfValue(a.value) !== null && a.value !== 'ground') walking = true;
    }
  }
  if (waiting !== walking) return waiting ? 'waiting' : 'walking';
  throw new ObservationError(`${where}: cannot tell whether the subjects were waiting or walking (${waiting ? 'values of both' : 'no value of either'}); add the header property ${SCHEME_PROPERTY.situation} or pass --situation waiting|walking`);
}

/** Reads one document's subjects, checking every rule of the scheme. */
function readSubjects(src: EafSource, situation: Situation, ignored: string[]): SubjectRecord[] {
  const where = src.name;
  const time = new Map(src.doc.timeSlots.map((s) => [s.id, s.ms]));
  const byParticipant = new Map<string, EafTier[]>();
  const scheme = new Set<string>(TIER_TYPES);
  for (const t of src.doc.tiers) {
    if (!scheme.has(t.linguisticType)) {
      ignored.push(`${where}: ${t.id} (${t.linguisticType})`);
      continue;
    }
    const p = t.participant?.trim() ?? '';
    if (p === '') throw new ObservationError(`${where}: tier "${t.id}" (${t.linguisticType}) has no PARTICIPANT; expected the subject's id`);
    let l = byParticipant.get(p);
    if (!l) byParticipant.set(p, (l = []));
    l.push(t);
  }
  const out: SubjectRecord[] = [];
  for (const participant of [...byParticipant.keys()].sort(naturalOrder)) {
    const tiers = byParticipant.get(participant)!;
    const ofType = (type: TierType) => tiers.filter((t) => t.linguisticType === type);
    const aligned = (t: EafTier): Ann[] => {
      const anns: Ann[] = [];
      for (const a of t.annotations) {
        if (a.kind !== 'alignable') throw new ObservationError(`${where}: tier "${t.id}" (${t.linguisticType}), annotation ${a.id} "${a.value}" refers to another annotation; expected time-aligned annotations on ${t.linguisticType} tiers`);
        const s = time.get(a.slot1) ?? null;
        const e = time.get(a.slot2) ?? null;
        if (s === null || e === null) throw new ObservationError(`${where}: tier "${t.id}", annotation ${a.id} "${a.value}": time slot ${s === null ? a.slot1 : a.slot2} has no time; expected time-aligned annotations`);
        if (!(e > s)) throw new ObservationError(`${where}: tier "${t.id}", ${span({ start: s, end: e })}, value "${a.value}": ends ${e === s ? 'where it starts' : 'before it starts'}; expected an interval`);
        anns.push({ start: s, end: e, value: a.value.trim(), id: a.id });
      }
      anns.sort((x, y) => x.start - y.start || x.end - y.end);
      const allowed = allowedValues(t.linguisticType as TierType, situation);
      if (allowed && allowed.size === 0 && anns.length > 0) throw new ObservationError(`${where}: tier "${t.id}", ${span(anns[0]!)}, value "${anns[0]!.value}": ${t.linguisticType} tiers are not part of the scheme for ${situation} subjects`);
      for (let i = 0; i < anns.length; i++) {
        const x = anns[i]!;
        if (allowed && !allowed.has(x.value)) throw new ObservationError(`${where}: tier "${t.id}", ${span(x)}, value "${x.value}": not a value of the ${t.linguisticType} vocabulary for ${situation} subjects; expected one of ${[...allowed].join(', ')}`);
        const prev = anns[i - 1];
        if (prev && x.start < prev.end) throw new ObservationError(`${where}: tier "${t.id}", ${span(x)}, value "${x.value}": overlaps the annotation at ${span(prev)} ("${prev.value}"); expected annotations of one tier not to overlap (put overlapping ones on another tier)`);
      }
      return anns;
    };
    const single = (type: TierType): EafTier | null => {
      const ts = ofType(type);
      if (ts.length > 1) throw new ObservationError(`${where}: participant ${participant} has ${ts.length} ${type} tiers (${ts.map((t) => t.id).join(', ')}); expected one`);
      return ts[0] ?? null;
    };
    const obsTiers = ofType(TIER_TYPE.observation);
    const gazeTier = single(TIER_TYPE.gazeTarget);
    if (obsTiers.length === 0) throw new ObservationError(`${where}: participant ${participant} has no observation tier; expected one annotation spanning the time the subject was observed`);
    if (!gazeTier) throw new ObservationError(`${where}: participant ${participant} has no gaze-target tier; expected one (or remove the participant's tiers)`);
    const observation = obsTiers.flatMap(aligned).sort((x, y) => x.start - y.start);
    for (let i = 1; i < observation.length; i++) {
      if (observation[i]!.start < observation[i - 1]!.end) throw new ObservationError(`${where}: participant ${participant}: observation ${span(observation[i]!)} overlaps observation ${span(observation[i - 1]!)}; expected separate intervals`);
    }
    const inside = (a: Ann) => observation.some((o) => o.start <= a.start && a.end <= o.end);
    const checked = new Map<EafTier, Ann[]>();
    for (const t of tiers) {
      if (t.linguisticType === TIER_TYPE.observation || t.linguisticType === TIER_TYPE.gazeTargetId) continue;
      const anns = aligned(t);
      for (const a of anns) {
        if (!inside(a)) throw new ObservationError(`${where}: tier "${t.id}", ${span(a)}, value "${a.value}": outside the subject's observation (${observation.map(span).join(', ')}); expected every annotation within it`);
      }
      checked.set(t, anns);
    }
    const gazes = checked.get(gazeTier)!;
    // Target identities: a gaze-target-id tier whose parent is the gaze-target tier (symbolic
    // association, as ELAN makes it), or a time-aligned one whose annotations coincide with the gazes.
    let targetIds: Map<string, string> | null = null;
    const idTier = single(TIER_TYPE.gazeTargetId);
    if (idTier) {
      targetIds = new Map();
      const byTime = new Map(gazes.map((g) => [`${g.start}:${g.end}`, g.id]));
      const gazeIds = new Set(gazes.map((g) => g.id));
      for (const a of idTier.annotations) {
        if (a.kind === 'ref') {
          if (!gazeIds.has(a.ref)) throw new ObservationError(`${where}: tier "${idTier.id}", annotation ${a.id} "${a.value}" refers to ${a.ref}, which is not a gaze of ${gazeTier.id}; expected the gaze-target tier as its parent`);
          targetIds.set(a.ref, a.value.trim());
        } else {
          const s = time.get(a.slot1) ?? null;
          const e = time.get(a.slot2) ?? null;
          const g = s === null || e === null ? undefined : byTime.get(`${s}:${e}`);
          if (g === undefined) throw new ObservationError(`${where}: tier "${idTier.id}", ${s === null || e === null ? `annotation ${a.id}` : span({ start: s, end: e })}, value "${a.value}": no gaze of ${gazeTier.id} has these times; expected one target id per gaze`);
          targetIds.set(g, a.value.trim());
        }
      }
    }
    const potentialTiers = ofType(TIER_TYPE.potentialTarget);
    const potential = potentialTiers.flatMap((t) => checked.get(t)!);
    if (situation === 'waiting' && potentialTiers.length > 0) {
      // A gaze at a target of a cell while no target of that cell is present contradicts the scheme.
      for (const g of gazes) {
        if (!parseCellValue(g.value)) continue;
        const cover = merge(potential.filter((x) => x.value === g.value));
        if (!cover.some((c) => c.start <= g.start && g.end <= c.end)) {
          throw new ObservationError(`${where}: tier "${gazeTier.id}", ${span(g)}, value "${g.value}": no potential target "${g.value}" is annotated as present for all of this gaze; expected the gaze within a potential-target annotation of the same value`);
        }
      }
    }
    const lidTier = single(TIER_TYPE.eyelids);
    out.push({ id: participant, observation, gazes, targetIds, potential, hasPotential: potentialTiers.length > 0, blinks: lidTier ? checked.get(lidTier)! : null });
  }
  return out;
}

/** Merged (union) intervals of annotations. */
function merge(anns: Ann[]): { start: number; end: number }[] {
  const out: { start: number; end: number }[] = [];
  for (const a of [...anns].sort((x, y) => x.start - y.start)) {
    const last = out[out.length - 1];
    if (last && a.start <= last.end) last.end = Math.max(last.end, a.end);
    else out.push({ start: a.start, end: a.end });
  }
  return out;
}

/** Participant ids in natural order (2 before 10). */
function naturalOrder(a: string, b: string): number {
  return a.localeCompare(b, 'en', { numeric: true });
}

/** Whether a gaze ends where its subject's observation interval ends (cut by the end of observation, like the report's censored gazes). */
function censored(g: Ann, observation: Ann[]): boolean {
  return observation.some((o) => o.start <= g.start && g.end === o.end);
}

/**
 * The gaze shifts of one subject: gazes that do not continue the one before (the same value and
 * target, starting where it ended), gazes at the camera left out (as the paper's counts), and a
 * gaze already under way when observation began not counted (its shift was not seen).
 */
export function countShifts(gazes: readonly Ann[], observation: readonly Ann[], targetIds: Map<string, string> | null): number {
  let n = 0;
  let prev: Ann | null = null;
  for (const g of gazes) {
    const sameTarget = prev !== null && prev.end === g.start && prev.value === g.value && (targetIds === null || targetIds.get(prev.id) === targetIds.get(g.id));
    const atStart = observation.some((o) => o.start === g.start);
    if (!sameTarget && !atStart && g.value !== 'camera') n++;
    prev = g;
  }
  return n;
}

function mean(xs: number[]): number | null {
  if (xs.length === 0) return null;
  let s = 0;
  for (const x of xs) s += x;
  return s / xs.length;
}

/** A name for an observation set from a file name: its stem, letters, digits, - and _ only. */
export function observationName(fileName: string): string {
  const base = fileName.replace(/\\/g, '/').split('/').pop() ?? fileName;
  const stem = base.replace(/\.[^.]*$/, '').replace(/[^A-Za-z0-9_-]+/g, '-').replace(/^-+|-+$/g, '');
  return (stem || 'observations').slice(0, 64);
}

/**
 * Reads the observed tables of one or more EAF files (of one situation), checking the scheme.
 * Throws ObservationError naming the file, tier, time and value that break it.
 */
export function observationsFromEaf(sources: readonly EafSource[], options: ObserveOptions = {}): EafObservation {
  if (sources.length === 0) throw new ObservationError('no EAF file to read');
  const situations = sources.map((s) => situationOf(s, options.situation));
  const situation = situations[0]!;
  sources.forEach((s, i) => {
    if (situations[i] !== situation) throw new ObservationError(`${s.name}: its subjects were ${situations[i]}, those of ${sources[0]!.name} ${situation}; expected files of one situation`);
  });
  const ignored: string[] = [];
  const subjects: SubjectRecord[] = [];
  for (const s of sources) {
    for (const r of readSubjects(s, situation, ignored)) subjects.push(sources.length > 1 ? { ...r, id: `${s.name}#${r.id}` } : r);
  }
  if (situation === 'waiting') {
    // Time present is summed over subjects: it must be annotated for all of them or for none.
    const withP = subjects.filter((r) => r.hasPotential);
    const without = subjects.find((r) => !r.hasPotential);
    if (withP.length > 0 && without) throw new ObservationError(`participant ${without.id} has no potential-target tier while ${withP[0]!.id} has; expected potential targets annotated for every subject or for none`);
  }
  let observedMs = 0;
  let shifts = 0;
  let blinks = 0;
  let blinkMs = 0;
  const looked = new Map<string, number>();
  const gazeCount = new Map<string, number>();
  const full = new Map<string, number[]>();
  const present = new Map<string, number>();
  const study1: ObservedSubject[] = [];
  for (const r of subjects) {
    const obsMs = r.observation.reduce((a, o) => a + o.end - o.start, 0);
    observedMs += obsMs;
    shifts += countShifts(r.gazes, r.observation, r.targetIds);
    if (r.blinks) {
      blinks += r.blinks.length;
      blinkMs += obsMs;
    }
    for (const g of r.gazes) {
      const key = situation === 'waiting' ? (parseCellValue(g.value) ? g.value : null) : rowOfValue(g.value);
      if (key === null) continue;
      looked.set(key, (looked.get(key) ?? 0) + (g.end - g.start));
      gazeCount.set(key, (gazeCount.get(key) ?? 0) + 1);
      if (!censored(g, r.observation)) {
        let l = full.get(key);
        if (!l) full.set(key, (l = []));
        l.push((g.end - g.start) / 1000);
      }
    }
    for (const x of r.potential) present.set(x.value, (present.get(x.value) ?? 0) + (x.end - x.start));
    if (situation === 'waiting') {
      const targets = r.gazes.filter((g) => parseCellValue(g.value));
      const ids = r.targetIds;
      const distinct = ids && targets.every((g) => ids.has(g.id)) ? new Set(targets.map((g) => ids.get(g.id)!)).size : null;
      study1.push({
        id: r.id,
        observedS: obsMs / 1000,
        gazes: targets.length,
        meanDurationS: mean(targets.filter((g) => !censored(g, r.observation)).map((g) => (g.end - g.start) / 1000)),
        distinctTargets: distinct,
        distinctPerMin: distinct === null || obsMs <= 0 ? null : distinct / (obsMs / 60000),
      });
    }
  }
  const files = sources.map((s) => s.name);
  const notes: string[] = [];
  let table1: ObservedTables['table1'] = null;
  let table2: ObservedTables['table2'] = null;
  if (situation === 'waiting') {
    if (!subjects.some((r) => r.hasPotential)) notes.push('no potential-target tiers: the time present was not annotated, so Table 1 has no shares');
    const cells: ObservedTable1Cell[] = ZONE_NAMES.flatMap((zone) =>
      (['object', 'person'] as const).map((type) => {
        const v = `${zone}-${type}`;
        const lk = (looked.get(v) ?? 0) / 1000;
        const ex = (present.get(v) ?? 0) / 1000;
        const f = full.get(v) ?? [];
        return { zone, type, lookedS: lk, exposureS: ex, share: ex > 0 ? Math.min(1, lk / ex) : null, meanDurationS: mean(f), gazes: gazeCount.get(v) ?? 0, durationsCounted: f.length };
      }),
    );
    table1 = { cells };
  } else {
    let total = 0;
    for (const r of TABLE2_ROWS) total += (looked.get(r) ?? 0) / 1000;
    if (!(total > 0)) throw new ObservationError(`${files.join(', ')}: no gaze-target annotation other than the camera; expected the subjects' gazes`);
    const rows: ObservedTable2Row[] = TABLE2_ALL_ROWS.map((row: Table2AnyRow) => {
      const f = full.get(row) ?? [];
      const t = (looked.get(row) ?? 0) / 1000;
      return {
        row, label: LABEL[row], timeOnTargetS: t, share: row === 'camera' ? null : t / total, printedShare: null,
        meanDurationS: mean(f), minDurationS: f.length ? Math.min(...f) : null, maxDurationS: f.length ? Math.max(...f) : null,
        gazes: gazeCount.get(row) ?? 0, durationsCounted: f.length,
      };
    });
    const noCamera = rows.filter((r) => r.row !== 'camera');
    table2 = {
      rows,
      totalS: total,
      shares: Object.fromEntries(noCamera.map((r) => [r.row, r.share!])) as Record<(typeof TABLE2_ROWS)[number], number>,
      meanDurationS: Object.fromEntries(noCamera.map((r) => [r.row, r.meanDurationS])) as Record<(typeof TABLE2_ROWS)[number], number | null>,
    };
  }
  const observedS = observedMs / 1000;
  const name = options.name ?? observationName(files[0]!);
  const observed = parseObservedTables({
    format: OBSERVED_FORMAT,
    version: OBSERVED_VERSION,
    name,
    label: `Observed: ${files.join(', ')}`.slice(0, 200),
    source: `ELAN annotation (docs/annotation-scheme.md) of ${subjects.length} ${situation} subjects in ${files.length} file${files.length === 1 ? '' : 's'}`,
    situation,
    subjects: subjects.length,
    observedS,
    gazeShifts: shifts,
    gazeShiftsPerSubjectS: observedS > 0 ? shifts / observedS : null,
    blinks: blinkMs > 0 ? blinks : null,
    blinkObservedS: blinkMs > 0 ? blinkMs / 1000 : null,
    blinksPerMinute: blinkMs > 0 ? (blinks * 60000) / blinkMs : null,
    table1,
    table2,
    study1: situation === 'waiting' ? { subjects: study1 } : null,
    files,
    notes,
  });
  return { observed, ignoredTiers: ignored, durations: Object.fromEntries(full) };
}

const LABEL: Record<Table2AnyRow, string> = {
  sameGender: 'Same Gender', oppositeGender: 'Opposite Gender', shops: 'Shops', cars: 'Cars', ground: 'Ground', camera: 'Camera', otherSide: 'Other Side', unknown: 'Unknown',
};
