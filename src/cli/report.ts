/**
 * `npm run report -- TRACE [--json]`: Table 2 (street) and Table 1 (bus stop) as the simulation
 * produced them, beside the paper's, with the distance between them, and Study 1's observations
 * as figures, computed from the trace file alone (.json or .ndjson, also one exported from the
 * browser). Bad arguments or an invalid trace: a message on stderr and exit code 2.
 */
import { buildReport, formatReport, reportJson } from '../report/trace-report';
import { TraceError } from '../trace/validate-trace';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import { readTraceFile } from './read-trace-file';

const SPEC: Record<string, OptionSpec> = {
  json: { type: 'boolean', describe: 'print one JSON object instead of text tables' },
  help: { type: 'boolean', describe: 'show this help' },
};
const USAGE = usageText('npm run report -- TRACE.json|TRACE.ndjson [--json]', SPEC);

function main(argv: string[]): number {
  try {
    const { options, positionals } = parseArgs(argv, SPEC, 1);
    if (options.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    const file = positionals[0];
    if (file === undefined) throw new UsageError('missing the trace file to report on');
    let trace;
    try {
      trace = readTraceFile(file);
    } catch (e) {
      if (e instanceof TraceError) throw new UsageError(`${file}: ${e.message}`);
      const code = (e as NodeJS.ErrnoException).code;
      if (code) throw new UsageError(`${file}: cannot read the file (${code})`);
      throw e;
    }
    const report = buildReport(trace);
    process.stdout.write(`${options.json ? reportJson(report) : formatReport(report)}\n`);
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
