/**
 * `npm run calibrate -- --scenario street|busstop [--seconds S] [--seeds K] [--iterations N]
 * [--subjects K] [--start defaults|calibrated] [--progress]`: fits the inputs the paper does not give so that the simulated
 * outcome matches its tables (street: walking choice and look probabilities, fallback weights and
 * draw averages against Table 2; bus stop: waiting choice and look probabilities and durations
 * per zone x type against Table 1), by damped multiplicative updates (src/report/calibration.ts).
 * Each iteration runs seeds 1..K in parallel worker threads; the best iteration is kept. Writes
 * data/calibrated/<scenario>.json: the partial configuration, the fit's distance (with the two
 * baselines, no gaze and random gaze, measured on the same seeds), and the command. No dates, so
 * the same command gives the same file. `--observed FILE` (an ELAN .eaf file of the annotation
 * scheme or an observed-tables JSON) fits the same inputs to those observations instead of the
 * paper's and writes the preset data/presets/<observations' name>.json (or --out FILE). Any scene
 * can be calibrated: waiting scenes like the bus stop (Table 1), walking scenes like the street (Table 2).
 */
import { availableParallelism } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { SimConfig } from '../sim/config/config-schema';
import { configWith, mergeConfig } from '../sim/config/defaults';
import type { ObservedTables } from '../observe/observed-tables';
import { observationRefs } from '../report/paper-tables';
import { getScene, sceneNames } from '../sim/scene/scene-registry';
import { calibratedDefaults } from '../report/calibrated-defaults';
import { busstopDistance, busstopPatch, busstopStart, streetDistance, streetPatch, streetStart, updateBusstop, updateStreet } from '../report/calibration';
import { poolTable1, poolTable2 } from '../report/pool-results';
import { poolSources } from '../report/street-sources';
import { AtomicFile } from './atomic-file';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import type { RunMeasure } from './measure-run';
import { ProgressBar } from './progress-bar';
import { asUsageError, readObservationsFile } from './read-observations';
import { BUILT_IN_PRESETS } from './run-config';
import { MeasurePool } from './worker-pool';

const SPEC: Record<string, OptionSpec> = {
  scenario: { type: 'string', choices: sceneNames(), describe: 'scene to calibrate' },
  seconds: { type: 'number', min: 10, max: 86400, describe: 'simulated seconds per run (default 600 street, 900 bus stop)' },
  seeds: { type: 'number', integer: true, min: 1, max: 64, describe: 'seeds 1..K per iteration (default 2)' },
  iterations: { type: 'number', integer: true, min: 1, max: 100, describe: 'update iterations (default 8)' },
  subjects: { type: 'number', integer: true, min: 1, max: 10000, describe: 'subjects (default the scene\'s: 16 street, 9 bus stop)' },
  start: { type: 'string', choices: ['defaults', 'calibrated'], describe: 'starting point: the defaults (default) or the current data/calibrated/<scenario>.json (warm start)' },
  workers: { type: 'number', integer: true, min: 1, max: 64, describe: 'worker threads (default min(2, cores))' },
  observed: { type: 'string', describe: 'fit to these observations instead of the paper\'s: an ELAN .eaf file of the annotation scheme or an observed-tables JSON; writes the preset data/presets/<name>.json' },
  out: { type: 'string', describe: 'file to write instead of data/calibrated/<scenario>.json (or, with --observed, data/presets/<name>.json)' },
  progress: { type: 'boolean', describe: 'show progress even when stderr is not a terminal' },
  help: { type: 'boolean', describe: 'show this help' },
};
const USAGE = usageText('npm run calibrate -- --scenario street|busstop [--seconds S] [--seeds K] [--iterations N] [--observed FILE]', SPEC);

interface Fit {
  distance: number;
  tvd?: number;
  meanDurationRelDiff?: Record<string, number | null>;
  shares?: Record<string, number>;
  cellsWithin5pp?: string;
  maxShareDiffPp?: number | null;
  weightedShareDiffPp?: number | null;
  study1HoldsInSeeds?: string;
}

