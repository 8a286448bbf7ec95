import { beforeAll, describe, expect, it } from 'vitest';
import { calibratedConfig } from '../../src/report/calibrated-defaults';
import { mergeConfig } from '../../src/sim/config/defaults';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { computeTable1, table1KeyOf } from '../../src/report/table1-report';
import { computeStudy1 } from '../../src/report/study1-report';
import { computeTable2 } from '../../src/report/table2-report';
import { isCensored, table2RowOf } from '../../src/report/table2-mapping';
import { runAndRecord } from '../../src/trace/run-and-record';
import type { Trace } from '../../src/trace/trace-format';

/**
 * Short versions of issue 7's fidelity targets on the calibrated defaults (the full-length
 * figures are in the final report and data/calibrated/street.json). Tolerances are the targets
 * plus two standard errors computed from the run's own counts, so that a shorter run is not held
 * to a tighter bound than its sampling noise allows.
 */

/** Full (not censored) gazes of a trace whose duration lies outside their type's configured [min, max] (fallbacks: durations.ground or durations.other): [id, type, duration]. */
function outsideOwnRange(trace: Trace, cfg: SimConfig): [number, string, number][] {
  const out: [number, string, number][] = [];
  for (const g of trace.gazes) {
    if (isCensored(g)) continue;
    let r: { minS: number; maxS: number } | undefined;
    if (g.situation === 'walking') {
      const t = cfg.walking.table as Record<string, { minS: number; maxS: number }>;
      const f = cfg.walking.fallback.durations as Record<string, { minS: number; maxS: number }>;
      r = g.direction === 'entity' ? t[g.targetType] : f[g.direction === 'ground' ? 'ground' : 'other'];
    } else {
      const [zone, type] = g.targetType.split('.') as [string, string];
      const f = cfg.waiting.fallback.durations as Record<string, { minS: number; maxS: number }>;
      r = g.direction === 'entity' ? (cfg.waiting.table as Record<string, Record<string, { minS: number; maxS: number }>>)[zone]?.[type] : f[g.direction === 'ground' ? 'ground' : 'other'];
    }
    if (r === undefined) throw new Error(`no duration range for ${g.situation} ${g.direction} ${g.targetType}`);
    const d = g.end - g.start;
    if (d < r.minS - 1e-9 || d > r.maxS + 1e-9) out.push([g.id, g.targetType, d]);
  }
  return out;
}

function run(patch: Record<string, unknown>, seconds: number): Trace {
  const cfg = mergeConfig(calibratedConfig('street'), { crowd: { subjects: 16 }, trace: { sampleHz: 10, tracks: false }, ...patch }) as SimConfig;
  return runAndRecord(new Simulation(cfg, getScene('street')), seconds);
}

describe('street, calibrated defaults, 16 subjects, 150 s, seed 101', () => {
  let trace: Trace;
  let t2: ReturnType<typeof computeTable2>;
  let n: number;
  beforeAll(() => {
    trace = run({ seed: 101 }, 150);
    t2 = computeTable2(trace);
    n = trace.gazes.filter((g) => g.situation === 'walking').length;
  });

  it('Table 2 shares within TVD 0.03 plus 2 standard errors of the shares', () => {
    // Sum over rows of 2 * sqrt(p (1 - p) / n), halved as in the TVD: the TVD's sampling spread bound.
    const noise = t2.rows.reduce((s, r) => s + Math.sqrt((r.paperShare * (1 - r.paperShare)) / n), 0);
    expect(n).toBeGreaterThan(1000);
    expect(t2.tvd).toBeLessThanOrEqual(0.03 + noise);
  });

  it('each mean duration within 10% of the paper\'s average plus 2 standard errors', () => {
    for (const r of t2.rows) {
      if (r.paperAvgS === null) continue;
      const ds = trace.gazes.filter((g) => g.situation === 'walking' && table2RowOf(g) === r.row && !isCensored(g)).map((g) => g.end - g.start);
      const mean = ds.reduce((a, b) => a + b, 0) / ds.length;
      const sd = Math.sqrt(ds.reduce((a, b) => a + (b - mean) ** 2, 0) / (ds.length - 1));
      expect(ds.length, r.row).toBeGreaterThan(20);
      expect(Math.abs(mean - r.paperAvgS), r.row).toBeLessThanOrEqual(0.1 * r.paperAvgS + (2 * sd) / Math.sqrt(ds.length));
    }
  });

  it('no gaze that ran its drawn duration or was cut by watchfulness lies outside the paper\'s min-max for its row', () => {
    const p = new Map(t2.rows.map((r) => [r.row, r]));
    const outside = trace.gazes.filter((g) => {
      const row = table2RowOf(g);
      const r = row === null ? undefined : p.get(row);
      if (g.situation !== 'walking' || !r || r.paperMinS === null || r.paperMaxS === null) return false;
      if (g.endCause !== 'elapsed' && g.endCause !== 'interrupted') return false;
      const d = g.end - g.start;
      return d < r.paperMinS - 1e-3 || d > r.paperMaxS + 1e-3;
    });
    expect(outside.map((g) => [g.id, table2RowOf(g), g.end - g.start])).toEqual([]);
  });

  it('no full gaze lies outside its decision type\'s [min, max] (fallback directions: their ranges), whatever its end cause', () => {
    const cfg = trace.config as SimConfig;
    expect(outsideOwnRange(trace, cfg)).toEqual([]);
    expect(trace.gazes.filter((g) => g.situation === 'walking' && !isCensored(g)).length).toBeGreaterThan(1000);
  });

  it('the baselines are far: no gaze and random gaze have TVD above 5 times the target', () => {
    expect(computeTable2(run({ seed: 101, behaviour: 'none' }, 30)).tvd).toBeGreaterThan(0.15);
    expect(computeTable2(run({ seed: 101, behaviour: 'random' }, 60)).tvd).toBeGreaterThan(0.15);
  });
});

