import { EafError, readEaf } from '../eaf/eaf-reader';
import { observationsFromEaf, type EafObservation, type ObserveOptions } from './eaf-observations';
import { isObservedTablesJson, parseObservedTables, ObservedTablesError } from './observed-tables';

/**
 * An observations file's text, in either form: an ELAN file of the annotation scheme (.eaf) or an
 * observed-tables JSON (what `npm run observe --json` writes, like data/paper/*.json). Works in
 * node and in the browser. Throws an Error naming the file and what is wrong (EafError,
 * ObservationError, ObservedTablesError); nothing is half-read.
 */
export function observationsFromText(fileName: string, text: string, options: ObserveOptions = {}): EafObservation {
  const head = text.replace(/^\uFEFF/, '').trimStart();
  if (head.startsWith('<')) {
    let doc;
    try {
      doc = readEaf(text);
    } catch (e) {
      if (e instanceof EafError) throw new EafError(`${fileName}: ${e.message}`);
      throw e;
    }
    return observationsFromEaf([{ name: fileName, doc }], options);
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new ObservedTablesError([`${fileName}: neither an ELAN file (XML) nor JSON (${e instanceof Error ? e.message : String(e)})`]);
  }
  if (!isObservedTablesJson(json)) {
    const f = json !== null && typeof json === 'object' ? (json as { format?: unknown }).format : undefined;
    throw new ObservedTablesError([`${fileName}: format ${JSON.stringify(f ?? null)}; expected "idle-gaze-observations" (an observed-tables file, as npm run observe --json writes) or an ELAN .eaf file`]);
  }
  try {
    return { observed: parseObservedTables(json), ignoredTiers: [], durations: {} };
  } catch (e) {
    if (e instanceof ObservedTablesError) throw new ObservedTablesError(e.issues.map((i) => `${fileName}: ${i}`));
    throw e;
  }
}
