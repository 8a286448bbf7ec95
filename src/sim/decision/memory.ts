/**
 * The paper's "simple memory structure" that keeps repeated targets from being picked: per
 * subject slot, a ring of the last `capacity` target uids with the simulated time (seconds) until
 * which each is remembered. Flat typed arrays indexed by slot * capacity; no allocation per use.
 */
export class GazeMemory {
  private uids = new Int32Array(0);
  private until = new Float64Array(0);
  private head = new Int32Array(0);
  private slots = 0;

  constructor(readonly capacity: number) {}

  /** Makes room for subject slots [0, n). */
  ensure(n: number): void {
    if (n <= this.slots) return;
    const s = Math.max(n, this.slots * 2);
    const u = new Int32Array(s * this.capacity);
    u.set(this.uids);
    const t = new Float64Array(s * this.capacity);
    t.set(this.until);
    const h = new Int32Array(s);
    h.set(this.head);
    this.uids = u;
    this.until = t;
    this.head = h;
    this.slots = s;
  }

  /** Forgets everything of the subject in `slot` (a new occupant). */
  clear(slot: number): void {
    if (slot >= this.slots) return;
    const b = slot * this.capacity;
    for (let i = 0; i < this.capacity; i++) {
      this.uids[b + i] = 0;
      this.until[b + i] = 0;
    }
    this.head[slot] = 0;
  }

  /** Remembers `uid` until time `untilS` (seconds); refreshes it if already there, else overwrites the oldest. */
  remember(slot: number, uid: number, untilS: number): void {
    if (this.capacity === 0) return;
    this.ensure(slot + 1);
    const b = slot * this.capacity;
    for (let i = 0; i < this.capacity; i++) {
      if (this.uids[b + i] === uid) {
        this.until[b + i] = untilS;
        return;
      }
    }
    const h = this.head[slot]!;
    this.uids[b + h] = uid;
    this.until[b + h] = untilS;
    this.head[slot] = (h + 1) % this.capacity;
  }

  /**
   * Writes the uids `slot` remembers at time `nowS` into `out` (which must hold `capacity`
   * entries) and returns how many: `has(slot, uid, nowS)` is true exactly for these uids, so a
   * caller testing many uids compares against this short list instead.
   */
  liveUids(slot: number, nowS: number, out: Int32Array): number {
    if (slot >= this.slots) return 0;
    const b = slot * this.capacity;
    let n = 0;
    for (let i = 0; i < this.capacity; i++) {
      const u = this.uids[b + i]!;
      if (u !== 0 && this.until[b + i]! > nowS) out[n++] = u;
    }
    return n;
  }

  /** True if `uid` is remembered by `slot` at time `nowS`. */
  has(slot: number, uid: number, nowS: number): boolean {
    if (slot >= this.slots) return false;
    const b = slot * this.capacity;
    for (let i = 0; i < this.capacity; i++) if (this.uids[b + i] === uid && this.until[b + i]! > nowS) return true;
    return false;
  }

  /** Live entries of `slot` at `nowS`, oldest first (for the inspector; allocates). */
  entries(slot: number, nowS: number): { uid: number; until: number }[] {
    const out: { uid: number; until: number }[] = [];
    if (slot >= this.slots) return out;
    const b = slot * this.capacity;
    for (let k = 0; k < this.capacity; k++) {
      const i = (this.head[slot]! + k) % this.capacity;
      if (this.uids[b + i] !== 0 && this.until[b + i]! > nowS) out.push({ uid: this.uids[b + i]!, until: this.until[b + i]! });
    }
    return out;
  }
}
