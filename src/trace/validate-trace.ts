import { formatPath, showValue as show, valueAt, type ConfigIssue, type ValidationResult } from '../sim/config/validate-config';
import { traceSchema, type Trace } from './trace-format';

/** One problem in a trace: path (for example `gazes[3].end`), the value found, and what was expected. */
export type TraceIssue = ConfigIssue;


/** At most this many issues are reported (a broken large trace could otherwise give millions). */
const MAX_ISSUES = 50;

/**
 * Validates an unknown value (for example parsed JSON) as a Trace (format idle-gaze-trace,
 * version 1). Never throws; every issue names the path, the value found and what was expected.
 * Beyond the schema: the seed and scene must agree with the embedded configuration, and every
 * gaze, blink and track must belong to a person listed in `people`.
 */
export function validateTrace(input: unknown): ValidationResult<Trace> {
  const r = traceSchema.safeParse(input);
  if (!r.success) {
    const issues = r.error.issues.slice(0, MAX_ISSUES).map((iss) => {
      const value = valueAt(input, iss.path);
      const p = formatPath(iss.path);
      return { path: p, value, message: `${p}: got ${show(value)}; ${iss.message}` };
    });
    return { ok: false, issues };
  }
  const t = r.data;
  const issues: TraceIssue[] = [];
  const add = (path: string, value: unknown, expected: string) => {
    if (issues.length < MAX_ISSUES) issues.push({ path, value, message: `${path}: got ${show(value)}; expected ${expected}` });
  };
  if (t.seed !== t.config.seed) add('seed', t.seed, `the configuration's seed ${t.config.seed}`);
  if (t.scene !== t.config.scene) add('scene', t.scene, `the configuration's scene ${JSON.stringify(t.config.scene)}`);
  const known = new Set<number>();
  for (const p of t.people) known.add(p.uid);
  t.gazes.forEach((g, i) => {
    if (!known.has(g.agent)) add(`gazes[${i}].agent`, g.agent, 'the uid of a person in people');
  });
  t.blinks.forEach((b, i) => {
    if (!known.has(b.agent)) add(`blinks[${i}].agent`, b.agent, 'the uid of a person in people');
  });
  t.tracks.subjects.forEach((s, i) => {
    if (!known.has(s.agent)) add(`tracks.subjects[${i}].agent`, s.agent, 'the uid of a person in people');
  });
  if (issues.length > 0) return { ok: false, issues };
  return { ok: true, value: t };
}

/** Like validateTrace but throws a TraceError listing every issue. */
export function parseTraceValue(input: unknown): Trace {
  const r = validateTrace(input);
  if (!r.ok) throw new TraceError(r.issues);
  return r.value;
}

export class TraceError extends Error {
  constructor(readonly issues: TraceIssue[]) {
    super(`Invalid trace:\n${issues.map((i) => `  - ${i.message}`).join('\n')}`);
    this.name = 'TraceError';
  }
}
