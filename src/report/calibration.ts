import { ZONE_NAMES, type SimConfig } from '../sim/config/config-schema';
import { cloneJson } from '../sim/config/defaults';
import type { ObservedTables } from '../observe/observed-tables';
import { paperTable1, paperTable2, PAPER_STUDY1, PAPER_STUDY2, type Table2Row } from './paper-tables';
import type { Table1Result } from './table1-report';
import type { Table2Result } from './table2-report';
import { WALK_CATEGORIES, WALK_FALLBACKS, type StreetSources, type WalkCategory, type WalkFallback } from './street-sources';

/**
 * Calibration of the inputs the paper does not give, by damped multiplicative updates toward the
 * paper's tables (a fixed-point iteration: each measured share that is too low scales the inputs
 * that feed it up, and the other way round; mean durations scale the average of their draw).
 * Pure functions on a configuration; the driver (src/cli/calibrate.ts) measures and iterates.
 */

/** Multiplicative factor target/measured, clamped to [1/3, 3], raised to the damping `rate`. */
export function factor(target: number, measured: number, rate: number, eps = 1e-3): number {
  const f = (target + eps) / (measured + eps);
  return Math.min(3, Math.max(1 / 3, f)) ** rate;
}

const clamp = (v: number, lo: number, hi: number) => (v < lo ? lo : v > hi ? hi : v);
/** Rounds a calibrated input to 4 decimals (stable, readable files). */
const r4 = (v: number) => Math.round(v * 1e4) / 1e4;

/** The range of averages a triangular draw on [min, max] can have without clamping its mode. */
export function triangularAvgRange(minS: number, maxS: number): [number, number] {
  return [(2 * minS + maxS) / 3, (minS + 2 * maxS) / 3];
}

/** Scales values so that the largest is 1 (relative weights stay, every value stays a probability). */
function normaliseMax<K extends string>(o: Record<K, number>, keys: readonly K[]): void {
  // Relative weights only: the largest becomes 1.
  let m = 0;
  for (const k of keys) m = Math.max(m, o[k]);
  if (m > 0) for (const k of keys) o[k] = r4(Math.max(1e-4, o[k] / m));
}


/**
 * The street's starting point: the defaults with triangular durations whose mean is the paper's
 * average, and watchfulness allowed to cut a gaze only once it has lasted the largest of the
 * paper's minimum durations (Ground, 0.5 s), so that cut gazes stay within every row's min-max.
 */
export function streetStart(cfg: SimConfig, observed: ObservedTables = PAPER_STUDY2): SimConfig {
  const c = cloneJson(cfg);
  c.walking.durationDistribution = 'triangular';
  let minS = 0;
  for (const p of paperTable2(observed)) if (p.minS !== null) minS = Math.max(minS, p.minS);
  c.watchfulness.minGazeS = Math.max(c.watchfulness.minGazeS, minS);
  return c;
}

/**
 * The gaze time each street input should produce (fractions of the total), from the measured
 * sources: near-side targets of a category give its row, far-side targets and the otherSide
 * fallback give Other Side, pickets/lamps (other) and the ahead/left/right fallbacks give Unknown.
 * Each category keeps its measured far/near ratio (fixed by the scene's geometry); Other Side's
 * budget left after the far-side targets goes to the otherSide fallback, and the `other` category
 * is cut back if its far side alone would overfill Other Side. Returns desired fractions per
 * category (near + far) and per fallback direction.
 */
