import { z } from 'zod';
import { ZONE_NAMES, type ZoneName } from '../sim/config/config-schema';

// The page forbids eval by its Content Security Policy; zod must not try to compile validators.
z.config({ jitless: true });

/**
 * The observed-tables format (`idle-gaze-observations`, version 1): the figures of one set of
 * observations of one situation (waiting: Table 1; walking: Table 2), in the layout and with the
 * keys of `npm run report --json`, so that a simulated run can be compared with any set: the
 * paper's (data/paper/study1.json, study2.json), or one read from annotated video by
 * `npm run observe` (ELAN EAF files, docs/annotation-scheme.md). Times are seconds of observation
 * (summed over subjects), shares fractions 0..1, rates per subject-second or per minute. A figure
 * the source does not give is null. The zod schema is the source of
 * data/schema/observations.schema.json.
 */

export const OBSERVED_FORMAT = 'idle-gaze-observations' as const;
export const OBSERVED_VERSION = 1 as const;

/** Table 2's rows in the paper's order, the camera included (it is left out of the shares). */
export const TABLE2_ALL_ROWS = ['sameGender', 'oppositeGender', 'shops', 'cars', 'ground', 'camera', 'otherSide', 'unknown'] as const;
/** The rows the shares are taken over: the camera left out (there is no camera in the simulation), the rest renormalised. */
export const TABLE2_ROWS = ['sameGender', 'oppositeGender', 'shops', 'cars', 'ground', 'otherSide', 'unknown'] as const;
export type Table2AnyRow = (typeof TABLE2_ALL_ROWS)[number];
export type Table2Row = (typeof TABLE2_ROWS)[number];
export type Table1Type = 'object' | 'person';

const seconds = z.number().min(0).max(1e9);
const share = z.number().min(0).max(1);
const count = z.number().int().min(0).max(1e9);

/** One Table 1 cell: a proxemic zone and object/person. */
export const observedTable1CellSchema = z
  .object({
    zone: z.enum(ZONE_NAMES),
    type: z.enum(['object', 'person']),
    /** Seconds the subjects looked at targets of the cell ("time on target"). */
    lookedS: seconds,
    /** Seconds targets of the cell were present around the subjects, summed over targets ("time present"). */
    exposureS: seconds,
    /** Share of the time present that was looked at (as printed, or lookedS / exposureS); null without presence. */
    share: share.nullable(),
    /** Mean duration of the full gazes at the cell's targets (gazes cut by the end of observation left out). */
    meanDurationS: seconds.nullable(),
    /** Gazes at the cell's targets, and those with a full duration; null when the source does not give them. */
    gazes: count.nullable(),
    durationsCounted: count.nullable(),
  })
  .strict();

/** One Table 2 row. */
export const observedTable2RowSchema = z
  .object({
    row: z.enum(TABLE2_ALL_ROWS),
    label: z.string().min(1).max(64),
    /** Seconds of gaze at targets of the row ("time on target"). */
    timeOnTargetS: seconds,
    /** Share of gaze time over the rows without the camera (renormalised); null for the camera row. */
    share: share.nullable(),
    /** The share as the source printed it (the paper's "%", camera included); null when none was printed. */
    printedShare: share.nullable(),
    meanDurationS: seconds.nullable(),
    minDurationS: seconds.nullable(),
    maxDurationS: seconds.nullable(),
    gazes: count.nullable(),
    durationsCounted: count.nullable(),
  })
  .strict();

/** Study 1's figures of one subject (the glance styles of its observations 1-4). */
export const observedSubjectSchema = z
  .object({
    id: z.string().min(1).max(128),
    /** Seconds the subject was observed. */
    observedS: seconds,
    /** Gazes at targets (not at directions), and the mean duration of the full ones. */
    gazes: count,
    meanDurationS: seconds.nullable(),
    /** Distinct targets looked at, when the targets are identified (a gaze-target-id tier); else null. */
    distinctTargets: count.nullable(),
    /** distinctTargets per minute observed, or null. */
    distinctPerMin: z.number().min(0).max(1e6).nullable(),
  })
  .strict();

const relClose = (a: number, b: number, tol: number) => Math.abs(a - b) <= tol * Math.max(1e-12, Math.abs(b));

