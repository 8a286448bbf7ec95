/**
 * `npx tsx src/cli/fidelity-verdicts.ts DIR "SCENES" SEED ...`: the last step of
 * scripts/verify-fidelity.sh. Reads DIR/<scene>-<seed>.report.json (the `npm run report --json`
 * of each run) and prints one PASS/FAIL line per target per run (fidelityVerdicts, the targets of
 * src/report/fidelity-targets.ts) and a count; exit code 1 if any target fails, 2 on bad arguments.
 */
import { readFileSync } from 'node:fs';
import { fidelityVerdicts } from '../report/fidelity-verdicts';
import type { TraceReport } from '../report/trace-report';

function main(argv: string[]): number {
  const [dir, scenes, ...seeds] = argv;
  if (dir === undefined || scenes === undefined || seeds.length === 0) {
    process.stderr.write('usage: fidelity-verdicts DIR "busstop street" SEED [SEED ...]\n');
    return 2;
  }
  let fails = 0;
  let total = 0;
  const line = (ok: boolean, scene: string, seed: string, target: string, detail: string) => {
    total++;
    if (!ok) fails++;
    process.stdout.write(`${ok ? 'PASS' : 'FAIL'}  ${scene.padEnd(7)} seed ${seed.padEnd(5)} ${target.padEnd(34)} ${detail}\n`);
  };
  for (const seed of seeds) {
    for (const scene of scenes.split(/\s+/).filter(Boolean)) {
      const f = `${dir}/${scene}-${seed}.report.json`;
      let r: TraceReport;
      try {
        const s = readFileSync(f, 'utf8');
        r = JSON.parse(s.slice(s.indexOf('{'))) as TraceReport;
      } catch {
        line(false, scene, seed, 'report', `missing or unreadable ${f}`);
        continue;
      }
      for (const v of fidelityVerdicts(r)) line(v.ok, scene, seed, v.target, v.detail);
    }
  }
  process.stdout.write(`\n${total - fails}/${total} targets pass${fails ? `; ${fails} FAIL` : ''}\n`);
  return fails ? 1 : 0;
}

process.exitCode = main(process.argv.slice(2));