export function desiredStreetTimes(src: StreetSources, observed: ObservedTables = PAPER_STUDY2): { category: Record<WalkCategory, number>; fallback: Record<WalkFallback, number> } {
  const paper = new Map(paperTable2(observed).map((p) => [p.row, p.share]));
  const tot = src.totalS > 0 ? src.totalS : 1;
  const farRatio = (c: WalkCategory) => {
    const n = src.near[c], f = src.far[c];
    return n + f > 0 ? f / (n + f) : 0;
  };
  const category = {} as Record<WalkCategory, number>;
  const direct: [WalkCategory, Table2Row][] = [['sameGender', 'sameGender'], ['oppositeGender', 'oppositeGender'], ['shops', 'shops'], ['cars', 'cars']];
  let farUsed = 0;
  for (const [c, row] of direct) {
    const phi = Math.min(0.95, farRatio(c));
    category[c] = paper.get(row)! / (1 - phi);
    farUsed += category[c] * phi;
  }
  const pOther = paper.get('otherSide')!;
  const pUnknown = paper.get('unknown')!;
  const phiO = Math.min(0.95, farRatio('other'));
  // Keep the measured split of Unknown between pickets/lamps (near) and the ahead/left/right fallbacks, unless Other Side overflows.
  const aheadNow = src.fallback.ahead + src.fallback.left + src.fallback.right;
  const nearOtherShare = src.near.other + aheadNow > 0 ? src.near.other / (src.near.other + aheadNow) : 0.5;
  let otherNear = pUnknown * nearOtherShare;
  const budget = Math.max(0, pOther - farUsed);
  if (phiO > 0 && (otherNear / (1 - phiO)) * phiO > budget) otherNear = (budget / phiO) * (1 - phiO);
  category.other = otherNear / (1 - phiO);
  const osFallback = Math.max(0, pOther - farUsed - category.other * phiO);
  const aheadTotal = Math.max(0, pUnknown - otherNear);
  const fallback = {
    ground: paper.get('ground')!,
    otherSide: osFallback,
    ahead: aheadNow > 0 ? (aheadTotal * src.fallback.ahead) / aheadNow : aheadTotal / 3,
    left: aheadNow > 0 ? (aheadTotal * src.fallback.left) / aheadNow : aheadTotal / 3,
    right: aheadNow > 0 ? (aheadTotal * src.fallback.right) / aheadNow : aheadTotal / 3,
  };
  void tot;
  return { category, fallback };
}

/**
 * One street update from the pooled measurement: each category's look and choice scaled (half
 * each, in log terms; the part look cannot take above 1 goes to choice) by desired/measured time of that category, each fallback weight by
 * desired/measured time of that direction (desiredStreetTimes), and the draw averages toward the
 * paper's mean durations. Damped by `rate`; every value stays a probability.
 */
