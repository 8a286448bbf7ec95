import { beforeAll, describe, expect, it } from 'vitest';
import { TIER_TYPE } from '../../src/eaf/annotation-scheme';
import { readEaf } from '../../src/eaf/eaf-reader';
import { eafText } from '../../src/eaf/eaf-writer';
import { directionValue, EXPORT_BINS, nineWay, torsoValue, traceToEaf } from '../../src/eaf/trace-to-eaf';
import { attr, childElements, parseXml } from '../../src/io/xml-reader';
import { observationsFromEaf } from '../../src/observe/eaf-observations';
import { calibratedConfig } from '../../src/report/calibrated-defaults';
import { buildReport } from '../../src/report/trace-report';
import { DEG } from '../../src/sim/math/det-math';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { runAndRecord } from '../../src/trace/run-and-record';
import type { Trace } from '../../src/trace/trace-format';
import { eafFormatProblems } from './eaf-format-rules';

/** A run of a built-in scene with its calibrated defaults, exported and read back. */
function exported(scene: string, seed: number, seconds: number) {
  const trace = runAndRecord(new Simulation({ ...calibratedConfig(scene), seed }, getScene(scene)), seconds);
  const ex = traceToEaf(trace, { camera: getScene(scene).camera ?? null });
  const text = eafText(ex.doc);
  return { trace, ex, text, observed: observationsFromEaf([{ name: `${scene}.eaf`, doc: readEaf(text) }]) };
}

/** Gaze shifts of a trace by the scheme's definition (src/observe/eaf-observations.ts, countShifts), from the gaze records. */
function traceShifts(trace: Trace): number {
  let n = 0;
  const ms = (s: number) => Math.round(s * 1000);
  for (const p of trace.people.filter((x) => x.subject)) {
    // A gaze under half a millisecond has no annotation (EAF times are whole milliseconds).
    const gs = trace.gazes.filter((g) => g.agent === p.uid && g.direction !== 'none' && ms(g.end) > ms(g.start)).sort((a, b) => a.start - b.start);
    let prev: (typeof gs)[number] | null = null;
    for (const g of gs) {
      const same = prev !== null && ms(prev.end) === ms(g.start) && prev.direction === g.direction && prev.direction !== 'random' && prev.targetId === g.targetId && prev.targetType === g.targetType && prev.farSide === g.farSide;
      if (!same && ms(g.start) !== ms(p.bornS)) n++;
      prev = g;
    }
  }
  return n;
}

describe('the realised angles binned into the paper\'s categories', () => {
  it('eyes and head: up/center/down x left/center/right, with a dead zone about centre (data/annotation/export-bins.json)', () => {
    const c = EXPORT_BINS.eyes;
    expect(nineWay(0, 0, c)).toBe('center-center');
    expect(nineWay((c.centerYawDeg + 1) * DEG, 0, c)).toBe('center-left');
    expect(nineWay(-(c.centerYawDeg + 1) * DEG, -(c.centerPitchDeg + 1) * DEG, c)).toBe('down-right');
    expect(nineWay((c.centerYawDeg - 1) * DEG, (c.centerPitchDeg + 1) * DEG, c)).toBe('up-center');
  });
  it('torso: relative to the line to the camera; left is counter-clockwise of it', () => {
    // Subject at the origin, camera 30 m along -y (across the street): facing -y is forward.
    const cam = { x: 0, y: -30 };
    expect(torsoValue(0, 0, -Math.PI / 2, cam, 30)).toBe('forward');
    expect(torsoValue(0, 0, -Math.PI / 2 + 40 * DEG, cam, 30)).toBe('left');
    expect(torsoValue(0, 0, -Math.PI / 2 - 40 * DEG, cam, 30)).toBe('right');
    expect(torsoValue(0, 0, Math.PI / 2, cam, 30)).toBe('left'); // turned away: +180 degrees, wrapped to the left
  });
  it('a waiting gaze at no target: ground, down-left/right, left/right or ahead', () => {
    const d = EXPORT_BINS.direction;
    expect(directionValue(0, -(d.downDeg + 5), d)).toBe('ground');
    expect(directionValue(d.sideDeg + 5, -(d.downDeg + 5), d)).toBe('down-left');
    expect(directionValue(-(d.sideDeg + 5), 0, d)).toBe('right');
    expect(directionValue(0, 0, d)).toBe('ahead');
  });
});

