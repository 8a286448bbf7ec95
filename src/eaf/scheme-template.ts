import { LINGUISTIC_TYPES, SCHEME_PROPERTY, TIER_TYPE, tierId, vocabularies, type Situation } from './annotation-scheme';
import type { EafDocument, EafTier } from './eaf-document';

/**
 * The ELAN template of the annotation scheme for one situation (data/annotation/idle-gaze-<situation>.etf):
 * the linguistic types with their controlled vocabularies and one subject's empty tiers
 * (participant S1), which ELAN copies for further subjects (Tier > Add Participant, or
 * Tier > Copy Tier). An ELAN template is an EAF document without time slots or annotations.
 */
export function schemeTemplate(situation: Situation): EafDocument {
  const types = LINGUISTIC_TYPES.filter((l) => l.situations.includes(situation));
  const participant = 'S1';
  const tiers: EafTier[] = types.map((l) => ({
    id: tierId(l.id, participant),
    linguisticType: l.id,
    participant,
    annotator: null,
    parent: l.id === TIER_TYPE.gazeTargetId ? tierId(TIER_TYPE.gazeTarget, participant) : null,
    annotations: [],
  }));
  return {
    format: '3.0',
    author: 'Idle Gaze Sandbox annotation scheme (docs/annotation-scheme.md)',
    date: '1970-01-01T00:00:00Z',
    media: [],
    properties: [[SCHEME_PROPERTY.situation, situation]],
    timeSlots: [],
    tiers,
    linguisticTypes: types.map((l) => ({ id: l.id, timeAlignable: !l.symbolicAssociation, constraints: l.symbolicAssociation ? 'Symbolic_Association' : null, graphicReferences: false, vocabulary: l.cv })),
    vocabularies: vocabularies(situation).map((v) => ({ id: v.id, description: v.description, entries: v.entries.map((e) => ({ id: `cve_${v.id}_${e.value}`, value: e.value, description: e.description })) })),
  };
}