export function updateStreet(cfg: SimConfig, t2: Table2Result, src: StreetSources, rate = 0.6, observed: ObservedTables = PAPER_STUDY2): SimConfig {
  const c = cloneJson(cfg);
  const paper = new Map(paperTable2(observed).map((p) => [p.row, p]));
  const want = desiredStreetTimes(src, observed);
  const tot = src.totalS > 0 ? src.totalS : 1;
  const table = c.walking.table;
  for (const cat of WALK_CATEGORIES) {
    const k = factor(want.category[cat], (src.near[cat] + src.far[cat]) / tot, rate);
    // Half of the correction (in log terms) goes to look, half to choice; what look cannot take
    // because it would exceed 1 goes to choice too (a category already looked at whenever picked
    // can only gain by being picked more often).
    const kl = Math.min(Math.sqrt(k), 1 / Math.max(table[cat].look, 1e-4));
    table[cat].choice = table[cat].choice * (k / kl);
    table[cat].look = r4(clamp(table[cat].look * kl, 0.01, 1));
  }
  const choices: Record<string, number> = {};
  for (const cat of WALK_CATEGORIES) choices[cat] = table[cat].choice;
  normaliseMax(choices, WALK_CATEGORIES);
  for (const cat of WALK_CATEGORIES) table[cat].choice = choices[cat]!;
  const w = c.walking.fallback.weights;
  for (const d of WALK_FALLBACKS) {
    // A direction never used yet (weight 0 or no time) restarts from a small weight when it is wanted.
    if (want.fallback[d] > 0.005 && w[d] <= 1e-4) w[d] = 0.01;
    w[d] = want.fallback[d] <= 0 ? 0 : w[d] * factor(want.fallback[d], src.fallback[d] / tot, rate);
  }
  normaliseMax(w, WALK_FALLBACKS);
  for (const d of WALK_FALLBACKS) if (want.fallback[d] <= 0) w[d] = 0;
  // Declined looks avert to the ground first (paper, Study 2, observation 2): that chance also
  // feeds the Ground row, so it follows the ground factor, but stays high enough that the ground
  // remains the aversion's first choice (groundOnDeclineFloor).
  const fg = factor(want.fallback.ground, src.fallback.ground / tot, rate);
  c.walking.fallback.groundOnDecline = r4(clamp(c.walking.fallback.groundOnDecline * fg, groundOnDeclineFloor(w), 1));
  // Durations: scale the draw's average toward the paper's, within what the triangular draw can reach.
  for (const cat of ['sameGender', 'oppositeGender', 'shops', 'cars'] as const) {
    const row = t2.rows.find((x) => x.row === cat)!;
    const p = paper.get(cat)!;
    if (row.meanDurationS === null || p.avgS === null || row.durationsCounted < 5) continue;
    const t = table[cat];
    const [lo, hi] = triangularAvgRange(t.minS, t.maxS);
    t.avgS = r4(clamp(t.avgS * (p.avgS / row.meanDurationS) ** rate, lo, hi));
  }
  const g = t2.rows.find((x) => x.row === 'ground')!;
  const pg = paper.get('ground')!;
  if (g.meanDurationS !== null && pg.avgS !== null && g.durationsCounted >= 5) {
    const d = c.walking.fallback.durations.ground;
    const [lo, hi] = triangularAvgRange(d.minS, d.maxS);
    const next = clamp(d.avgS * (pg.avgS / g.meanDurationS) ** rate, lo, hi);
    // At the draw's limit, ground gazes are too short because watchfulness cuts them: cut less often.
    if (next >= hi - 1e-9 && g.meanDurationS < pg.avgS) c.watchfulness.interruptProbability = r4(clamp(c.watchfulness.interruptProbability * (g.meanDurationS / pg.avgS) ** (2 * rate), 0.02, 1));
    d.avgS = r4(next);
  }
  return c;
}

/**
 * The least `groundOnDecline` g with which the ground stays the most likely direction of a gaze
 * aversion (paper, Study 2, observation 2: the subjects' "first choice"), given the fallback
 * weights w that pick the direction otherwise: P(ground) = g + (1 - g) w_ground / W must be at
 * least P(d) = (1 - g) w_d / W for every other direction d (W the sum of the weights), that is
 * g >= (w_max - w_ground) / (W + w_max - w_ground). Rounded up to 4 decimals, as the written value is.
 */
export function groundOnDeclineFloor(w: Record<(typeof WALK_FALLBACKS)[number], number>): number {
  let total = 0;
  let maxOther = 0;
  for (const d of WALK_FALLBACKS) {
    total += w[d];
    if (d !== 'ground' && w[d] > maxOther) maxOther = w[d];
  }
  const lead = maxOther - w.ground;
  if (!(total > 0) || lead <= 0) return 0;
  return Math.ceil((lead / (total + lead)) * 1e4) / 1e4;
}

/** Distance of a street outcome: TVD plus a tenth of the mean relative error of the five mean durations. */
export function streetDistance(t2: Table2Result): number {
  let s = 0, n = 0;
  for (const r of t2.rows) {
    if (r.paperAvgS === null) continue;
    n++;
    s += r.meanDurationRelDiff === null ? 1 : Math.abs(r.meanDurationRelDiff);
  }
  return t2.tvd + 0.1 * (n > 0 ? s / n : 0);
}

/** The walking inputs of a configuration as the partial configuration written to data/calibrated/street.json. */
export function streetPatch(cfg: SimConfig): Record<string, unknown> {
  const t = cfg.walking.table;
  const table: Record<string, unknown> = {};
  for (const cat of WALK_CATEGORIES) table[cat] = { choice: r4(t[cat].choice), look: r4(t[cat].look), minS: t[cat].minS, maxS: t[cat].maxS, avgS: r4(t[cat].avgS) };
  return {
    watchfulness: { minGazeS: cfg.watchfulness.minGazeS, interruptProbability: cfg.watchfulness.interruptProbability },
    walking: {
      durationDistribution: cfg.walking.durationDistribution,
      table,
      fallback: { weights: cloneJson(cfg.walking.fallback.weights), groundOnDecline: cfg.walking.fallback.groundOnDecline, durations: { ground: cloneJson(cfg.walking.fallback.durations.ground) } },
    },
  };
}

