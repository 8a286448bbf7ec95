import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { measureRun } from '../../src/cli/measure-run';
import { parseObservedTables, type ObservedTables } from '../../src/observe/observed-tables';
import { calibratedConfig } from '../../src/report/calibrated-defaults';
import { busstopDistance, updateBusstop } from '../../src/report/calibration';
import { PAPER_STUDY1 } from '../../src/report/paper-tables';
import { poolTable1 } from '../../src/report/pool-results';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { runCli } from './run-cli';

const dir = mkdtempSync(join(tmpdir(), 'calibrate-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** The paper's Table 1 with every person share doubled (time on target doubled, time present kept): another place. */
function personsDoubled(): ObservedTables {
  const o = JSON.parse(JSON.stringify(PAPER_STUDY1)) as ObservedTables;
  o.name = 'persons-doubled';
  o.label = "The paper's Study 1 with every person share doubled (synthetic)";
  for (const c of o.table1!.cells) {
    if (c.type !== 'person') continue;
    c.share = Math.min(1, c.share! * 2);
    c.lookedS = c.share * c.exposureS;
  }
  return parseObservedTables(o);
}

describe('calibration to other observations (calibrate --observed)', () => {
  it('moves the bus stop\'s person shares toward a set with twice the paper\'s, and its distance to that set down', () => {
    const target = personsDoubled();
    const measure = (cfg: SimConfig) => poolTable1([1, 2].map((seed) => measureRun({ ...cfg, seed }, 150, undefined, target).table1));
    const base = calibratedConfig('busstop');
    const before = measure(base);
    const after = measure(updateBusstop(base, before, undefined, undefined, target));
    let moved = 0;
    for (const c of after.cells) {
      if (c.type !== 'person' || c.zone === 'intimate') continue;
      const b = before.cells.find((x) => x.zone === c.zone && x.type === c.type)!;
      // Compared against the doubled set, not the paper.
      expect(c.paperShare).toBe(target.table1!.cells.find((x) => x.zone === c.zone && x.type === 'person')!.share);
      if (b.exposureS < 30 || c.share === null || b.share === null) continue;
      expect(Math.abs(c.share - c.paperShare), `${c.zone} person`).toBeLessThan(Math.abs(b.share - b.paperShare));
      moved++;
    }
    expect(moved).toBeGreaterThanOrEqual(3);
    expect(busstopDistance(after)).toBeLessThan(busstopDistance(before));
  });

  it('npm run calibrate --observed writes a preset named after the observations, with the fit against them', () => {
    const obs = join(dir, 'persons-doubled.json');
    writeFileSync(obs, JSON.stringify(personsDoubled()));
    const out = join(dir, 'preset.json');
    const r = runCli('calibrate', ['--scenario', 'busstop', '--observed', obs, '--seconds', '20', '--seeds', '1', '--iterations', '1', '--workers', '1', '--out', out], 120_000);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/calibrate: wrote .*preset\.json \(preset persons-doubled, calibrated to The paper's Study 1 with every person share doubled/);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.observed.name).toBe('persons-doubled');
    expect(file.scenario).toBe('busstop');
    expect(typeof file.fit.distance).toBe('number');
    expect(file.config.waiting.table.social.person.look).toBeGreaterThan(0);
    const wrong = runCli('calibrate', ['--scenario', 'street', '--observed', obs, '--out', out]);
    expect(wrong.code).toBe(2);
    expect(wrong.stderr).toMatch(/observations of waiting subjects, but the street scene is a walking one/);
  });
});
