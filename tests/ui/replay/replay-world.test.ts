import { describe, expect, it } from 'vitest';
import { configWith } from '../../../src/sim/config/defaults';
import { getScene } from '../../../src/sim/scene/scene-registry';
import { Simulation } from '../../../src/sim/simulation';
import { Flag, GazeMode } from '../../../src/sim/world/world';
import { runAndRecord } from '../../../src/trace/run-and-record';
import { ReplayWorld } from '../../../src/ui/replay/replay-world';

describe('ReplayWorld: a World rebuilt from a recorded trace', () => {
  const cfg = configWith({ scene: 'street', seed: 3 });
  const trace = runAndRecord(new Simulation(cfg, getScene('street')), 4);
  const replay = new ReplayWorld(trace, getScene('street'));

  it('holds the static objects of the scene and no moving ones before seeking', () => {
    const w = replay.world;
    let statics = 0;
    for (let s = 0; s < w.count; s++) {
      if (!w.isActive(s)) continue;
      expect(w.has(s, Flag.moving)).toBe(false);
      statics++;
    }
    expect(statics).toBeGreaterThan(0);
  });

  it('at a sample time, every subject stands exactly where its track says, with the recorded angles', () => {
    const t = trace.tracks.subjects[0]!.t[20]!;
    replay.seek(t);
    const w = replay.world;
    expect(replay.shown).toBeGreaterThan(0);
    for (const tr of trace.tracks.subjects) {
      const i = tr.t.indexOf(t);
      if (i < 0) continue;
      const slot = w.slotOf(tr.agent);
      expect(slot, `agent ${tr.agent}`).toBeGreaterThanOrEqual(0);
      expect(w.has(slot, Flag.subject) && w.has(slot, Flag.person)).toBe(true);
      expect(w.posX[slot]).toBeCloseTo(tr.x[i]!, 9);
      expect(w.posY[slot]).toBeCloseTo(tr.y[i]!, 9);
      expect(w.headYaw[slot]).toBeCloseTo(tr.headYaw[i]!, 9);
      expect(w.lid[slot]).toBeCloseTo(tr.lid[i]!, 9);
    }
  });

  it("each subject's gaze mode is that of its gaze running at the time", () => {
    const t = 2.05;
    replay.seek(t);
    const w = replay.world;
    let checked = 0;
    let gazing = 0;
    for (const tr of trace.tracks.subjects) {
      const slot = w.slotOf(tr.agent);
      if (slot < 0) continue;
      const g = trace.gazes.find((x) => x.agent === tr.agent && x.start <= t && t < x.end);
      expect(w.gazeMode[slot]).toBe(g ? GazeMode[g.direction] : GazeMode.none);
      if (g) {
        gazing++;
        expect([w.gazePointX[slot], w.gazePointY[slot]]).toEqual(g.targetId !== null && w.gazeTarget[slot]! >= 0 ? [w.posX[w.gazeTarget[slot]!], w.posY[w.gazeTarget[slot]!]] : [g.targetPoint[0], g.targetPoint[1]]);
      }
      checked++;
    }
    expect(checked).toBeGreaterThan(0);
    expect(gazing).toBeGreaterThan(0);
  });

  it('scrubbing back and forth gives the same world for the same time', () => {
    replay.seek(3);
    const a = replay.world.slotOf(trace.tracks.subjects[0]!.agent);
    const x = replay.world.posX[a];
    replay.seek(0.5);
    replay.seek(3);
    expect(replay.world.posX[replay.world.slotOf(trace.tracks.subjects[0]!.agent)]).toBe(x);
  });
});
