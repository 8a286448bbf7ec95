/**
 * Headless run: `npm run sim -- --scenario street|busstop --seconds S [--seed N] [--subjects K]
 * [--config FILE] [--preset calibrated|defaults|paper|none|random] [--format json|ndjson]
 * [--progress] --out FILE` writes the trace of one run (the panel's export format). Bad arguments
 * or a bad configuration: a message on stderr naming what is wrong, exit code 2, no output file.
 * The trace is written to a temporary file beside the target and renamed at the end.
 */
import { simThreadOptions } from '../node/sim-thread';
import { Simulation } from '../sim/simulation';
import { getScene, sceneNames } from '../sim/scene/scene-registry';
import { TraceRecorder } from '../trace/trace-recorder';
import { writeTraceJsonChunks } from '../trace/trace-io';
import { AtomicFile } from './atomic-file';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import { ProgressBar } from './progress-bar';
import { buildRunConfig, presetNames } from './run-config';

const SPEC: Record<string, OptionSpec> = {
  scenario: { type: 'string', choices: sceneNames(), describe: 'scene to run' },
  seconds: { type: 'number', min: 0.001, max: 86400 * 7, describe: 'simulated seconds, above 0' },
  seed: { type: 'number', integer: true, min: 0, max: 4294967295, describe: 'seed, a whole number 0..4294967295 (default: the configuration\'s)' },
  subjects: { type: 'number', integer: true, min: 0, max: 200000, describe: 'number of subjects (default: the scene\'s)' },
  config: { type: 'string', describe: 'configuration JSON file (full or partial, overlaid on the preset)' },
  preset: { type: 'string', choices: presetNames(), describe: 'starting configuration (default calibrated; also the presets calibrate --observed wrote)' },
  format: { type: 'string', choices: ['json', 'ndjson'], describe: 'trace encoding (default json; ndjson streams, for long runs)' },
  progress: { type: 'boolean', describe: 'show the progress bar even when stderr is not a terminal' },
  threads: { type: 'number', integer: true, min: 1, max: 2, describe: 'threads: 2 (default) perceives and realises part of each step on a second core, 1 runs on one; the trace is the same' },
  out: { type: 'string', describe: 'trace file to write' },
  help: { type: 'boolean', describe: 'show this help' },
};

const USAGE = usageText('npm run sim -- --scenario street|busstop --seconds S [--seed N] [--subjects K] [--config FILE] --out FILE', SPEC);

function main(argv: string[]): number {
  let out: AtomicFile | null = null;
  try {
    const { options: o } = parseArgs(argv, SPEC);
    if (o.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    for (const k of ['scenario', 'seconds', 'out'] as const) if (o[k] === undefined) throw new UsageError(`missing --${k} (${SPEC[k]!.describe})`);
    const scene = getScene(o.scenario as string);
    const cfg = buildRunConfig({
      scene: scene.name,
      preset: o.preset as string | undefined,
      configFile: o.config as string | undefined,
      seed: o.seed as number | undefined,
      subjects: o.subjects as number | undefined,
    });
    const seconds = o.seconds as number;
    const format = (o.format as string | undefined) ?? 'json';
    out = new AtomicFile(o.out as string);
    const file = out;
    for (const sig of ['SIGINT', 'SIGTERM'] as const) process.once(sig, () => { file.abort(); process.exit(130); });
    const t0 = Date.now();
    const sim = new Simulation(cfg, scene, (o.threads ?? 2) === 2 ? simThreadOptions() : {});
    const rec = new TraceRecorder(sim, format === 'ndjson' ? { sink: (s) => file.write(s) } : {});
    const bar = new ProgressBar(`sim ${scene.name}`, o.progress === true || process.stderr.isTTY === true);
    const steps = Math.round(seconds * cfg.stepHz);
    for (let i = 1; i <= steps; i++) {
      sim.step();
      rec.sample();
      if ((i & 63) === 0 || i === steps) bar.update(i / steps, `${sim.time.toFixed(0)}/${seconds} s simulated`);
    }
    sim.finish();
    sim.dispose();
    bar.done();
    let gazes: number;
    if (format === 'ndjson') {
      rec.end();
      gazes = -1;
    } else {
      const trace = rec.toTrace();
      gazes = trace.gazes.length;
      // Exactly serializeTrace(trace): the browser's export of the same run has the same bytes.
      writeTraceJsonChunks(trace, (s) => file.write(s));
    }
    rec.dispose();
    out.commit();
    const mb = (out.size / 1e6).toFixed(2);
    process.stderr.write(`sim: wrote ${o.out} (${format}, ${mb} MB${gazes >= 0 ? `, ${gazes} gazes` : ''}): ${scene.name}, seed ${cfg.seed}, ${seconds} s simulated in ${((Date.now() - t0) / 1000).toFixed(1)} s\n`);
    return 0;
  } catch (e) {
    out?.abort();
    if (e instanceof UsageError) {
      process.stderr.write(`sim: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    if (e instanceof Error && /^Unknown scene/.test(e.message)) {
      process.stderr.write(`sim: ${e.message}\n`);
      return 2;
    }
    process.stderr.write(`sim: failed: ${e instanceof Error ? (e.stack ?? e.message) : String(e)}\n`);
    return 1;
  }
}

process.exitCode = main(process.argv.slice(2));
