/**
 * `npm run export -- TRACE --format eaf|csv|bml --out FILE [--media CLIP] [--media-offset-ms MS]`:
 * a trace (JSON or NDJSON, as `npm run sim` or the panel writes it) as an ELAN EAF 3.0 file of the
 * annotation scheme (docs/annotation-scheme.md; --media links a recording of the same run), its
 * gazes as CSV, or as BML 1.0. Bad arguments or an invalid trace: a message naming what is wrong,
 * exit code 2, and no output file (the file is written to a temporary name and renamed at the end).
 */
import { existsSync, statSync } from 'node:fs';
import { dirname, extname, relative, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { eafParts } from '../eaf/eaf-writer';
import { traceToEaf } from '../eaf/trace-to-eaf';
import { gazesBmlParts } from '../io/gazes-bml';
import { gazesCsvParts } from '../io/gazes-csv';
import { sceneNames, getScene } from '../sim/scene/scene-registry';
import { AtomicFile } from './atomic-file';
import { parseArgs, UsageError, usageText, type OptionSpec } from './cli-args';
import { readTraceArg } from './read-trace-file';

const SPEC: Record<string, OptionSpec> = {
  format: { type: 'string', choices: ['eaf', 'csv', 'bml'], describe: 'eaf (ELAN 3.0, the annotation scheme), csv (one row per gaze) or bml (BML 1.0 gaze behaviours)' },
  out: { type: 'string', describe: 'file to write' },
  media: { type: 'string', describe: 'eaf: a recording of the same run to link (video or audio file)' },
  'media-offset-ms': { type: 'number', integer: true, min: 0, max: 86400000, describe: 'eaf: milliseconds into the recording at which the run starts (default 0)' },
  help: { type: 'boolean', describe: 'show this help' },
};
const USAGE = usageText('npm run export -- TRACE.json|TRACE.ndjson --format eaf|csv|bml --out FILE', SPEC);

/** MIME types ELAN plays, by file extension. */
const MEDIA_TYPES: Record<string, string> = {
  '.webm': 'video/webm', '.mp4': 'video/mp4', '.m4v': 'video/mp4', '.mov': 'video/quicktime', '.mpg': 'video/mpeg', '.mpeg': 'video/mpeg',
  '.ogv': 'video/ogg', '.mkv': 'video/x-matroska', '.avi': 'video/x-msvideo', '.wav': 'audio/x-wav', '.mp3': 'audio/mpeg',
};

function main(argv: string[]): number {
  let out: AtomicFile | null = null;
  try {
    const { options: o, positionals } = parseArgs(argv, SPEC, 1);
    if (o.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (positionals.length === 0) throw new UsageError('missing the trace file to export');
    for (const k of ['format', 'out'] as const) if (o[k] === undefined) throw new UsageError(`missing --${k} (${SPEC[k]!.describe})`);
    const format = o.format as 'eaf' | 'csv' | 'bml';
    if (format !== 'eaf' && (o.media !== undefined || o['media-offset-ms'] !== undefined)) throw new UsageError(`--media is for --format eaf, not ${format}`);
    const media = o.media as string | undefined;
    let mediaSpec = null;
    if (media !== undefined) {
      if (!existsSync(media) || !statSync(media).isFile()) throw new UsageError(`--media ${media}: no such file; expected a recording of the run`);
      const type = MEDIA_TYPES[extname(media).toLowerCase()];
      if (!type) throw new UsageError(`--media ${media}: unknown media type "${extname(media)}"; expected one of ${Object.keys(MEDIA_TYPES).join(' ')}`);
      const abs = resolve(media);
      mediaSpec = { url: pathToFileURL(abs).href, mimeType: type, relativeUrl: `./${relative(dirname(resolve(o.out as string)), abs).split(/[\\/]/).map(encodeURIComponent).join('/')}`, timeOriginMs: (o['media-offset-ms'] as number | undefined) ?? null };
    }
    const file = positionals[0]!;
    const trace = readTraceArg(file);
    out = new AtomicFile(o.out as string);
    const sink = out;
    for (const sig of ['SIGINT', 'SIGTERM'] as const) process.once(sig, () => { sink.abort(); process.exit(130); });
    let summary: string;
    if (format === 'eaf') {
      const known = sceneNames().includes(trace.scene);
      const ex = traceToEaf(trace, { camera: known ? (getScene(trace.scene).camera ?? null) : null, media: mediaSpec });
      for (const p of eafParts(ex.doc)) out.write(p);
      summary = `${ex.subjects} subjects, ${ex.annotations} annotations${ex.droppedZeroLength ? `, ${ex.droppedZeroLength} gazes under 1 ms left out` : ''}`;
      for (const n of ex.notes) process.stderr.write(`export: note: ${n}\n`);
      if (!known) process.stderr.write(`export: note: scene "${trace.scene}" is not known here: no camera position\n`);
    } else if (format === 'csv') {
      for (const p of gazesCsvParts(trace.gazes)) out.write(p);
      summary = `${trace.gazes.length} gazes`;
    } else {
      for (const p of gazesBmlParts(trace.gazes, { tracks: trace.tracks.subjects, limits: trace.config.realisation, scene: trace.scene, seed: trace.seed })) out.write(p);
      summary = `${trace.gazes.length} gazes`;
    }
    out.commit();
    process.stderr.write(`export: wrote ${o.out} (${format}, ${(out.size / 1e6).toFixed(2)} MB): ${summary}\n`);
    return 0;
  } catch (e) {
    out?.abort();
    if (e instanceof UsageError) {
      process.stderr.write(`export: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    process.stderr.write(`export: failed: ${e instanceof Error ? (e.stack ?? e.message) : String(e)}\n`);
    return 1;
  }
}

process.exitCode = main(process.argv.slice(2));