/** The bus stop's starting point: the defaults (look = Table 1's %, equal choices). */
export function busstopStart(cfg: SimConfig): SimConfig {
  return cloneJson(cfg);
}

/**
 * One bus-stop update per zone x type with enough exposure (>= minExposureS in the pooled runs).
 * A cell's share is the looked-at part of the time its targets were picked (exposure, see
 * idle-gaze-system.ts), so its odds are the look probability's odds times the ratio of look to
 * aversion durations: the look's odds are scaled by the paper's share odds over the measured ones
 * (damped by `rate`); a share of 0 or 1 sets look to 0 or 1. The duration range (min, avg, max
 * together) is scaled toward the paper's average. Choice probabilities are kept (they set how
 * often a cell's targets are picked, which the paper does not give as a share of time).
 */
export function updateBusstop(cfg: SimConfig, t1: Table1Result, rate = 0.8, minExposureS = 10, observed: ObservedTables = PAPER_STUDY1): SimConfig {
  const c = cloneJson(cfg);
  const paper = paperTable1(observed);
  const odds = (p: number) => p / (1 - p);
  for (const cell of t1.cells) {
    const row = c.waiting.table[cell.zone][cell.type];
    const p = paper.find((x) => x.zone === cell.zone && x.type === cell.type)!;
    // A cell the observations never saw (no time present) gives no target: its inputs stay.
    if (p.share === null) continue;
    if (p.share <= 0 || p.share >= 1) {
      row.look = p.share <= 0 ? 0 : 1;
    } else if (cell.share !== null && cell.exposureS >= minExposureS) {
      const m = clamp(cell.share, 0.005, 0.995);
      const l = clamp(row.look, 0.005, 0.995);
      const o = odds(l) * (odds(p.share) / odds(m)) ** rate;
      row.look = r4(clamp(o / (1 + o), 0.01, 0.99));
    }
    if (cell.meanDurationS !== null && p.avgDurationS !== null && cell.durationsCounted >= 3) {
      const s = clamp((p.avgDurationS / cell.meanDurationS) ** rate, 0.5, 2);
      row.minS = r4(row.minS * s);
      row.avgS = r4(row.avgS * s);
      row.maxS = r4(Math.min(3600, row.maxS * s));
    }
  }
  return c;
}

/**
 * Distance of a bus-stop outcome: exposure-weighted mean |share - paper|, plus a tenth of the mean
 * relative duration error of cells with >= 30 s, plus a tenth of the fraction of those cells
 * further than 5 percentage points from the paper (so that the best iteration meets the target
 * in every cell rather than on average).
 */
export function busstopDistance(t1: Table1Result): number {
  let s = 0, n = 0;
  for (const c of t1.cells) {
    if (c.paperAvgS === null || c.exposureS < t1.minExposureS) continue;
    n++;
    s += c.meanDurationRelDiff === null ? 1 : Math.abs(c.meanDurationRelDiff);
  }
  const outside = t1.qualifying > 0 ? (t1.qualifying - t1.withinShare) / t1.qualifying : 1;
  return (t1.weightedShareDiff ?? 1) + 0.1 * (n > 0 ? s / n : 0) + 0.1 * outside;
}

/** The waiting inputs of a configuration as the partial configuration written to data/calibrated/busstop.json. */
export function busstopPatch(cfg: SimConfig): Record<string, unknown> {
  const table: Record<string, unknown> = {};
  for (const zn of ZONE_NAMES) {
    const z = cfg.waiting.table[zn];
    table[zn] = { object: { ...z.object, choice: r4(z.object.choice), look: r4(z.object.look) }, person: { ...z.person, choice: r4(z.person.choice), look: r4(z.person.look) } };
  }
  return { waiting: { durationDistribution: cfg.waiting.durationDistribution, table } };
}