export const observedTablesSchema = z
  .object({
    format: z.literal(OBSERVED_FORMAT),
    version: z.literal(OBSERVED_VERSION),
    /** Short name (letters, digits, - or _): the preset a calibration to it writes is named after it. */
    name: z.string().min(1).max(64).regex(/^[A-Za-z0-9_-]+$/, 'expected a name of letters, digits, - or _'),
    label: z.string().min(1).max(200),
    source: z.string().min(1).max(2000),
    situation: z.enum(['waiting', 'walking']),
    /** Subjects observed, and their observed seconds summed. */
    subjects: count.nullable(),
    observedS: seconds.nullable(),
    /** Gaze shifts (the gaze moves to another target or direction), and per subject-second observed. */
    gazeShifts: count.nullable(),
    gazeShiftsPerSubjectS: z.number().min(0).max(1000).nullable(),
    /** Eyelid closures on subjects whose eyelids were annotated, their observed seconds, and per minute. */
    blinks: count.nullable(),
    blinkObservedS: seconds.nullable(),
    blinksPerMinute: z.number().min(0).max(10000).nullable(),
    table1: z.object({ cells: z.array(observedTable1CellSchema) }).strict().nullable(),
    table2: z
      .object({
        rows: z.array(observedTable2RowSchema),
        /** Gaze time over the rows without the camera, seconds. */
        totalS: seconds,
        shares: z.record(z.enum(TABLE2_ROWS), share),
        meanDurationS: z.record(z.enum(TABLE2_ROWS), seconds.nullable()),
      })
      .strict()
      .nullable(),
    study1: z.object({ subjects: z.array(observedSubjectSchema) }).strict().nullable(),
    /** Where the figures came from: the files read, or notes on the source. */
    files: z.array(z.string().max(4096)).max(10000),
    notes: z.array(z.string().max(2000)).max(100),
  })
  .strict()
  .superRefine((o, ctx) => {
    if (o.situation === 'waiting' && o.table1 === null) ctx.addIssue({ code: 'custom', path: ['table1'], message: 'null; a waiting observation set needs Table 1 (its cells)' });
    if (o.situation === 'walking' && o.table2 === null) ctx.addIssue({ code: 'custom', path: ['table2'], message: 'null; a walking observation set needs Table 2 (its rows)' });
    if (o.table1) {
      const seen = new Set<string>();
      o.table1.cells.forEach((c, i) => {
        const k = `${c.zone}.${c.type}`;
        if (seen.has(k)) ctx.addIssue({ code: 'custom', path: ['table1', 'cells', i], message: `cell ${k} appears twice; expected each zone and type once` });
        seen.add(k);
        if (c.lookedS > c.exposureS + 1e-6) ctx.addIssue({ code: 'custom', path: ['table1', 'cells', i, 'lookedS'], message: `${c.lookedS} s looked at is more than the ${c.exposureS} s present; expected lookedS <= exposureS` });
        // A share is printed rounded to whole percent: it must agree with lookedS / exposureS to half a point.
        if (c.share !== null && c.exposureS > 0 && Math.abs(c.share - c.lookedS / c.exposureS) > 0.005 + 1e-9) ctx.addIssue({ code: 'custom', path: ['table1', 'cells', i, 'share'], message: `${c.share} does not agree with lookedS / exposureS = ${(c.lookedS / c.exposureS).toFixed(4)}; expected them within 0.005` });
      });
      for (const zone of ZONE_NAMES) for (const type of ['object', 'person'] as const) if (!seen.has(`${zone}.${type}`)) ctx.addIssue({ code: 'custom', path: ['table1', 'cells'], message: `cell ${zone}.${type} is missing; expected all ten zone and type cells` });
    }
    if (o.table2) {
      const t2 = o.table2;
      const rows = new Map<string, number>();
      t2.rows.forEach((r, i) => {
        if (rows.has(r.row)) ctx.addIssue({ code: 'custom', path: ['table2', 'rows', i], message: `row ${r.row} appears twice; expected each row once` });
        rows.set(r.row, i);
        if (r.minDurationS !== null && r.maxDurationS !== null && r.minDurationS > r.maxDurationS) ctx.addIssue({ code: 'custom', path: ['table2', 'rows', i, 'minDurationS'], message: `${r.minDurationS} s is above maxDurationS ${r.maxDurationS} s; expected min <= max` });
      });
      for (const row of TABLE2_ALL_ROWS) if (!rows.has(row)) ctx.addIssue({ code: 'custom', path: ['table2', 'rows'], message: `row ${row} is missing; expected all eight rows (the camera with 0 s when none was annotated)` });
      let total = 0;
      for (const r of t2.rows) if (r.row !== 'camera') total += r.timeOnTargetS;
      if (!relClose(t2.totalS, total, 1e-6) && Math.abs(t2.totalS - total) > 1e-6) ctx.addIssue({ code: 'custom', path: ['table2', 'totalS'], message: `${t2.totalS} s is not the sum of the rows without the camera (${total} s)` });
      t2.rows.forEach((r, i) => {
        if (r.row === 'camera') {
          if (r.share !== null) ctx.addIssue({ code: 'custom', path: ['table2', 'rows', i, 'share'], message: 'the camera row has no share (it is left out); expected null' });
          return;
        }
        const want = total > 0 ? r.timeOnTargetS / total : null;
        if (want !== null && (r.share === null || Math.abs(r.share - want) > 5e-4)) ctx.addIssue({ code: 'custom', path: ['table2', 'rows', i, 'share'], message: `${r.share} is not timeOnTargetS / totalS = ${want.toFixed(4)}; expected them within 0.0005` });
        const key = r.row as Table2Row;
        if (t2.shares[key] !== undefined && r.share !== null && Math.abs(t2.shares[key] - r.share) > 1e-9) ctx.addIssue({ code: 'custom', path: ['table2', 'shares', key], message: `${t2.shares[key]} differs from rows' share ${r.share}; expected the same value` });
        if (t2.meanDurationS[key] !== undefined && t2.meanDurationS[key] !== r.meanDurationS) ctx.addIssue({ code: 'custom', path: ['table2', 'meanDurationS', key], message: `${t2.meanDurationS[key]} differs from rows' meanDurationS ${r.meanDurationS}; expected the same value` });
      });
      for (const row of TABLE2_ROWS) {
        if (!(row in t2.shares)) ctx.addIssue({ code: 'custom', path: ['table2', 'shares'], message: `missing key ${row}; expected a share per row without the camera` });
        if (!(row in t2.meanDurationS)) ctx.addIssue({ code: 'custom', path: ['table2', 'meanDurationS'], message: `missing key ${row}; expected a mean duration (or null) per row without the camera` });
      }
    }
    if (o.gazeShifts !== null && o.observedS !== null && o.observedS > 0 && o.gazeShiftsPerSubjectS !== null && !relClose(o.gazeShiftsPerSubjectS, o.gazeShifts / o.observedS, 1e-4)) {
      ctx.addIssue({ code: 'custom', path: ['gazeShiftsPerSubjectS'], message: `${o.gazeShiftsPerSubjectS} is not gazeShifts / observedS = ${(o.gazeShifts / o.observedS).toFixed(6)}` });
    }
    if (o.blinks !== null && o.blinkObservedS !== null && o.blinkObservedS > 0 && o.blinksPerMinute !== null && !relClose(o.blinksPerMinute, (o.blinks * 60) / o.blinkObservedS, 1e-4)) {
      ctx.addIssue({ code: 'custom', path: ['blinksPerMinute'], message: `${o.blinksPerMinute} is not blinks per minute of blinkObservedS = ${((o.blinks * 60) / o.blinkObservedS).toFixed(4)}` });
    }
  })
  .describe('Observed tables of one set of observations (format idle-gaze-observations, version 1)');

