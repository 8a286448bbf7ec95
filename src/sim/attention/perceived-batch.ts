import { newBuffer } from '../world/world';
import type { PerceivedSet } from './potential-targets';

/** The typed arrays of a PerceivedBatch, as handed to another thread (over SharedArrayBuffers). */
export interface PerceivedBatchArrays {
  /** Per job: first entry, and entry count (-1: the job did not fit, or failed). */
  start: Int32Array;
  count: Int32Array;
  slot: Int32Array;
  uid: Int32Array;
  kind: Uint8Array;
  zone: Int8Array;
  area: Uint8Array;
  view: Uint8Array;
  distM: Float64Array;
  dx: Float64Array;
  dy: Float64Array;
  closingMps: Float64Array;
}

/**
 * The perceived sets of many subjects in one step, one after another in flat typed arrays: what a
 * simulation thread hands back (PerceptionOffload). Job j's entries are the fields `perceive`
 * writes (slot, uid, kind, zone, area, view, distM, dx, dy, closingMps), in its order; `take`
 * leaves a PerceivedSet as `perceive` would have, except that the geometry of its entries (distM,
 * dx, dy, view: read only for the target a decision picks) stays here until
 * PerceivedSet.fetchGeometry asks for it: the batch is written by another core, and each cache line
 * read from it costs a transfer. Capacities are fixed at construction; a job that does not fit is
 * marked (count -1) and its subject perceives on its own.
 */
export class PerceivedBatch {
  readonly a: PerceivedBatchArrays;
  readonly jobCapacity: number;
  readonly entryCapacity: number;

  constructor(a: PerceivedBatchArrays) {
    this.a = a;
    this.jobCapacity = a.count.length;
    this.entryCapacity = a.slot.length;
  }

  /** A batch for `jobs` jobs and `entries` entries in all, over SharedArrayBuffers if `shared`. */
  static create(jobs: number, entries: number, shared: boolean): PerceivedBatch {
    const buf = (bytes: number): ArrayBuffer => newBuffer(bytes, shared);
    return new PerceivedBatch({
      start: new Int32Array(buf(4 * jobs)),
      count: new Int32Array(buf(4 * jobs)),
      slot: new Int32Array(buf(4 * entries)),
      uid: new Int32Array(buf(4 * entries)),
      kind: new Uint8Array(buf(entries)),
      zone: new Int8Array(buf(entries)),
      area: new Uint8Array(buf(entries)),
      view: new Uint8Array(buf(entries)),
      distM: new Float64Array(buf(8 * entries)),
      dx: new Float64Array(buf(8 * entries)),
      dy: new Float64Array(buf(8 * entries)),
      closingMps: new Float64Array(buf(8 * entries)),
    });
  }

  /**
   * Stores `set` as job `j`'s result, right after job j - 1's (j = 0: from the start). Returns the
   * entries it needed beyond the capacity (0: stored; else the job is marked, count -1).
   */
  put(j: number, set: PerceivedSet): number {
    const a = this.a;
    const from = j === 0 ? 0 : a.start[j - 1]! + Math.max(0, a.count[j - 1]!);
    const n = set.count;
    a.start[j] = from;
    if (from + n > this.entryCapacity) {
      a.count[j] = -1;
      return from + n - this.entryCapacity;
    }
    for (let i = 0; i < n; i++) {
      const k = from + i;
      a.slot[k] = set.slot[i]!;
      a.uid[k] = set.uid[i]!;
      a.kind[k] = set.kind[i]!;
      a.zone[k] = set.zone[i]!;
      a.area[k] = set.area[i]!;
      a.view[k] = set.view[i]!;
      a.distM[k] = set.distM[i]!;
      a.dx[k] = set.dx[i]!;
      a.dy[k] = set.dy[i]!;
      a.closingMps[k] = set.closingMps[i]!;
    }
    a.count[j] = n;
    return 0;
  }

  /** Job `j`'s perceived set into `out`, as `perceive` leaves it (geometry on demand); false if the job is marked (not stored). */
  take(j: number, out: PerceivedSet): boolean {
    const a = this.a;
    const n = a.count[j]!;
    if (n < 0) return false;
    const from = a.start[j]!;
    out.clear();
    out.ensureCapacity(n);
    for (let i = 0; i < n; i++) {
      const k = from + i;
      out.slot[i] = a.slot[k]!;
      out.uid[i] = a.uid[k]!;
      out.kind[i] = a.kind[k]!;
      out.zone[i] = a.zone[k]!;
      out.area[i] = a.area[k]!;
      out.closingMps[i] = a.closingMps[k]!;
    }
    out.count = n;
    out.resetDecision(0, n);
    out.geometry = a;
    out.geometryBase = from;
    return true;
  }
}
