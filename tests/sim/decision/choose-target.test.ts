import { describe, expect, it } from 'vitest';
import { PerceivedSet } from '../../../src/sim/attention/potential-targets';
import { chooseTarget, choiceWeights, emptyChoice, lookProbability } from '../../../src/sim/decision/choose-target';
import { dpow } from '../../../src/sim/decision/det-pow';
import { DecisionTable } from '../../../src/sim/decision/decision-table';
import { neutralProfile } from '../../../src/sim/decision/profile';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { Kind } from '../../../src/sim/world/entity-kind';

/** A set of eligible potential targets: `counts[t]` entries of walking type t (kinds chosen to match). */
function walkingSet(counts: number[]): PerceivedSet {
  const kinds = [Kind.person, Kind.person, Kind.shop, Kind.car, Kind.lamp];
  const set = new PerceivedSet(4);
  let slot = 0;
  counts.forEach((n, t) => {
    for (let k = 0; k < n; k++) {
      const i = set.push(slot, slot + 100, kinds[t]!, 2, 1, 1, 2, 2, 0, 0);
      set.type[i] = t;
      set.potential[i] = 1;
      set.eligible[i] = 1;
      slot++;
    }
  });
  return set;
}

/** Pearson's chi-square statistic of observed counts against expected probabilities. */
function chiSquare(observed: number[], probs: number[], n: number): number {
  let x2 = 0;
  for (let i = 0; i < observed.length; i++) {
    const e = probs[i]! * n;
    x2 += (observed[i]! - e) ** 2 / e;
  }
  return x2;
}

