import { describe, expect, it } from 'vitest';
import { PerceivedSet } from '../../../src/sim/attention/potential-targets';
import { chooseTarget, emptyChoice } from '../../../src/sim/decision/choose-target';
import { DecisionTable } from '../../../src/sim/decision/decision-table';
import { drawDuration, SkewedRng } from '../../../src/sim/decision/draw-duration';
import { chooseFallback } from '../../../src/sim/decision/fallback';
import { neutralProfile } from '../../../src/sim/decision/profile';
import { interrupts } from '../../../src/sim/decision/watchfulness';
import { STRATA_BLOCK, StratifiedDraws, StratifiedRng } from '../../../src/sim/decision/stratified-draws';
import { configWith } from '../../../src/sim/config/defaults';
import { RngStreams } from '../../../src/sim/random/rng-streams';
import { Kind } from '../../../src/sim/world/entity-kind';

const B = STRATA_BLOCK;

/** Kolmogorov-Smirnov statistic D of samples against uniform [0, 1). */
function ksUniform(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  let d = 0;
  for (let i = 0; i < n; i++) d = Math.max(d, (i + 1) / n - s[i]!, s[i]! - i / n);
  return d;
}

/** Pearson's chi-square statistic of counts in `bins` equal bins of [0, 1) against uniform. */
function chiSquareUniform(xs: number[], bins: number): number {
  const obs = new Array<number>(bins).fill(0);
  for (const x of xs) obs[Math.floor(x * bins)]!++;
  const e = xs.length / bins;
  return obs.reduce((a, o) => a + (o - e) ** 2 / e, 0);
}

