/**
 * An ELAN annotation document (EAF) as plain records: what src/eaf/eaf-writer.ts writes and
 * src/eaf/eaf-reader.ts reads (formats 2.7 to 3.0). Times are milliseconds, as EAF stores them;
 * element and attribute names follow ELAN's EAF schema (http://www.mpi.nl/tools/elan/EAFv3.0.xsd)
 * and its documentation, "EAF Annotation Format" (The Language Archive, MPI for Psycholinguistics).
 */

/** A point of the time line; `ms` null for an unaligned slot (ELAN allows them on dependent tiers). */
export interface EafTimeSlot {
  id: string;
  ms: number | null;
}

/** An annotation on a time-alignable tier: two time slots and a value (CVE_REF: the entry of its vocabulary). */
export interface EafAlignableAnnotation {
  kind: 'alignable';
  id: string;
  slot1: string;
  slot2: string;
  value: string;
  cveRef: string | null;
}

/** An annotation on a symbolic (referring) tier: it takes its time from the annotation it refers to. */
export interface EafRefAnnotation {
  kind: 'ref';
  id: string;
  ref: string;
  previous: string | null;
  value: string;
  cveRef: string | null;
}

export type EafAnnotation = EafAlignableAnnotation | EafRefAnnotation;

export interface EafTier {
  id: string;
  linguisticType: string;
  participant: string | null;
  annotator: string | null;
  parent: string | null;
  annotations: EafAnnotation[];
}

export interface EafLinguisticType {
  id: string;
  timeAlignable: boolean;
  /** A stereotype (Time_Subdivision, Symbolic_Subdivision, Symbolic_Association, Included_In), or null for an independent type. */
  constraints: string | null;
  graphicReferences: boolean;
  vocabulary: string | null;
}

export interface EafVocabularyEntry {
  id: string;
  value: string;
  description: string | null;
}

export interface EafVocabulary {
  id: string;
  description: string | null;
  entries: EafVocabularyEntry[];
}

/** A linked media file (MEDIA_DESCRIPTOR). */
export interface EafMedia {
  url: string;
  mimeType: string;
  relativeUrl: string | null;
  /** Milliseconds into the media at which the annotation time line starts. */
  timeOriginMs: number | null;
}

export interface EafDocument {
  /** The EAF format version (FORMAT, or VERSION when there is no FORMAT). */
  format: string;
  author: string;
  date: string;
  media: EafMedia[];
  properties: [string, string][];
  timeSlots: EafTimeSlot[];
  tiers: EafTier[];
  linguisticTypes: EafLinguisticType[];
  vocabularies: EafVocabulary[];
}

/** The four stereotypes ELAN defines (CONSTRAINT elements), with ELAN's descriptions. */
export const EAF_CONSTRAINTS: readonly { stereotype: string; description: string }[] = [
  { stereotype: 'Time_Subdivision', description: "Time subdivision of parent annotation's time interval, no time gaps allowed within this interval" },
  { stereotype: 'Symbolic_Subdivision', description: 'Symbolic subdivision of a parent annotation. Annotations refering to the same parent are ordered' },
  { stereotype: 'Symbolic_Association', description: '1-1 association with a parent annotation' },
  { stereotype: 'Included_In', description: "Time alignable annotations within the parent annotation's time interval, gaps are allowed" },
];