describe('bus stop, calibrated defaults, 9 subjects, 240 s, seed 404 (not a calibration seed)', () => {
  let trace: Trace;
  beforeAll(() => {
    const cfg = mergeConfig(calibratedConfig('busstop'), { seed: 404, crowd: { subjects: 9 }, trace: { sampleHz: 10, tracks: false } }) as SimConfig;
    trace = runAndRecord(new Simulation(cfg, getScene('busstop')), 240);
  });

  it('mean durations of cells with at least 10 full gazes within 15% of the paper\'s average plus 2 standard errors', () => {
    const t1 = computeTable1(trace);
    let checked = 0;
    for (const c of t1.cells) {
      if (c.paperAvgS === null) continue;
      const ds = trace.gazes.filter((g) => g.situation === 'waiting' && table1KeyOf(g) === `${c.zone}.${c.type}` && !isCensored(g)).map((g) => g.end - g.start);
      if (ds.length < 10) continue;
      checked++;
      const mean = ds.reduce((a, b) => a + b, 0) / ds.length;
      const sd = Math.sqrt(ds.reduce((a, b) => a + (b - mean) ** 2, 0) / (ds.length - 1));
      expect(Math.abs(mean - c.paperAvgS), `${c.zone}.${c.type}`).toBeLessThanOrEqual(0.15 * c.paperAvgS + (2 * sd) / Math.sqrt(ds.length));
    }
    expect(checked).toBeGreaterThanOrEqual(4);
  });

  it('Table 1 shares of cells with >= 30 s exposure within 5 pp of the paper plus 2 standard errors', () => {
    // Exposure is the time a cell's targets were picked (looked at or declined); each pick is one
    // look-or-not trial, so the share's standard error is about sqrt(p (1 - p) / picks), with
    // picks estimated from the looked-at gazes as gazes / share.
    const t1 = computeTable1(trace);
    let checked = 0;
    for (const c of t1.cells) {
      if (c.share === null || c.exposureS < 30) continue;
      checked++;
      const picks = c.share > 0 ? c.gazes / c.share : c.exposureS;
      const se = Math.sqrt((c.paperShare * (1 - c.paperShare)) / Math.max(1, picks));
      expect(Math.abs(c.share - c.paperShare), `${c.zone}.${c.type}: ${c.share} vs ${c.paperShare}`).toBeLessThanOrEqual(0.05 + 2 * se);
    }
    expect(checked).toBeGreaterThanOrEqual(6);
  });

  it('no full gaze lies outside its decision type\'s [min, max] (fallback directions: their ranges)', () => {
    expect(outsideOwnRange(trace, trace.config as SimConfig)).toEqual([]);
  });

  it('Study 1: short-glancers\' mean glance is shorter and their distinct targets per minute present higher than long-glancers\'', () => {
    const s1 = computeStudy1(trace);
    const rate = (style: 'short' | 'long') => {
      const ss = s1.subjects.filter((x) => x.glanceStyle === style && x.gazes > 0);
      const present = (x: (typeof ss)[number]) => x.windows.reduce((a, w) => a + w.presenceS, 0);
      return ss.reduce((a, x) => a + x.distinctTargets / (present(x) / 60), 0) / ss.length;
    };
    expect(s1.groups.short.subjects).toBeGreaterThanOrEqual(3);
    expect(s1.groups.long.subjects).toBeGreaterThanOrEqual(3);
    expect(s1.groups.short.meanDurationS!).toBeLessThan(s1.groups.long.meanDurationS!);
    expect(rate('short')).toBeGreaterThan(rate('long'));
  });

  it('the baselines are far: random gaze looks at every picked target (share 100%), no gaze has no exposure', () => {
    const base = mergeConfig(calibratedConfig('busstop'), { seed: 404, crowd: { subjects: 9 }, trace: { sampleHz: 10, tracks: false } }) as SimConfig;
    const rnd = computeTable1(runAndRecord(new Simulation(mergeConfig(base, { behaviour: 'random' }) as SimConfig, getScene('busstop')), 120));
    expect(rnd.weightedShareDiff).toBeGreaterThan(0.2);
    const none = computeTable1(runAndRecord(new Simulation(mergeConfig(base, { behaviour: 'none' }) as SimConfig, getScene('busstop')), 30));
    expect(none.qualifying).toBe(0);
  });
});
