/**
 * `npm run report -- TRACE [--json]`: Table 2 (street) and Table 1 (bus stop) as the simulation
 * produced them, beside the paper's, with the distance between them, and Study 1's observations
 * as figures, computed from the trace file alone (.json or .ndjson, also one exported from the
 * browser). `npm run report -- TRACE TRACE ... [--json]`: several runs of one scene (seeds), pooled,
 * with each figure's spread from run to run and on how many runs each fidelity target holds.
 * `--observed FILE` compares with other observations than the paper's: an ELAN file of the
 * annotation scheme or an observed-tables JSON (`npm run observe --json`), for its situation.
 * Bad arguments, an invalid trace or observations file: a message on stderr and exit code 2.
 */
import { buildMultiRunReport } from '../report/across-runs';
import { formatMultiRunReport } from '../report/multi-run-text';
import type { ObservedTables } from '../observe/observed-tables';
import { buildReport, formatReport, reportJson, type TraceReport } from '../report/trace-report';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import { asUsageError, readObservationsFile } from './read-observations';
import { readTraceArg } from './read-trace-file';

const SPEC: Record<string, OptionSpec> = {
  json: { type: 'boolean', describe: 'print one JSON object instead of text tables' },
  observed: { type: 'string', describe: 'observations to compare with instead of the paper\'s: an ELAN .eaf file of the annotation scheme or an observed-tables JSON' },
  help: { type: 'boolean', describe: 'show this help' },
};
const USAGE = usageText('npm run report -- TRACE.json|TRACE.ndjson [TRACE ...] [--json] [--observed FILE]', SPEC);
/** Most traces one report reads (each is parsed whole). */
const MAX_TRACES = 1000;

/** The report of one trace file; a TraceError or a read error becomes a UsageError naming the file. */
function reportOf(file: string, observed: ObservedTables | null): TraceReport {
  const trace = readTraceArg(file);
  if (observed && observed.situation !== trace.situation) throw new UsageError(`--observed ${observed.name}: observations of ${observed.situation} subjects, but ${file} is a ${trace.situation} run; expected the same situation`);
  return buildReport(trace, observed);
}

/** The observations of --observed FILE, or null for the paper's. */
function o(file: string | number | boolean | undefined): ObservedTables | null {
  if (typeof file !== 'string') return null;
  return asUsageError(() => readObservationsFile(file)).observed;
}

function main(argv: string[]): number {
  try {
    const { options, positionals } = parseArgs(argv, SPEC, MAX_TRACES);
    if (options.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (positionals.length === 0) throw new UsageError('missing the trace file to report on');
    const observed = o(options.observed);
    if (positionals.length === 1) {
      const report = reportOf(positionals[0]!, observed);
      process.stdout.write(`${options.json ? reportJson(report) : formatReport(report)}\n`);
      return 0;
    }
    const reports = positionals.map((p) => reportOf(p, observed));
    let multi;
    try {
      multi = buildMultiRunReport(reports, positionals, observed);
    } catch (e) {
      throw new UsageError(e instanceof Error ? e.message : String(e));
    }
    process.stdout.write(`${options.json ? JSON.stringify(multi, null, 2) : formatMultiRunReport(multi)}\n`);
    return 0;
  } catch (e) {
    if (e instanceof UsageError) {
      process.stderr.write(`report: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    process.stderr.write(`report: failed: ${e instanceof Error ? (e.stack ?? e.message) : String(e)}\n`);
    return 1;
  }
}

process.exitCode = main(process.argv.slice(2));