describe.each([
  ['busstop', 5, 150],
  ['street', 6, 60],
] as const)('EAF export of the %s (seed %d, %d s)', (scene, seed, seconds) => {
  let run: ReturnType<typeof exported>;
  beforeAll(() => {
    run = exported(scene, seed, seconds);
  });

  it('follows the EAF 3.0 format (content model, ids, references, time order, no overlaps, values from the vocabularies)', () => {
    expect(eafFormatProblems(run.text)).toEqual([]);
  });

  it("writes every subject's tiers, with PARTICIPANT its id and the scheme's linguistic types", () => {
    const root = parseXml(run.text).root;
    const subjects = run.trace.people.filter((p) => p.subject).map((p) => String(p.uid));
    expect(subjects.length).toBeGreaterThan(5);
    const tiers = childElements(root, 'TIER');
    const waiting = scene === 'busstop';
    for (const s of subjects) {
      const mine = tiers.filter((t) => attr(t, 'PARTICIPANT') === s).map((t) => attr(t, 'LINGUISTIC_TYPE_REF'));
      const want = [TIER_TYPE.observation, TIER_TYPE.gazeTarget, TIER_TYPE.gazeTargetId, ...(waiting ? [TIER_TYPE.potentialTarget] : []), TIER_TYPE.eyes, TIER_TYPE.head, TIER_TYPE.torso, TIER_TYPE.eyelids, TIER_TYPE.headMovement, TIER_TYPE.torsoMovement];
      for (const w of want) expect(mine, `subject ${s}`).toContain(w);
    }
    const idTier = tiers.find((t) => attr(t, 'LINGUISTIC_TYPE_REF') === TIER_TYPE.gazeTargetId)!;
    expect(attr(idTier, 'PARENT_REF')).toMatch(/^gaze-target@/);
    const props = Object.fromEntries(childElements(childElements(root, 'HEADER')[0]!, 'PROPERTY').map((p) => [attr(p, 'NAME'), p.children.map((c) => (c.kind === 'text' ? c.text : '')).join('')]));
    expect(props['idle-gaze:situation']).toBe(waiting ? 'waiting' : 'walking');
    const cam = getScene(scene).camera!;
    expect(props['idle-gaze:camera']).toBe(`${cam.x} ${cam.y}`);
    const ms = (x: number) => Math.round(x * 1000);
    expect(run.ex.droppedZeroLength).toBe(run.trace.gazes.filter((g) => g.direction !== 'none' && ms(g.end) <= ms(g.start)).length);
  });

  it('a live trace (gazes still open, their presence not yet emitted) exports looks that are within a potential target', () => {
    if (scene !== 'busstop') return;
    // As the panel exports mid-run: the last look of each subject still open, without its presence interval.
    const live = JSON.parse(JSON.stringify(run.trace)) as Trace;
    const lastLook = new Map<number, (typeof live.gazes)[number]>();
    for (const g of live.gazes) if (g.direction === 'entity') lastLook.set(g.agent, g);
    for (const g of lastLook.values()) {
      g.endCause = null;
      live.presence = live.presence!.filter((x) => !(x.agent === g.agent && x.start === g.start));
    }
    const text = eafText(traceToEaf(live, { camera: getScene(scene).camera ?? null }).doc);
    expect(eafFormatProblems(text)).toEqual([]);
    expect(() => observationsFromEaf([{ name: 'live.eaf', doc: readEaf(text) }])).not.toThrow();
  });

  it("reads back with observe to the report's figures: shares within 0.5 pp, durations within 1% (the round trip)", () => {
    const report = buildReport(run.trace);
    const o = run.observed.observed;
    expect(run.observed.ignoredTiers).toEqual([]);
    let compared = 0;
    if (scene === 'street') {
      for (const r of report.table2.rows) {
        expect(Math.abs(o.table2!.shares[r.row] - r.share), r.row).toBeLessThanOrEqual(0.005);
        const m = o.table2!.meanDurationS[r.row];
        if (r.meanDurationS !== null) {
          expect(Math.abs(m! - r.meanDurationS) / r.meanDurationS, r.row).toBeLessThanOrEqual(0.01);
          compared++;
        } else expect(m).toBeNull();
      }
    } else {
      for (const c of report.table1.cells) {
        const oc = o.table1!.cells.find((x) => x.zone === c.zone && x.type === c.type)!;
        if (c.exposureS > 0) expect(Math.abs(oc.exposureS - c.exposureS) / c.exposureS, `${c.zone}.${c.type} present`).toBeLessThanOrEqual(0.01);
        if (c.share !== null) expect(Math.abs(oc.share! - c.share), `${c.zone}.${c.type}`).toBeLessThanOrEqual(0.005);
        if (c.meanDurationS !== null) {
          expect(Math.abs(oc.meanDurationS! - c.meanDurationS) / c.meanDurationS, `${c.zone}.${c.type}`).toBeLessThanOrEqual(0.01);
          compared++;
        }
      }
      // Study 1's per-subject figures: gazes at targets, mean duration, distinct targets.
      for (const s of report.study1.subjects) {
        const os = o.study1!.subjects.find((x) => x.id === String(s.uid));
        if (!os) continue;
        expect(os.distinctTargets, `subject ${s.uid}`).toBe(s.distinctTargets);
        if (s.meanDurationS !== null) expect(Math.abs(os.meanDurationS! - s.meanDurationS) / s.meanDurationS).toBeLessThanOrEqual(0.01);
      }
    }
    expect(compared).toBeGreaterThan(3);
    expect(o.gazeShifts).toBe(traceShifts(run.trace));
    const subjects = run.trace.people.filter((p) => p.subject);
    const observedS = subjects.reduce((a, p) => a + (p.leftS ?? run.trace.durationS) - p.bornS, 0);
    expect(Math.abs(o.observedS! - observedS)).toBeLessThan(0.001 * subjects.length);
    // Blinks: eyelid closures; two blinks that overlap or touch (once in milliseconds) are one closure.
    let closures = 0;
    for (const p of subjects) {
      let end = -1;
      for (const b of run.trace.blinks.filter((x) => x.agent === p.uid).sort((x, y) => x.start - y.start)) {
        if (Math.round(b.start * 1000) > end) closures++;
        end = Math.max(end, Math.round(b.end * 1000));
      }
    }
    expect(o.blinks).toBe(closures);
  });
});
