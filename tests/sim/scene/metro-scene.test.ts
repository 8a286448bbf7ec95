import { beforeAll, describe, expect, it } from 'vitest';
import { traceToEaf } from '../../../src/eaf/trace-to-eaf';
import { eafText } from '../../../src/eaf/eaf-writer';
import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { buildReport } from '../../../src/report/trace-report';
import { TraceRecorder } from '../../../src/trace/trace-recorder';
import type { Trace } from '../../../src/trace/trace-format';
import { eafFormatProblems } from '../../eaf/eaf-format-rules';
import { runStalls, type StallRecord } from '../crowd/crowd-probe';

/**
 * The example scene of another place, data/scenes/metro.json: made from data alone, it runs
 * through the same crowd, perception and decision as the paper's scenes.
 */
describe('the metro platform (a scene from data/scenes alone)', () => {
  let stalls: StallRecord;
  let trace: Trace;
  beforeAll(() => {
    const sim = new Simulation(configWith({ scene: 'metro', seed: 4, trace: { tracks: false } }), getScene('metro'));
    const rec = new TraceRecorder(sim);
    stalls = runStalls(sim, 400);
    sim.finish();
    trace = rec.toTrace();
    rec.dispose();
  }, 60_000);

  it('waiting subjects leave only by boarding a train (every 150 s from 30 s, doors open 25 s), and new ones arrive', () => {
    const b = getScene('metro').vehicles.buses!;
    const subjects = trace.people.filter((p) => p.subject);
    const left = subjects.filter((p) => p.leftS !== null).map((p) => p.leftS!);
    expect(left.length).toBeGreaterThanOrEqual(6);
    for (const t of left) {
      // The train stops at firstAtS + k * intervalS (give or take its braking) and leaves after doorS + dwellS + doorS.
      const k = Math.round((t - b.firstAtS) / b.intervalS);
      const since = t - (b.firstAtS + k * b.intervalS);
      expect(since, `a subject left at ${t} s`).toBeGreaterThan(0);
      expect(since).toBeLessThan(b.dwellS + 2 * b.doorS + 10);
    }
    expect(new Set(left.map((t) => Math.round((t - b.firstAtS) / b.intervalS))).size).toBeGreaterThanOrEqual(2);
    expect(subjects.length).toBeGreaterThan(getScene('metro').defaultSubjects);
  });

  it('nobody gets stuck: no walker stands in one place for more than a minute', () => {
    expect(stalls.longestS, stalls.who).toBeLessThanOrEqual(60);
  });

  it("the subjects perceive and decide as at the bus stop: Table 1's cells see targets, the report and the EAF export work", () => {
    const r = buildReport(trace);
    expect(r.situation).toBe('waiting');
    expect(r.table1.cells.filter((c) => c.exposureS > 10).length).toBeGreaterThanOrEqual(6);
    expect(r.gazes).toBeGreaterThan(500);
    const ex = traceToEaf(trace, { camera: getScene('metro').camera ?? null });
    expect(eafFormatProblems(eafText(ex.doc))).toEqual([]);
  });
});
