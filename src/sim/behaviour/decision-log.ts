/**
 * The last few decisions of every agent (for the inspector), as a ring of typed arrays per slot:
 * time (s), picked target uid (0 none), its type index (255 none), normalised choice probability,
 * look probability, whether the look was declined, the resulting gaze mode, and the number of
 * potential targets. Writing allocates nothing.
 */
export class DecisionLog {
  static readonly DEPTH = 10;
  private slots = 0;
  time = new Float64Array(0);
  targetUid = new Int32Array(0);
  type = new Uint8Array(0);
  choiceP = new Float64Array(0);
  lookP = new Float64Array(0);
  declined = new Uint8Array(0);
  interrupted = new Uint8Array(0);
  mode = new Uint8Array(0);
  candidates = new Int32Array(0);
  head = new Int32Array(0);
  size = new Int32Array(0);

  ensure(n: number): void {
    if (n <= this.slots) return;
    const s = Math.max(n, this.slots * 2);
    const d = DecisionLog.DEPTH;
    const f = (a: Float64Array, k: number) => { const b = new Float64Array(s * k); b.set(a); return b; };
    const i = (a: Int32Array, k: number) => { const b = new Int32Array(s * k); b.set(a); return b; };
    const u = (a: Uint8Array, k: number) => { const b = new Uint8Array(s * k); b.set(a); return b; };
    this.time = f(this.time, d);
    this.targetUid = i(this.targetUid, d);
    this.type = u(this.type, d);
    this.choiceP = f(this.choiceP, d);
    this.lookP = f(this.lookP, d);
    this.declined = u(this.declined, d);
    this.interrupted = u(this.interrupted, d);
    this.mode = u(this.mode, d);
    this.candidates = i(this.candidates, d);
    this.head = i(this.head, 1);
    this.size = i(this.size, 1);
    this.slots = s;
  }

  clear(slot: number): void {
    if (slot < this.slots) {
      this.head[slot] = 0;
      this.size[slot] = 0;
    }
  }

  /** Records one decision of the agent in `slot`. */
  push(slot: number, timeS: number, targetUid: number, type: number, choiceP: number, lookP: number, declined: boolean, interrupted: boolean, mode: number, candidates: number): void {
    this.ensure(slot + 1);
    const d = DecisionLog.DEPTH;
    const h = this.head[slot]!;
    const k = slot * d + h;
    this.time[k] = timeS;
    this.targetUid[k] = targetUid;
    this.type[k] = type;
    this.choiceP[k] = choiceP;
    this.lookP[k] = lookP;
    this.declined[k] = declined ? 1 : 0;
    this.interrupted[k] = interrupted ? 1 : 0;
    this.mode[k] = mode;
    this.candidates[k] = candidates;
    this.head[slot] = (h + 1) % d;
    if (this.size[slot]! < d) this.size[slot]!++;
  }

  /** Storage index of the j-th oldest entry (0 <= j < size) of `slot`. */
  indexOf(slot: number, j: number): number {
    const d = DecisionLog.DEPTH;
    return slot * d + ((this.head[slot]! - this.size[slot]! + j + d) % d);
  }
}
