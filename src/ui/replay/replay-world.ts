import type { SceneDefinition } from '../../sim/scene/scene-schema';
import { Simulation } from '../../sim/simulation';
import { Gender, Kind } from '../../sim/world/entity-kind';
import { Flag, GazeMode, World } from '../../sim/world/world';
import type { Trace } from '../../trace/trace-format';
import { gazeModeCode, ReplaySource } from './replay-source';

/**
 * A World filled from a trace for replay, so that the scene view can draw a replay exactly as
 * it draws the live simulation: the scene's static objects (from a fresh simulation of the
 * trace's configuration, never stepped), plus one person per subject present at the replay
 * time with the pose from its track and its current gaze from the gaze events.
 *
 * Proposal to the app shell (render engineer): while a replay runs, the app pauses the live
 * simulation and its frame sink draws `replay.world` (with `replay.config`) instead of
 * `app.sim.world`; the panel's timeline calls `seek(t)` and the view redraws. Wired through
 * the app controller's replay hook when it has one (see src/ui/app-panel-host.ts).
 *
 * Non-subject people and vehicles have no tracks in a trace, so they are not shown; a gaze at
 * one of them aims at the point recorded at decision time.
 */
export class ReplayWorld {
  readonly world: World;
  readonly source: ReplaySource;
  /** Slot of each subject uid while present. */
  private readonly slots = new Map<number, number>();
  private readonly genders = new Map<number, number>();
  /** Slots of the static objects by uid (the same uids as in the recorded run: same seed, same scene). */
  private readonly statics = new Map<number, number>();
  time = 0;

  constructor(readonly trace: Trace, scene: SceneDefinition) {
    this.source = new ReplaySource(trace);
    // Static layout from a fresh, unstepped simulation of the same configuration and scene.
    const sim = new Simulation(trace.config, scene);
    const w = sim.world;
    for (let s = 0; s < w.count; s++) {
      if (!w.isActive(s)) continue;
      if (w.has(s, Flag.moving) || w.has(s, Flag.person) || w.owner[s]! >= 0) w.remove(s);
    }
    this.world = w;
    for (let s = 0; s < w.count; s++) if (w.isActive(s)) this.statics.set(w.uid[s]!, s);
    for (const p of trace.people) this.genders.set(p.uid, p.gender === 'female' ? Gender.female : p.gender === 'male' ? Gender.male : Gender.none);
  }

  /** Sets the world to replay time t (seconds, clamped to the trace). */
  seek(t: number): void {
    const time = Math.min(Math.max(0, t), this.source.durationS);
    this.time = time;
    const w = this.world;
    const poses = this.source.posesAt(time);
    const present = new Set<number>();
    for (const p of poses) present.add(p.uid);
    for (const [uid, slot] of [...this.slots]) {
      if (!present.has(uid)) {
        w.remove(slot);
        this.slots.delete(uid);
      }
    }
    for (const p of poses) {
      let slot = this.slots.get(p.uid);
      if (slot === undefined) {
        slot = w.add({ kind: Kind.person, x: p.x, y: p.y, yaw: p.bodyYaw, gender: this.genders.get(p.uid) ?? Gender.none, flags: Flag.subject | Flag.moving }, time);
        w.uid[slot] = p.uid;
        this.slots.set(p.uid, slot);
      }
      w.posX[slot] = p.x;
      w.posY[slot] = p.y;
      w.velX[slot] = 0;
      w.velY[slot] = 0;
      w.bodyYaw[slot] = p.bodyYaw;
      w.torsoYaw[slot] = p.torsoYaw;
      w.headYaw[slot] = p.headYaw;
      w.headPitch[slot] = p.headPitch;
      w.eyeYaw[slot] = p.eyeYaw;
      w.eyePitch[slot] = p.eyePitch;
      w.lid[slot] = p.lid;
    }
    // Gazes after every subject has its slot, so a gaze at another subject can track it.
    for (const p of poses) {
      const slot = this.slots.get(p.uid)!;
      const g = p.gaze;
      if (!g) {
        w.gazeMode[slot] = GazeMode.none;
        w.gazeTarget[slot] = -1;
        continue;
      }
      w.gazeMode[slot] = gazeModeCode(g.direction);
      const targetSlot = g.targetId !== null ? this.slots.get(g.targetId) ?? this.statics.get(g.targetId) ?? -1 : -1;
      w.gazeTarget[slot] = targetSlot;
      if (targetSlot >= 0) {
        w.gazePointX[slot] = w.posX[targetSlot]!;
        w.gazePointY[slot] = w.posY[targetSlot]!;
        w.gazePointH[slot] = w.lookH[targetSlot]!;
      } else {
        w.gazePointX[slot] = g.targetPoint[0];
        w.gazePointY[slot] = g.targetPoint[1];
        w.gazePointH[slot] = g.targetPoint[2];
      }
      w.gazeStart[slot] = g.start;
      w.gazeEnd[slot] = g.end;
    }
  }

  /** Number of subjects shown now. */
  get shown(): number {
    return this.slots.size;
  }
}