describe('decision step: choice by Choice Probability, then Look Probability (paper, Section 4)', () => {
  const cfg = configWith({});
  const table = new DecisionTable('walking', cfg);
  const profile = neutralProfile();

  it('over many decisions the chosen TYPES follow the choice probabilities normalised over the types present', () => {
    // 2 same gender, 3 opposite gender, 6 shops, 1 car, 4 other: unequal counts, so a per-entity
    // weighting would fail this test; the paper's per-type Choice Probability passes it.
    const counts = [2, 3, 6, 1, 4];
    const set = walkingSet(counts);
    const rng = new RngStreams(7).stream('test:choice');
    const out = emptyChoice();
    const n = 20000;
    const observed = [0, 0, 0, 0, 0];
    for (let k = 0; k < n; k++) {
      chooseTarget(set, table, profile, rng, out);
      observed[set.type[out.index]!]!++;
    }
    const choice = [0.03, 0.05, 0.13, 0.09, 0.13]; // data/defaults.json walking.table.*.choice
    const sum = choice.reduce((a, b) => a + b, 0);
    const probs = choice.map((c) => c / sum);
    // Chi-square with 5 - 1 = 4 degrees of freedom; critical value at alpha = 0.001 is 18.467
    // (standard chi-square table), so a correct sampler fails this test once in a thousand seeds.
    expect(chiSquare(observed, probs, n)).toBeLessThan(18.467);
  });

  it('within a type every candidate is equally likely (chi-square, 5 dof, alpha 0.001: 20.515)', () => {
    const set = walkingSet([0, 0, 6, 0, 0]);
    const rng = new RngStreams(8).stream('test:within');
    const out = emptyChoice();
    const n = 12000;
    const observed = [0, 0, 0, 0, 0, 0];
    for (let k = 0; k < n; k++) observed[chooseTarget(set, table, profile, rng, out).index]!++;
    expect(chiSquare(observed, Array(6).fill(1 / 6), n)).toBeLessThan(20.515);
  });

  it('the look rate follows the look probability (binomial bound)', () => {
    const look = 0.35;
    const t = new DecisionTable('walking', configWith({ walking: { table: { shops: { look } } } }));
    const set = walkingSet([0, 0, 3, 0, 0]);
    const rng = new RngStreams(9).stream('test:look');
    const out = emptyChoice();
    const n = 20000;
    let looked = 0;
    for (let k = 0; k < n; k++) if (chooseTarget(set, t, profile, rng, out).looked) looked++;
    // 4 standard deviations of a binomial(n, p) proportion: sqrt(p (1 - p) / n) = 0.00337, bound 0.0135.
    const bound = 4 * Math.sqrt((look * (1 - look)) / n);
    expect(Math.abs(looked / n - look)).toBeLessThan(bound);
    expect(out.lookP).toBe(look);
  });

  it('choiceP is the normalised choice probability of the picked target', () => {
    const set = walkingSet([1, 0, 2, 0, 0]);
    const out = chooseTarget(set, table, profile, new RngStreams(1).stream('x'), emptyChoice());
    const pShopEach = 0.13 / 2 / (0.03 + 0.13);
    const pPerson = 0.03 / (0.03 + 0.13);
    expect(out.choiceP).toBeCloseTo(set.type[out.index] === 0 ? pPerson : pShopEach, 12);
  });

  it('entries that are not eligible (for example in memory) are never picked; nothing eligible: no pick, no draw', () => {
    const set = walkingSet([0, 0, 3, 0, 0]);
    set.eligible[1] = 0;
    const rng = new RngStreams(3).stream('x');
    const out = emptyChoice();
    for (let k = 0; k < 2000; k++) expect(chooseTarget(set, table, profile, rng, out).index).not.toBe(1);
    set.eligible[0] = 0;
    set.eligible[2] = 0;
    let draws = 0;
    const counting = { next: () => { draws++; return 0.5; } };
    expect(chooseTarget(set, table, profile, counting, out).index).toBe(-1);
    expect(out.looked).toBe(false);
    expect(draws).toBe(0);
  });

  it('a type with choice probability 0 is never chosen', () => {
    const t = new DecisionTable('walking', configWith({ walking: { table: { cars: { choice: 0 } } } }));
    const set = walkingSet([0, 0, 1, 5, 0]);
    const rng = new RngStreams(4).stream('x');
    const out = emptyChoice();
    for (let k = 0; k < 2000; k++) expect(set.type[chooseTarget(set, t, profile, rng, out).index]).toBe(2);
  });

  it('profile biases: personChoiceScale and preferences multiply the weights; personLookScale scales people\'s look (capped at 1)', () => {
    const set = walkingSet([1, 0, 1, 0, 0]);
    const biased = { ...neutralProfile(), personChoiceScale: (3 * 0.13) / 0.03 }; // person weight 0.03 x 13 = 3x the shop's 0.13
    const rng = new RngStreams(5).stream('x');
    const out = emptyChoice();
    const n = 8000;
    let persons = 0;
    for (let k = 0; k < n; k++) if (chooseTarget(set, table, biased, rng, out).index === 0) persons++;
    expect(Math.abs(persons / n - 0.75)).toBeLessThan(4 * Math.sqrt((0.75 * 0.25) / n));
    const pref = neutralProfile();
    pref.preference[Kind.shop] = 0;
    for (let k = 0; k < 200; k++) expect(chooseTarget(set, table, pref, rng, out).index).toBe(0);
    const extro = { ...neutralProfile(), personLookScale: 2 };
    expect(lookProbability(set, 0, table, extro)).toBe(1); // 0.8 x 2 capped at 1
    expect(lookProbability(set, 1, table, extro)).toBe(0.8); // objects are not scaled
  });

  it('choice sharpness above 1 narrows the set picked from; below 1 spreads it', () => {
    const set = walkingSet([1, 1, 1, 1, 1]);
    const n = 6000;
    const share = (sharpness: number): number => {
      const rng = new RngStreams(6).stream('x');
      const out = emptyChoice();
      let top = 0;
      for (let k = 0; k < n; k++) {
        const t = set.type[chooseTarget(set, table, { ...neutralProfile(), choiceSharpness: sharpness }, rng, out).index]!;
        if (t === 2 || t === 4) top++; // the two types with the highest choice (0.13)
      }
      return top / n;
    };
    const plain = share(1);
    expect(Math.abs(plain - 0.26 / 0.43)).toBeLessThan(4 * Math.sqrt(0.6 * 0.4 / n));
    expect(share(2)).toBeGreaterThan(plain + 0.1);
    expect(share(0.5)).toBeLessThan(plain - 0.05);
  });

  it('choiceWeights (memoised per type and kind within a call) equals the formula entry by entry', () => {
    // Several entries per (type, kind), kinds mixed within the "other" type, some not eligible.
    const set = walkingSet([3, 2, 4, 2, 5]);
    set.kind[set.count - 1] = Kind.bench;
    set.kind[set.count - 2] = Kind.sign;
    set.eligible[1] = 0;
    set.eligible[7] = 0;
    const prof = { ...neutralProfile(), choiceSharpness: 0.7, personChoiceScale: 1.3 };
    prof.preference = Float64Array.from(prof.preference, (_, k) => 0.5 + k * 0.1);
    const total = choiceWeights(set, table, prof);
    const counts = new Map<number, number>();
    for (let i = 0; i < set.count; i++) if (set.eligible[i] === 1) counts.set(set.type[i]!, (counts.get(set.type[i]!) ?? 0) + 1);
    let sum = 0;
    for (let i = 0; i < set.count; i++) {
      const t = set.type[i]!;
      const k = set.kind[i]!;
      const raw = (table.choice[t]! * prof.preference[k]! * (k === Kind.person ? prof.personChoiceScale : 1)) / (counts.get(t) ?? 1);
      const want = set.eligible[i] === 1 && raw > 0 ? dpow(raw, prof.choiceSharpness) : 0;
      expect(set.weight[i]).toBe(want);
      sum += want;
    }
    expect(total).toBe(sum);
    // A second call with another profile is not served from the first call's memo.
    choiceWeights(set, table, { ...prof, choiceSharpness: 2 });
    // Type 0 has three entries, one not eligible: divided by 2.
    expect(set.weight[0]).toBe(dpow((table.choice[0]! * prof.preference[Kind.person]! * 1.3) / 2, 2));
  });
});
