import { describe, expect, it } from 'vitest';
import { validateTrace } from '../../src/trace/validate-trace';
import { syntheticTrace } from './synthetic-trace';

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- tests break traces on purpose, anywhere
type Loose = Record<string, any>;

/** Applies `mutate` to a copy of the synthetic trace and returns the validation's issues. */
function issuesAfter(mutate: (t: Loose) => void) {
  const t = JSON.parse(JSON.stringify(syntheticTrace()));
  mutate(t);
  const r = validateTrace(t);
  return r.ok ? [] : r.issues;
}

describe('validateTrace', () => {
  it('accepts the synthetic trace', () => {
    expect(validateTrace(syntheticTrace()).ok).toBe(true);
  });

  const cases: [string, (t: Loose) => void, string, RegExp][] = [
    ['wrong format name', (t) => { t.format = 'other'; }, 'format', /expected "idle-gaze-trace"|Invalid input/],
    ['unknown version', (t) => { t.version = 2; }, 'version', /got 2/],
    ['missing gazes', (t) => { delete t.gazes; }, 'gazes', /got missing/],
    ['gaze ending before it starts', (t) => { t.gazes[1].end = -1; }, 'gazes[1].end', /got -1/],
    ['gaze end before start', (t) => { t.gazes[2].end = 1; }, 'gazes[2].end', /before start 1.5 s/],
    ['unknown gaze direction', (t) => { t.gazes[0].direction = 'up'; }, 'gazes[0].direction', /got "up"/],
    ['wrong type for distance', (t) => { t.gazes[1].distanceM = '4'; }, 'gazes[1].distanceM', /got "4"/],
    ['probability above 1', (t) => { t.gazes[1].lookP = 1.5; }, 'gazes[1].lookP', /got 1.5/],
    ['unknown field', (t) => { t.gazes[0].extra = 1; }, 'gazes[0]', /extra/],
    ['bad blink cause', (t) => { t.blinks[0].cause = 'sneeze'; }, 'blinks[0].cause', /got "sneeze"/],
    ['track columns of unequal length', (t) => { t.tracks.subjects[0].lid.pop(); }, 'tracks.subjects[0].lid', /2 samples, t has 3/],
    ['track times not increasing', (t) => { t.tracks.subjects[1].t[2] = 0.5; }, 'tracks.subjects[1].t[2]', /does not increase/],
    ['bad configuration inside', (t) => { t.config.walking.table.cars.look = 2; }, 'config.walking.table.cars.look', /got 2/],
    ['seed not the configuration seed', (t) => { t.seed = 99; }, 'seed', /got 99; expected the configuration's seed 1/],
    ['gaze of an unknown person', (t) => { t.gazes[0].agent = 42; }, 'gazes[0].agent', /the uid of a person/],
  ];
  for (const [name, mutate, path, msg] of cases) {
    it(`rejects ${name}, naming ${path}`, () => {
      const issues = issuesAfter(mutate);
      const hit = issues.find((i) => i.path === path);
      expect(hit, JSON.stringify(issues)).toBeDefined();
      expect(hit!.message.startsWith(`${path}: `)).toBe(true);
      expect(hit!.message).toMatch(msg);
    });
  }

  it('rejects a non-object', () => {
    const r = validateTrace('trace');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0]!.path).toBe('(root)');
  });
});