function summarise(walking: boolean, ms: RunMeasure[], observed: ObservedTables | null): Fit {
  const r6 = (v: number) => Math.round(v * 1e6) / 1e6;
  if (walking) {
    const t2 = poolTable2(ms.map((m) => m.table2), observationRefs(observed).walking);
    return {
      distance: r6(streetDistance(t2)),
      tvd: r6(t2.tvd),
      shares: Object.fromEntries(Object.entries(t2.shares).map(([k, v]) => [k, r6(v)])),
      meanDurationRelDiff: Object.fromEntries(t2.rows.filter((r) => r.paperAvgS !== null).map((r) => [r.row, r.meanDurationRelDiff === null ? null : r6(r.meanDurationRelDiff)])),
      study1HoldsInSeeds: `${ms.filter((m) => m.study1Holds === true).length}/${ms.length}`,
    };
  }
  const t1 = poolTable1(ms.map((m) => m.table1), 30 * ms.length);
  return {
    distance: r6(busstopDistance(t1)),
    shares: Object.fromEntries(t1.cells.filter((c) => c.share !== null && c.exposureS >= t1.minExposureS).map((c) => [`${c.zone}.${c.type}`, r6(c.share!)])),
    meanDurationRelDiff: Object.fromEntries(t1.cells.filter((c) => c.paperAvgS !== null && c.exposureS >= t1.minExposureS).map((c) => [`${c.zone}.${c.type}`, c.meanDurationRelDiff === null ? null : r6(c.meanDurationRelDiff)])),
    cellsWithin5pp: `${t1.withinShare}/${t1.qualifying}`,
    maxShareDiffPp: t1.maxShareDiff === null ? null : r6(t1.maxShareDiff * 100),
    weightedShareDiffPp: t1.weightedShareDiff === null ? null : r6(t1.weightedShareDiff * 100),
    study1HoldsInSeeds: `${ms.filter((m) => m.study1Holds === true).length}/${ms.length}`,
  };
}