export type ObservedTables = z.infer<typeof observedTablesSchema>;
export type ObservedTable1Cell = z.infer<typeof observedTable1CellSchema>;
export type ObservedTable2Row = z.infer<typeof observedTable2RowSchema>;
export type ObservedSubject = z.infer<typeof observedSubjectSchema>;

/** An observations file that failed validation: every issue names the field, the value and what was expected. */
export class ObservedTablesError extends Error {
  constructor(readonly issues: string[]) {
    super(`not an observed-tables file:\n${issues.map((i) => `  - ${i}`).join('\n')}`);
    this.name = 'ObservedTablesError';
  }
}

function pathText(path: readonly PropertyKey[]): string {
  let s = '';
  for (const p of path) s += typeof p === 'number' ? `[${p}]` : s === '' ? String(p) : `.${String(p)}`;
  return s === '' ? '(root)' : s;
}

/** Validates parsed JSON as observed tables; throws ObservedTablesError listing every problem. The result shares nothing with the input. */
export function parseObservedTables(json: unknown): ObservedTables {
  const copy = JSON.parse(JSON.stringify(json ?? null)) as unknown;
  const r = observedTablesSchema.safeParse(copy);
  if (r.success) return r.data;
  throw new ObservedTablesError(r.error.issues.map((iss) => `${pathText(iss.path)}: ${iss.message}`));
}

/** Whether parsed JSON claims to be an observed-tables file (its `format`). */
export function isObservedTablesJson(json: unknown): boolean {
  return json !== null && typeof json === 'object' && (json as { format?: unknown }).format === OBSERVED_FORMAT;
}

/** The Table 1 cell of `zone` and `type`; throws if the set has no Table 1. */
export function observedCell(o: ObservedTables, zone: ZoneName, type: Table1Type): ObservedTable1Cell {
  const c = o.table1?.cells.find((x) => x.zone === zone && x.type === type);
  if (!c) throw new Error(`observations ${o.name} have no Table 1 cell ${zone}.${type}`);
  return c;
}

/** The Table 2 row `row`; throws if the set has no Table 2. */
export function observedRow(o: ObservedTables, row: Table2AnyRow): ObservedTable2Row {
  const r = o.table2?.rows.find((x) => x.row === row);
  if (!r) throw new Error(`observations ${o.name} have no Table 2 row ${row}`);
  return r;
}
