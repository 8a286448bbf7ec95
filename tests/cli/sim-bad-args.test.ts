import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { runCli } from './run-cli';

const dir = mkdtempSync(join(tmpdir(), 'sim-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** Runs sim with `args` plus --out; asserts exit 2, the message, and that nothing was written. */
function rejects(name: string, args: string[], message: RegExp) {
  it(`rejects ${name}: exit 2, message on stderr, no output file`, () => {
    const out = join(dir, `${name.replace(/\W+/g, '-')}.json`);
    const r = runCli('sim', [...args, '--out', out]);
    expect(r.stderr).toMatch(message);
    expect(r.code).toBe(2);
    expect(existsSync(out)).toBe(false);
    expect(readdirSync(dir).filter((f) => f.includes('.tmp'))).toEqual([]);
  });
}

describe('npm run sim: bad arguments', () => {
  const base = ['--scenario', 'street', '--seconds', '1'];
  rejects('an unknown flag', [...base, '--colour', 'red'], /unknown option --colour; expected one of .*--scenario/);
  rejects('a missing value', ['--scenario', 'street', '--seconds'], /option --seconds needs a value/);
  rejects('a non-number', ['--scenario', 'street', '--seconds', 'ten'], /--seconds "ten" is not a number/);
  rejects('a fractional seed', [...base, '--seed', '1.5'], /--seed 1.5 is not a whole number/);
  rejects('a negative duration', ['--scenario', 'street', '--seconds', '-3'], /--seconds -3 is below/);
  rejects('an unknown scenario', ['--scenario', 'mars', '--seconds', '1'], /--scenario "mars" is not known; expected one of busstop, street, metro/);
  rejects('a missing scenario', ['--seconds', '1'], /missing --scenario/);

  const malformed = join(dir, 'malformed.json');
  writeFileSync(malformed, '{"walking": {');
  rejects('a config file with malformed JSON', [...base, '--config', malformed], /--config .*malformed\.json: malformed JSON/);

  const bad = join(dir, 'bad-values.json');
  writeFileSync(bad, JSON.stringify({ walking: { table: { cars: { look: 1.5 } } }, perception: { zones: { socialM: -2 } } }));
  rejects('a config file with invalid values', [...base, '--config', bad], /invalid configuration:[\s\S]*walking\.table\.cars\.look: got 1\.5; .*<=1/);
  rejects('a config file with a negative radius', [...base, '--config', bad], /perception\.zones\.socialM: got -2; .*expected/);

  rejects('a config file that does not exist', [...base, '--config', join(dir, 'nope.json')], /cannot read the file \(ENOENT\)/);

  it('rejects an output directory that does not exist (exit 2)', () => {
    const r = runCli('sim', [...base, '--out', join(dir, 'no', 'such', 'dir', 't.json')]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/directory .* does not exist/);
  });

  it('keeps an existing output file untouched when the arguments are bad', () => {
    const out = join(dir, 'keep.json');
    writeFileSync(out, 'old');
    const r = runCli('sim', ['--scenario', 'street', '--seconds', 'x', '--out', out]);
    expect(r.code).toBe(2);
    expect(readFileSync(out, 'utf8')).toBe('old');
  });
});