async function main(argv: string[]): Promise<number> {
  let pool: MeasurePool | null = null;
  let out: AtomicFile | null = null;
  try {
    const { options: o } = parseArgs(argv, SPEC);
    if (o.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (o.scenario === undefined) throw new UsageError('missing --scenario (scene to calibrate)');
    const scene = o.scenario as string;
    const walking = getScene(scene).situation === 'walking';
    const observed = typeof o.observed === 'string' ? asUsageError(() => readObservationsFile(o.observed as string)).observed : null;
    if (observed && observed.situation !== getScene(scene).situation) throw new UsageError(`--observed ${o.observed}: observations of ${observed.situation} subjects, but the ${scene} scene is a ${getScene(scene).situation} one; expected the same situation`);
    if (observed && BUILT_IN_PRESETS.includes(observed.name)) throw new UsageError(`--observed ${o.observed}: its name "${observed.name}" is a built-in preset's; rename the file (or pass observe --name) so that the preset does not replace it`);
    const seconds = (o.seconds as number | undefined) ?? (walking ? 600 : 900);
    const seeds = (o.seeds as number | undefined) ?? 2;
    const iterations = (o.iterations as number | undefined) ?? 8;
    const subjects = o.subjects as number | undefined;
    const workers = (o.workers as number | undefined) ?? Math.min(2, availableParallelism());
    const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
    const target = (o.out as string | undefined) ?? (observed ? join(root, 'data', 'presets', `${observed.name}.json`) : join(root, 'data', 'calibrated', `${scene}.json`));
    out = new AtomicFile(target);
    const file0 = out;
    for (const sig of ['SIGINT', 'SIGTERM'] as const) process.once(sig, () => { file0.abort(); process.exit(130); });
    // The other scene's calibrated values are part of every run: the street's fit also sets the
    // watchfulness (minGazeS, interruptProbability), which the bus stop shares, and the defaults the
    // app and `npm run sim` run with are both files together (calibratedPreset). Without them the
    // bus stop would be fitted under other watchfulness than it is run with. So calibrate the
    // street first, then the bus stop.
    let others: Record<string, unknown> = {};
    for (const other of ['street', 'busstop']) if (other !== scene) others = mergeConfig(others, calibratedDefaults(other)) as Record<string, unknown>;
    const base = configWith(mergeConfig(others, { scene, ...(subjects !== undefined ? { crowd: { subjects } } : {}) }));
    const warm = o.start === 'calibrated';
    const refs = observationRefs(observed);
    let cfg: SimConfig = warm ? (mergeConfig(base, calibratedDefaults(scene)) as SimConfig) : walking ? streetStart(base, refs.walking) : busstopStart(base);
    pool = new MeasurePool(workers);
    const showBar = o.progress === true || process.stderr.isTTY === true;
    const measure = async (c: SimConfig, label: string): Promise<RunMeasure[]> => {
      const bar = new ProgressBar(label, showBar);
      const frac = new Array<number>(seeds).fill(0);
      const jobs = Array.from({ length: seeds }, (_, i) => ({ config: mergeConfig(c, { seed: i + 1 }) as SimConfig, seconds, observed }));
      const r = await pool!.run(jobs, (j, f) => {
        frac[j] = f;
        bar.update(frac.reduce((a, b) => a + b, 0) / seeds);
      });
      bar.done();
      return r;
    };
    let best: { cfg: SimConfig; fit: Fit; iteration: number } | null = null;
    const history: { iteration: number; distance: number }[] = [];
    for (let it = 0; it <= iterations; it++) {
      const ms = await measure(cfg, `calibrate ${scene} ${it}/${iterations}`);
      const fit = summarise(walking, ms, observed);
      history.push({ iteration: it, distance: fit.distance });
      const detail = fit.shares ? ` [${Object.entries(fit.shares).map(([k, v]) => `${k} ${(v * 100).toFixed(1)}`).join(', ')}; dur ${Object.entries(fit.meanDurationRelDiff ?? {}).map(([k, v]) => `${k} ${v === null ? '-' : (v * 100).toFixed(0)}%`).join(' ')}]` : '';
      process.stderr.write(`calibrate: iteration ${it}: distance ${fit.distance.toFixed(4)}${fit.tvd !== undefined ? `, TVD ${fit.tvd.toFixed(4)}` : ''}${fit.cellsWithin5pp !== undefined ? `, cells within 5 pp ${fit.cellsWithin5pp}, max ${fit.maxShareDiffPp?.toFixed(1)} pp` : ''}${detail}\n`);
      if (walking) process.stderr.write(`  inputs: ${JSON.stringify(streetPatch(cfg))}\n`);
      if (!best || fit.distance < best.fit.distance) best = { cfg, fit, iteration: it };
      if (it === iterations) break;
      cfg = walking
        ? updateStreet(cfg, poolTable2(ms.map((m) => m.table2), refs.walking), poolSources(ms.map((m) => m.sources)), undefined, refs.walking)
        : updateBusstop(cfg, poolTable1(ms.map((m) => m.table1)), undefined, undefined, refs.waiting);
    }
    const bestCfg = best!.cfg;
    const baselines: Record<string, Fit> = {};
    for (const b of ['none', 'random'] as const) baselines[b] = summarise(walking, await measure(mergeConfig(bestCfg, { behaviour: b }) as SimConfig, `baseline ${b}`), observed);
    const command = `npm run calibrate -- ${argv.filter((a) => a !== '--progress').join(' ')}`.trim();
    const file = {
      $comment: observed
        ? `Inputs for the ${scene} scene calibrated to the observations ${observed.name} (${observed.label}), overlaid on data/defaults.json: a preset (npm run sim -- --preset ${observed.name}; the panel's presets). Written by the command below; the same command gives the same file.`
        : `Calibrated inputs for the ${scene} scene, overlaid on data/defaults.json (see data/README.md, "Calibrated presets"). Written by the command below; the same command gives the same file.`,
      scenario: scene,
      ...(observed ? { observed: { name: observed.name, label: observed.label, files: observed.files } } : {}),
      command,
      fit: { ...best!.fit, bestIteration: best!.iteration, seeds: Array.from({ length: seeds }, (_, i) => i + 1), seconds, subjects: subjects ?? null, history, baselines },
      config: walking ? streetPatch(bestCfg) : busstopPatch(bestCfg),
    };
    out.write(`${JSON.stringify(file, null, 2)}\n`);
    out.commit();
    process.stderr.write(`calibrate: wrote ${target} (${observed ? `preset ${observed.name}, calibrated to ${observed.label}; ` : ''}best iteration ${best!.iteration}, distance ${best!.fit.distance.toFixed(4)}; baselines: none ${baselines.none!.distance.toFixed(4)}, random ${baselines.random!.distance.toFixed(4)})\n`);
    return 0;
  } catch (e) {
    out?.abort();
    if (e instanceof UsageError) {
      process.stderr.write(`calibrate: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    process.stderr.write(`calibrate: failed: ${e instanceof Error ? (e.stack ?? e.message) : String(e)}\n`);
    return 1;
  } finally {
    await pool?.close();
  }
}

main(process.argv.slice(2)).then((code) => {
  process.exitCode = code;
});
