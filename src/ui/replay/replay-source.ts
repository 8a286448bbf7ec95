import type { Trace, TraceGaze, TraceTrack } from '../../trace/trace-format';
import { GazeMode, type GazeModeName } from '../../sim/world/world';

/** Pose of one subject at a replay time: ground position (metres) and angles (radians, relative as in the World). */
export interface ReplayPose {
  uid: number;
  x: number;
  y: number;
  bodyYaw: number;
  torsoYaw: number;
  headYaw: number;
  headPitch: number;
  eyeYaw: number;
  eyePitch: number;
  lid: number;
  /** Gaze at this time, or null between gazes. */
  gaze: TraceGaze | null;
}

function lerp(a: number, b: number, f: number): number {
  return a + (b - a) * f;
}

/** Interpolates angles the short way round (radians). */
function lerpAngle(a: number, b: number, f: number): number {
  let d = (b - a) % (2 * Math.PI);
  if (d > Math.PI) d -= 2 * Math.PI;
  if (d < -Math.PI) d += 2 * Math.PI;
  return a + d * f;
}

/** Index of the last element of the ascending `arr` with arr[i] <= t, or -1. */
export function lastAtOrBefore(arr: readonly number[], t: number): number {
  let lo = 0;
  let hi = arr.length - 1;
  if (hi < 0 || arr[0]! > t) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (arr[mid]! <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * Reconstructs, for any time t of a trace, each subject's pose from its sampled track (linear
 * interpolation between samples, angles the short way round; a subject is present from its
 * first to its last sample) and its current gaze from the gaze events (the gaze with
 * start <= t < end). Pure data: no World, no DOM; `replay-world.ts` writes poses into a World.
 */
export class ReplaySource {
  readonly durationS: number;
  readonly subjects: readonly number[];
  private readonly tracks = new Map<number, TraceTrack>();
  /** Gazes per agent in start order, and their start times for binary search. */
  private readonly gazes = new Map<number, { list: TraceGaze[]; starts: number[] }>();

  constructor(readonly trace: Trace) {
    for (const tr of trace.tracks.subjects) if (tr.t.length > 0) this.tracks.set(tr.agent, tr);
    this.subjects = [...this.tracks.keys()].sort((a, b) => a - b);
    const byAgent = new Map<number, TraceGaze[]>();
    for (const g of trace.gazes) {
      let l = byAgent.get(g.agent);
      if (!l) byAgent.set(g.agent, (l = []));
      l.push(g);
    }
    for (const [agent, list] of byAgent) {
      list.sort((a, b) => a.start - b.start || a.id - b.id);
      this.gazes.set(agent, { list, starts: list.map((g) => g.start) });
    }
    let end = trace.durationS;
    for (const tr of this.tracks.values()) end = Math.max(end, tr.t[tr.t.length - 1]!);
    this.durationS = end;
  }

  /** The gaze of `agent` running at time t (start <= t < end; a zero-length gaze only at its instant), or null. */
  gazeAt(agent: number, t: number): TraceGaze | null {
    const g = this.gazes.get(agent);
    if (!g) return null;
    const i = lastAtOrBefore(g.starts, t);
    for (let k = i; k >= 0 && k >= i - 2; k--) {
      const c = g.list[k]!;
      if (c.start <= t && (t < c.end || (c.start === c.end && t === c.start))) return c;
    }
    return null;
  }

  /** The pose of `agent` at time t, or null when it is not present then. */
  poseAt(agent: number, t: number): ReplayPose | null {
    const tr = this.tracks.get(agent);
    if (!tr) return null;
    const n = tr.t.length;
    if (t < tr.t[0]! || t > tr.t[n - 1]!) return null;
    const i = Math.max(0, lastAtOrBefore(tr.t, t));
    const j = Math.min(n - 1, i + 1);
    const span = tr.t[j]! - tr.t[i]!;
    const f = span > 0 ? Math.min(1, Math.max(0, (t - tr.t[i]!) / span)) : 0;
    return {
      uid: agent,
      x: lerp(tr.x[i]!, tr.x[j]!, f),
      y: lerp(tr.y[i]!, tr.y[j]!, f),
      bodyYaw: lerpAngle(tr.bodyYaw[i]!, tr.bodyYaw[j]!, f),
      torsoYaw: lerp(tr.torsoYaw[i]!, tr.torsoYaw[j]!, f),
      headYaw: lerp(tr.headYaw[i]!, tr.headYaw[j]!, f),
      headPitch: lerp(tr.headPitch[i]!, tr.headPitch[j]!, f),
      eyeYaw: lerp(tr.eyeYaw[i]!, tr.eyeYaw[j]!, f),
      eyePitch: lerp(tr.eyePitch[i]!, tr.eyePitch[j]!, f),
      lid: lerp(tr.lid[i]!, tr.lid[j]!, f),
      gaze: this.gazeAt(agent, t),
    };
  }

  /** Poses of every subject present at time t, ascending uid. */
  posesAt(t: number): ReplayPose[] {
    const out: ReplayPose[] = [];
    for (const uid of this.subjects) {
      const p = this.poseAt(uid, t);
      if (p) out.push(p);
    }
    return out;
  }
}

/** The World's gaze mode code of a trace gaze direction. */
export function gazeModeCode(direction: GazeModeName): number {
  return GazeMode[direction] ?? GazeMode.none;
}
