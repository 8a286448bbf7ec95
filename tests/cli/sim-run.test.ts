import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { parseTraceText } from '../../src/trace/trace-io';
import { runCli } from './run-cli';

const dir = mkdtempSync(join(tmpdir(), 'sim-run-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('npm run sim: a short run', () => {
  it('writes a valid JSON trace, byte-identical for the same seed, and NDJSON with the same content', () => {
    const a = join(dir, 'a.json');
    const b = join(dir, 'b.json');
    const n = join(dir, 'a.ndjson');
    const args = ['--scenario', 'street', '--seconds', '3', '--seed', '7', '--subjects', '2'];
    const ra = runCli('sim', [...args, '--out', a]);
    expect(ra.code, ra.stderr).toBe(0);
    expect(ra.stderr).toMatch(/sim: wrote .*a\.json/);
    expect(runCli('sim', [...args, '--out', b]).code).toBe(0);
    expect(runCli('sim', [...args, '--format', 'ndjson', '--out', n]).code).toBe(0);
    const ta = readFileSync(a, 'utf8');
    expect(readFileSync(b, 'utf8')).toBe(ta);
    const trace = parseTraceText(ta);
    expect(trace.seed).toBe(7);
    expect(trace.config.crowd.subjects).toBe(2);
    expect(trace.durationS).toBe(3);
    expect(parseTraceText(readFileSync(n, 'utf8'))).toEqual(trace);
    expect(readdirSync(dir).filter((f) => f.includes('.tmp'))).toEqual([]);
  });
});
