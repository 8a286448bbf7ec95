import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { allowedValues, TIER_TYPE } from '../../src/eaf/annotation-scheme';
import { readEaf } from '../../src/eaf/eaf-reader';
import { eafText } from '../../src/eaf/eaf-writer';
import { schemeTemplate } from '../../src/eaf/scheme-template';
import { eafFormatProblems } from './eaf-format-rules';

describe('the ELAN templates of the scheme (data/annotation/*.etf)', () => {
  for (const situation of ['waiting', 'walking'] as const) {
    const file = join(__dirname, '..', '..', 'data', 'annotation', `idle-gaze-${situation}.etf`);
    it(`idle-gaze-${situation}.etf is up to date (regenerate: npm run templates) and follows the EAF 3.0 format`, () => {
      const text = readFileSync(file, 'utf8');
      expect(text).toBe(eafText(schemeTemplate(situation)));
      expect(eafFormatProblems(text)).toEqual([]);
    });
    it(`idle-gaze-${situation}.etf holds the scheme's vocabularies and one subject's tiers`, () => {
      const d = readEaf(readFileSync(file, 'utf8'));
      const gaze = d.vocabularies.find((v) => v.id === 'gaze-target')!;
      expect(new Set(gaze.entries.map((e) => e.value))).toEqual(allowedValues(TIER_TYPE.gazeTarget, situation));
      expect(d.tiers.every((t) => t.participant === 'S1' && t.annotations.length === 0)).toBe(true);
      expect(d.tiers.some((t) => t.linguisticType === TIER_TYPE.potentialTarget)).toBe(situation === 'waiting');
      expect(d.properties).toContainEqual(['idle-gaze:situation', situation]);
    });
  }
});
