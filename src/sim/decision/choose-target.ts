import type { PerceivedSet } from '../attention/potential-targets';
import { pickWeighted, type Rng } from '../random/rng-streams';
import { Kind } from '../world/entity-kind';
import type { DecisionTable } from './decision-table';
import type { ChoiceProfile } from './profile';
import { dpow } from './det-pow';
import type { StratifiedRng } from './stratified-draws';

const PERSON = Kind.person;
const dpowL = dpow;

/** Outcome of one decision step (reused object; see chooseTarget). */
export interface ChoiceResult {
  /** Index in the PerceivedSet of the picked target, -1 if none could be picked. */
  index: number;
  /** Normalised choice probability of the picked target among the eligible ones. */
  choiceP: number;
  /** Look probability applied to the picked target. */
  lookP: number;
  /** True if the subject looks at it; false if the look was declined (or nothing was picked). */
  looked: boolean;
}

export function emptyChoice(): ChoiceResult {
  return { index: -1, choiceP: 0, lookP: 0, looked: false };
}

const typeCounts = new Float64Array(32);
/**
 * Memo of the sharpened weight per (type, kind) within one choiceWeights call: entries of one type
 * and kind share their weight, so dpow (a log and an exp) runs once per pair, not per entry.
 * Valid where memoStamp equals the call's stamp. The last cell, SCRATCH, holds the weight of a
 * kind beyond the memo, recomputed per entry. Every weight goes through this array: a weight that
 * came straight from the dpow call would make V8 box each entry's number (about 60 KB per step at
 * 10,000 people).
 */
const MEMO_KINDS = 32;
const SCRATCH = 32 * MEMO_KINDS;
const memoWeight = new Float64Array(SCRATCH + 1);
const memoStamp = new Int32Array(SCRATCH + 1);
let stamp = 0;

/**
 * Fills `set.weight` with the choice weight of every eligible entry (`set.eligible[i] === 1`,
 * `set.type[i]` filled) and returns their sum. The Choice Probability is per target TYPE,
 * normalised over the types present (MODEL.md): a candidate's weight is
 *   (choice[type] x personChoiceScale if a person x preference[kind] / eligible count of its type) ^ choiceSharpness,
 * so with a neutral profile the chosen types follow the table's choice values exactly and the
 * candidates within a type are equally likely.
 */
export function choiceWeights(set: PerceivedSet, table: DecisionTable, profile: ChoiceProfile): number {
  const nt = table.size;
  for (let t = 0; t < nt; t++) typeCounts[t] = 0;
  const eligible = set.eligible;
  const type = set.type;
  const kind = set.kind;
  const weight = set.weight;
  const n = set.count;
  for (let i = 0; i < n; i++) if (eligible[i] === 1) typeCounts[type[i]!]!++;
  // A new stamp invalidates the memo (wraps after 2^31 calls: clear it then).
  if (++stamp === 0x7fffffff) {
    memoStamp.fill(0);
    stamp = 1;
  }
  const st = stamp;
  let total = 0;
  const sharp = profile.choiceSharpness;
  for (let i = 0; i < n; i++) {
    let w = 0;
    if (eligible[i] === 1) {
      const t = type[i]!;
      const k = kind[i]!;
      const m = k < MEMO_KINDS ? t * MEMO_KINDS + k : SCRATCH;
      if (m === SCRATCH || memoStamp[m] !== st) {
        const base = (table.choice[t]! * profile.preference[k]! * (k === PERSON ? profile.personChoiceScale : 1)) / typeCounts[t]!;
        memoWeight[m] = base > 0 ? dpowL(base, sharp) : 0;
        if (m !== SCRATCH) memoStamp[m] = st;
      }
      w = memoWeight[m]!;
    }
    weight[i] = w;
    total += w;
  }
  return total;
}

/** Look Probability of an entry: the table's look value, times personLookScale for people, capped at 1. */
export function lookProbability(set: PerceivedSet, i: number, table: DecisionTable, profile: ChoiceProfile): number {
  const l = table.look[set.type[i]!]! * (set.kind[i] === PERSON ? profile.personLookScale : 1);
  return l > 1 ? 1 : l;
}

/**
 * The paper's decision step (Section 4): pick a single target among the eligible potential
 * targets by choice probability (one draw), then look at it or not by its look probability
 * (a second draw). Writes the outcome to `out` and returns it. No draw if nothing is eligible.
 * `look`, if given, supplies the look draw instead: its key is set to the picked target's type and
 * its shadow to `rng` (so `rng` advances the same either way; see StratifiedRng).
 */
export function chooseTarget(set: PerceivedSet, table: DecisionTable, profile: ChoiceProfile, rng: Rng, out: ChoiceResult, look: StratifiedRng | null = null): ChoiceResult {
  out.index = -1;
  out.choiceP = 0;
  out.lookP = 0;
  out.looked = false;
  const total = choiceWeights(set, table, profile);
  if (!(total > 0)) return out;
  const i = pickWeighted(rng, set.weight, set.count);
  if (i < 0) return out;
  out.index = i;
  out.choiceP = set.weight[i]! / total;
  out.lookP = lookProbability(set, i, table, profile);
  if (look === null) out.looked = rng.next() < out.lookP;
  else {
    look.shadow = rng;
    look.key = set.type[i]!;
    out.looked = look.next() < out.lookP;
  }
  return out;
}