describe('stratified decision draws (shuffle bag): exact marginals, balanced blocks', () => {
  it('every draw is uniform on [0, 1): pooled KS, and chi-square of each position within the block', () => {
    const draws = new StratifiedDraws(new RngStreams(11).stream('test:strata'), 3);
    const pooled: number[] = [];
    const byPos: number[][] = Array.from({ length: B }, () => []);
    // Interleave three keys irregularly: key 0 every draw, key 1 every 3rd, key 2 every 7th.
    let n0 = 0;
    for (let k = 0; k < 160000; k++) {
      const u = draws.draw(0);
      pooled.push(u);
      byPos[n0++ % B]!.push(u);
      if (k % 3 === 0) pooled.push(draws.draw(1));
      if (k % 7 === 0) pooled.push(draws.draw(2));
      expect(u >= 0 && u < 1).toBe(true);
    }
    // KS at alpha = 0.001: critical value 1.949 / sqrt(n) (asymptotic Kolmogorov distribution).
    expect(ksUniform(pooled)).toBeLessThan(1.949 / Math.sqrt(pooled.length));
    // The j-th draw of a block alone (20,000 draws each) must be uniform too, not only the pool:
    // 20 bins, 19 degrees of freedom, critical value 43.82 at alpha = 0.001 (chi-square table).
    // Bonferroni over the 8 positions would allow more; the plain value is the stricter test.
    for (let j = 0; j < B; j++) expect(chiSquareUniform(byPos[j]!, 20)).toBeLessThan(43.82);
  });

  it('each complete block of a key hits each of its B strata exactly once', () => {
    const draws = new StratifiedDraws(new RngStreams(5).stream('test:strata'), 2);
    for (let block = 0; block < 500; block++) {
      const seen = [new Array<number>(B).fill(0), new Array<number>(B).fill(0)];
      for (let j = 0; j < B; j++) {
        seen[0]![Math.floor(draws.draw(0) * B)]!++;
        seen[1]![Math.floor(draws.draw(1) * B)]!++;
      }
      expect(seen[0]).toEqual(new Array<number>(B).fill(1));
      expect(seen[1]).toEqual(new Array<number>(B).fill(1));
    }
  });

  it('a run of n look decisions realises the look share far more closely than independent draws', () => {
    // 30 looks at p = 0.3 per run, 2000 runs: independent draws give sd sqrt(30 p (1-p)) = 2.5 looks;
    // stratified leaves per complete block only the stratum holding p (a Bernoulli of 8p - 2 = 0.4,
    // variance 0.24) plus the last, incomplete block's spread: sd about 1.1 looks.
    const p = 0.3;
    const n = 30;
    const strat = new StratifiedDraws(new RngStreams(3).stream('test:strata'), 2000);
    const ind = new RngStreams(3).stream('test:independent');
    let vs = 0;
    let vi = 0;
    for (let run = 0; run < 2000; run++) {
      let cs = 0;
      let ci = 0;
      for (let k = 0; k < n; k++) {
        if (strat.draw(run) < p) cs++;
        if (ind.next() < p) ci++;
      }
      vs += (cs - n * p) ** 2;
      vi += (ci - n * p) ** 2;
    }
    const sdS = Math.sqrt(vs / 2000);
    const sdI = Math.sqrt(vi / 2000);
    expect(sdI).toBeGreaterThan(2.2);
    expect(sdS).toBeLessThan(1.25);
  });

  it('StratifiedRng without draws is its shadow stream; with draws it advances the shadow once per draw', () => {
    const a = new RngStreams(9).stream('agent:1:decide');
    const b = new RngStreams(9).stream('agent:1:decide');
    const v = new StratifiedRng();
    v.shadow = a;
    for (let k = 0; k < 50; k++) expect(v.next()).toBe(b.next());
    v.draws = new StratifiedDraws(new RngStreams(9).stream('decisions:strata'), 1);
    for (let k = 0; k < 50; k++) v.next();
    for (let k = 0; k < 50; k++) b.next();
    expect(a.next()).toBe(b.next());
  });

  it('independent sampling reproduces the old draws: chooseTarget and drawDuration as with the bare stream', () => {
    const cfg = configWith({});
    const table = new DecisionTable('walking', cfg);
    const set = new PerceivedSet(4);
    const kinds = [Kind.person, Kind.person, Kind.shop, Kind.car, Kind.lamp];
    for (let t = 0; t < 5; t++) {
      const i = set.push(t, t + 100, kinds[t]!, 2, 1, 1, 2, 2, 0, 0);
      set.type[i] = t;
      set.potential[i] = 1;
      set.eligible[i] = 1;
    }
    const prof = neutralProfile();
    const old = new RngStreams(4).stream('agent:3:decide');
    const now = new RngStreams(4).stream('agent:3:decide');
    const look = new StratifiedRng();
    const dur = new StratifiedRng();
    const sk = new SkewedRng();
    const o1 = emptyChoice();
    const o2 = emptyChoice();
    for (let k = 0; k < 2000; k++) {
      chooseTarget(set, table, prof, old, o1);
      chooseTarget(set, table, prof, now, o2, look);
      expect(o2).toEqual(o1);
      const t = set.type[o1.index]!;
      dur.shadow = now;
      dur.key = 10 + t;
      const d1 = drawDuration(old, table.minS[t]!, table.maxS[t]!, table.avgS[t]!, 'triangular', 1.5, sk);
      const d2 = drawDuration(dur, table.minS[t]!, table.maxS[t]!, table.avgS[t]!, 'triangular', 1.5, sk);
      expect(d2).toBe(d1);
    }
  });

  it('stratified look draws keep the look share and leave the pick sequence of the subject stream unchanged', () => {
    const cfg = configWith({});
    const table = new DecisionTable('walking', cfg);
    const set = new PerceivedSet(4);
    const i = set.push(0, 100, Kind.shop, 2, 1, 1, 2, 2, 0, 0);
    set.type[i] = 2;
    set.potential[i] = 1;
    set.eligible[i] = 1;
    const prof = neutralProfile();
    const look = new StratifiedRng();
    look.draws = new StratifiedDraws(new RngStreams(4).stream('decisions:strata'), 5);
    const rng = new RngStreams(4).stream('agent:3:decide');
    const ref = new RngStreams(4).stream('agent:3:decide');
    const out = emptyChoice();
    let looks = 0;
    const n = B * 100;
    for (let k = 0; k < n; k++) {
      chooseTarget(set, table, prof, rng, out, look);
      if (out.looked) looks++;
      ref.next(); // the pick
      ref.next(); // the (shadowed) look
    }
    expect(rng.next()).toBe(ref.next());
    // 100 complete blocks: each block has floor(8 p) or ceil(8 p) looks.
    const p = table.look[2]!;
    expect(looks).toBeGreaterThanOrEqual(100 * Math.floor(B * p));
    expect(looks).toBeLessThanOrEqual(100 * Math.ceil(B * p));
    expect(Math.abs(looks / n - p)).toBeLessThan(1 / B);
  });

  it('fallback direction: independent is the bare stream; stratified meets groundOnDecline per block and advances the stream the same', () => {
    const f = configWith({}).walking.fallback;
    const old = new RngStreams(8).stream('agent:2:decide');
    const now = new RngStreams(8).stream('agent:2:decide');
    const plain = new StratifiedRng();
    for (let k = 0; k < 2000; k++) expect(chooseFallback(now, f, k % 3 === 0, plain, 4)).toBe(chooseFallback(old, f, k % 3 === 0));
    const strat = new StratifiedRng();
    strat.draws = new StratifiedDraws(new RngStreams(8).stream('decisions:strata'), 6);
    let ground = 0;
    const n = B * 50;
    for (let k = 0; k < n; k++) {
      chooseFallback(now, f, true, strat, 4);
      old.next(); // the ground-on-decline draw
      if (strat.key === 4) ground++; // the pick (key 5) is drawn only when the ground was not taken
      else old.next();
    }
    expect(now.next()).toBe(old.next());
    const p = f.groundOnDecline;
    expect(ground).toBeGreaterThanOrEqual(50 * Math.floor(B * p));
    expect(ground).toBeLessThanOrEqual(50 * Math.ceil(B * p));
  });

  it('watchfulness interrupt: independent is the bare stream; stratified meets interruptProbability per block and advances the stream the same', () => {
    const w = { ...configWith({}).watchfulness, interruptProbability: 0.3 };
    const old = new RngStreams(9).stream('agent:3:decide');
    const now = new RngStreams(9).stream('agent:3:decide');
    const plain = new StratifiedRng();
    plain.shadow = now;
    for (let k = 0; k < 2000; k++) expect(interrupts(plain, 5, w)).toBe(interrupts(old, 5, w));
    const strat = new StratifiedRng();
    strat.shadow = now;
    strat.draws = new StratifiedDraws(new RngStreams(9).stream('decisions:strata'), 1);
    let cuts = 0;
    for (let k = 0; k < B * 50; k++) {
      if (interrupts(strat, 5, w)) cuts++;
      old.next();
    }
    expect(now.next()).toBe(old.next());
    // Each complete block of B draws has floor(B p) or ceil(B p) draws below p.
    expect(cuts).toBeGreaterThanOrEqual(50 * Math.floor(B * w.interruptProbability));
    expect(cuts).toBeLessThanOrEqual(50 * Math.ceil(B * w.interruptProbability));
    // Before minGazeS nothing interrupts and nothing is drawn.
    expect(interrupts(strat, w.minGazeS / 2, w)).toBe(false);
    expect(now.next()).toBe(old.next());
  });
});
