import { eafParts } from '../eaf/eaf-writer';
import { traceToEaf } from '../eaf/trace-to-eaf';
import type { SimConfig } from '../sim/config/config-schema';
import { getScene, sceneNames } from '../sim/scene/scene-registry';
import type { Trace } from '../trace/trace-format';
import { buildChunkedBlob } from './chunked-blob';
import { configFileText } from './config-file';
import { gazesBmlParts } from './gazes-bml';
import { gazesCsvParts } from './gazes-csv';
import { traceJsonParts } from './trace-json-parts';

/** What can be exported, with file suffix and MIME type. */
export const EXPORT_KINDS = {
  config: { suffix: '.config.json', type: 'application/json' },
  trace: { suffix: '.trace.json', type: 'application/json' },
  csv: { suffix: '.gazes.csv', type: 'text/csv' },
  bml: { suffix: '.gazes.bml.xml', type: 'application/xml' },
  eaf: { suffix: '.eaf', type: 'application/xml' },
} as const;
export type ExportKind = keyof typeof EXPORT_KINDS;

/** The configuration file as a Blob. */
export function configBlob(cfg: SimConfig): Blob {
  return new Blob([configFileText(cfg)], { type: EXPORT_KINDS.config.type });
}

/**
 * The Blob of a trace export, built in chunks without freezing the page: the trace's canonical
 * JSON (format idle-gaze-trace, schema data/schema/trace.schema.json), its gazes as CSV, its
 * gazes as BML 1.0 (with the tracks for offset angles and the realisation limits of its
 * configuration), or the run as an ELAN EAF 3.0 file of the annotation scheme
 * (docs/annotation-scheme.md; torso coded relative to the scene's camera).
 */
export function traceExportBlob(kind: Exclude<ExportKind, 'config'>, trace: Trace, onProgress?: (pieces: number) => void): Promise<Blob> {
  const type = EXPORT_KINDS[kind].type;
  switch (kind) {
    case 'trace':
      return buildChunkedBlob(traceJsonParts(trace), { type, onProgress });
    case 'csv':
      return buildChunkedBlob(gazesCsvParts(trace.gazes), { type, onProgress });
    case 'bml':
      return buildChunkedBlob(
        gazesBmlParts(trace.gazes, { tracks: trace.tracks.subjects, limits: trace.config.realisation, scene: trace.scene, seed: trace.seed }),
        { type, onProgress },
      );
    case 'eaf': {
      const camera = sceneNames().includes(trace.scene) ? (getScene(trace.scene).camera ?? null) : null;
      return buildChunkedBlob(eafParts(traceToEaf(trace, { camera }).doc), { type, onProgress });
    }
  }
}
