/**
 * `npm run observe -- FILE.eaf [FILE.eaf ...] [--json] [--situation waiting|walking] [--name NAME]
 * [--out FILE]`: the observed tables of ELAN files annotated with the scheme of
 * docs/annotation-scheme.md, in the layout of `npm run report` (the observations where the report
 * has the simulation, beside the paper's), or with --json as one observed-tables object (the format
 * of data/paper/*.json, which `--observed FILE` reads). A file that breaks the scheme is refused
 * with the file, the tier, the time and the value at fault: exit code 2, nothing written.
 */
import { basename } from 'node:path';
import { EafError, readEaf } from '../eaf/eaf-reader';
import { observationsFromEaf } from '../observe/eaf-observations';
import { formatObservedReport } from '../observe/observed-report';
import { AtomicFile } from './atomic-file';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import { asUsageError, readTextFile } from './read-observations';

const SPEC: Record<string, OptionSpec> = {
  json: { type: 'boolean', describe: 'print the observed-tables JSON instead of text tables' },
  situation: { type: 'string', choices: ['waiting', 'walking'], describe: 'the subjects\' situation, when the files do not say (header property idle-gaze:situation)' },
  name: { type: 'string', describe: 'name of the observation set (default: the first file\'s name); a calibration to it writes a preset of that name' },
  out: { type: 'string', describe: 'also write the observed-tables JSON to this file' },
  help: { type: 'boolean', describe: 'show this help' },
};
const USAGE = usageText('npm run observe -- FILE.eaf [FILE.eaf ...] [--json] [--out FILE]', SPEC);
const MAX_FILES = 1000;

/** readEaf with the file's name in its message. */
function readEafNamed(name: string, text: string) {
  try {
    return readEaf(text);
  } catch (e) {
    if (e instanceof EafError) throw new EafError(`${name}: ${e.message}`);
    throw e;
  }
}

function main(argv: string[]): number {
  let out: AtomicFile | null = null;
  try {
    const { options: o, positionals } = parseArgs(argv, SPEC, MAX_FILES);
    if (o.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (positionals.length === 0) throw new UsageError('missing the ELAN file(s) to read');
    if (o.name !== undefined && !/^[A-Za-z0-9_-]{1,64}$/.test(o.name as string)) throw new UsageError(`--name "${o.name}": expected letters, digits, - or _ (at most 64)`);
    const sources = positionals.map((p) => ({ name: basename(p), doc: asUsageError(() => readEafNamed(basename(p), readTextFile(p, 'EAF file'))) }));
    for (const [i, s] of sources.entries()) if (sources.findIndex((x) => x.name === s.name) !== i) throw new UsageError(`two files are named ${s.name}; expected distinct file names (they name the subjects)`);
    const obs = asUsageError(() => observationsFromEaf(sources, { situation: o.situation as 'waiting' | 'walking' | undefined, name: o.name as string | undefined }));
    const json = `${JSON.stringify(obs.observed, null, 2)}\n`;
    if (o.out !== undefined) {
      out = new AtomicFile(o.out as string);
      out.write(json);
      out.commit();
    }
    process.stdout.write(o.json ? json : `${formatObservedReport(obs.observed, obs.durations, obs.ignoredTiers)}\n`);
    if (o.out !== undefined) process.stderr.write(`observe: wrote ${o.out} (observations ${obs.observed.name})\n`);
    return 0;
  } catch (e) {
    out?.abort();
    if (e instanceof UsageError) {
      process.stderr.write(`observe: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    process.stderr.write(`observe: failed: ${e instanceof Error ? (e.stack ?? e.message) : String(e)}\n`);
    return 1;
  }
}

process.exitCode = main(process.argv.slice(2));
