import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { buildReport } from '../../src/report/trace-report';
import { serializeTrace } from '../../src/trace/trace-io';
import { eafFormatProblems } from '../eaf/eaf-format-rules';
import { syntheticTrace } from '../trace/synthetic-trace';
import { ROOT, runCli } from './run-cli';

const dir = mkdtempSync(join(tmpdir(), 'export-observe-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const fixture = (name: string) => join(ROOT, 'tests', 'fixtures', 'eaf', name);

describe('npm run export', () => {
  const trace = join(dir, 't.json');
  writeFileSync(trace, serializeTrace(syntheticTrace()));

  it('--format eaf writes EAF 3.0 of the scheme, with a linked clip; observe reads it back to the same shares', () => {
    const clip = join(dir, 'run clip.webm');
    writeFileSync(clip, 'not really a video');
    const out = join(dir, 't.eaf');
    const r = runCli('export', [trace, '--format', 'eaf', '--out', out, '--media', clip, '--media-offset-ms', '1500']);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/wrote .*t\.eaf \(eaf, .* MB\): 2 subjects, \d+ annotations/);
    const text = readFileSync(out, 'utf8');
    expect(eafFormatProblems(text)).toEqual([]);
    expect(text).toMatch(/<MEDIA_DESCRIPTOR MEDIA_URL="file:\/\/\/[^"]*run%20clip\.webm" MIME_TYPE="video\/webm" RELATIVE_MEDIA_URL="\.\/run%20clip\.webm" TIME_ORIGIN="1500"\/>/);
    const o = runCli('observe', [out, '--json']);
    expect(o.code, o.stderr).toBe(0);
    const obs = JSON.parse(o.stdout);
    const rep = buildReport(syntheticTrace());
    // The report's keys, the same figures (this small trace has only whole-millisecond times).
    expect(Object.keys(obs.table2.shares)).toEqual(Object.keys(rep.table2.shares));
    for (const [k, v] of Object.entries(rep.table2.shares)) expect(obs.table2.shares[k]).toBeCloseTo(v, 9);
  });

  it('--format csv writes the existing gaze export (bml likewise, through the same path)', () => {
    const csv = join(dir, 't.csv');
    expect(runCli('export', [trace, '--format', 'csv', '--out', csv]).code).toBe(0);
    expect(readFileSync(csv, 'utf8').split('\n')[0]).toMatch(/^id,agent,situation,start,end/);
  });

  it('refuses a bad trace with exit 2 and leaves the old output as it was', () => {
    const out = join(dir, 'keep.eaf');
    writeFileSync(out, 'old');
    const bad = join(dir, 'bad.json');
    writeFileSync(bad, '{"format":"idle-gaze-trace"}');
    const r = runCli('export', [bad, '--format', 'eaf', '--out', out]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/bad\.json: Invalid trace/);
    expect(readFileSync(out, 'utf8')).toBe('old');
  });
});

describe('npm run observe', () => {
  it("prints the observed tables in the report's layout, beside the paper's, with the gaze shifts and Study 1", () => {
    const r = runCli('observe', [fixture('waiting-elan-3.0.eaf')]);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/Table 1: time on target out of time present/);
    expect(r.stdout).toMatch(/zone\s+type\s+looked s\s+present s\s+obs %\s+paper %\s+diff pp\s+gazes\s+avg s\s+paper avg\s+diff/);
    expect(r.stdout).toMatch(/social\s+person\s+7\.0\s+40\.0\s+17\.5%\s+47\.0%\s+-29\.5/);
    expect(r.stdout).toMatch(/gaze shifts per subject-second\s+0\.089\s+0\.163/);
    expect(r.stdout).toMatch(/Ignored tiers .*: 1\n {2}- waiting-elan-3\.0\.eaf: notes \(default-lt\)/);
  });

  it('refuses a file that breaks the scheme: exit 2, the tier, time and value named, no --out file written', () => {
    const bad = join(dir, 'bad.eaf');
    writeFileSync(bad, readFileSync(fixture('waiting-elan-3.0.eaf'), 'utf8').replace('<ANNOTATION_VALUE>left</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>lef</ANNOTATION_VALUE>'));
    const out = join(dir, 'obs.json');
    const r = runCli('observe', [bad, '--json', '--out', out]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/bad\.eaf: tier "gaze-target@B", 25\.000-27\.000 s, value "lef": not a value of the gaze-target vocabulary/);
    expect(r.stdout).toBe('');
    expect(existsSync(out)).toBe(false);
  });
});
