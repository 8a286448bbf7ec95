import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { writeTraceNdjson } from '../../src/trace/ndjson-writer';
import { serializeTrace } from '../../src/trace/trace-io';
import { syntheticTrace } from '../trace/synthetic-trace';
import { runCli } from './run-cli';

const dir = mkdtempSync(join(tmpdir(), 'report-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('npm run report', () => {
  const json = join(dir, 't.json');
  const nd = join(dir, 't.ndjson');
  writeFileSync(json, serializeTrace(syntheticTrace()));
  const parts: string[] = [];
  writeTraceNdjson(syntheticTrace(), (s) => parts.push(s));
  writeFileSync(nd, parts.join(''));

  it('--json prints one object with table2.shares, meanDurationS, tvd and table1.cells; the same from NDJSON', () => {
    const r = runCli('report', [json, '--json']);
    expect(r.code, r.stderr).toBe(0);
    const o = JSON.parse(r.stdout);
    expect(Object.keys(o.table2.shares)).toEqual(['sameGender', 'oppositeGender', 'shops', 'cars', 'ground', 'otherSide', 'unknown']);
    expect(Object.keys(o.table2.meanDurationS)).toEqual(Object.keys(o.table2.shares));
    expect(o.table2.shares.ground).toBeCloseTo(0.3, 12);
    expect(typeof o.table2.tvd).toBe('number');
    expect(o.table1.cells).toHaveLength(10);
    for (const c of o.table1.cells) expect(Object.keys(c)).toEqual(expect.arrayContaining(['zone', 'type', 'exposureS', 'lookedS', 'share', 'meanDurationS']));
    const r2 = runCli('report', [nd, '--json']);
    expect(r2.code, r2.stderr).toBe(0);
    expect(JSON.parse(r2.stdout)).toEqual(o);
  });

  it('prints the tables as text with the paper beside and the mapping', () => {
    const r = runCli('report', [json]);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/Table 2 \(street\)/);
    expect(r.stdout).toMatch(/Total variation distance to the paper: 0\.\d{4}/);
    expect(r.stdout).toMatch(/pickets, lamps.*-> Unknown/);
    expect(r.stdout).toMatch(/Study 1 observations/);
  });

  it('rejects an invalid trace naming the field (exit 2)', () => {
    const bad = join(dir, 'bad.json');
    const t = JSON.parse(serializeTrace(syntheticTrace()));
    t.gazes[2].direction = 'up';
    writeFileSync(bad, JSON.stringify(t));
    const r = runCli('report', [bad]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/gazes\[2\]\.direction: got "up"/);
  });

  it('rejects a missing file, also among several (exit 2)', () => {
    expect(runCli('report', [join(dir, 'none.json')]).stderr).toMatch(/cannot read the file \(ENOENT\)/);
    const r = runCli('report', [json, 'other.json']);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/other\.json: cannot read the file \(ENOENT\)/);
    expect(r.stdout).toBe('');
  });

  it('pools several traces of one scene and shows their spread from run to run', () => {
    const second = join(dir, 't2.json');
    const t8 = syntheticTrace();
    t8.seed = t8.config.seed = 8;
    writeFileSync(second, serializeTrace(t8));
    const r = runCli('report', [json, second, '--json']);
    expect(r.code, r.stderr).toBe(0);
    const o = JSON.parse(r.stdout);
    const one = JSON.parse(runCli('report', [json, '--json']).stdout);
    expect(o.runs).toBe(2);
    expect(o.perRun.map((x: { name: string; seed: number }) => [x.name, x.seed])).toEqual([[json, one.seed], [second, 8]]);
    // The same trace twice: pooled shares are the run's, the spread is nil.
    expect(o.pooled.table2.shares).toEqual(one.table2.shares);
    expect(o.acrossRuns.table2.tvd).toMatchObject({ runs: 2, sd: 0, max: one.table2.tvd });
    const text = runCli('report', [json, second]);
    expect(text.stdout).toMatch(/Traces: 2 runs of scene street \(walking\)/);
    expect(text.stdout).toMatch(/Table 2 across runs/);
  });

  it('refuses to pool traces of different scenes, naming the trace (exit 2)', () => {
    const other = join(dir, 'bus.json');
    const bus = syntheticTrace();
    bus.scene = bus.config.scene = 'busstop';
    bus.situation = 'waiting';
    writeFileSync(other, serializeTrace(bus));
    const r = runCli('report', [json, other]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/bus\.json: scene is "busstop" but .*t\.json's is "street"/);
  });
});
