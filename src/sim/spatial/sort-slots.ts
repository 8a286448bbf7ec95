/** Runs up to this length are sorted by insertion (fast for the short lists queries return). */
const INSERTION_RUN = 24;

/** Insertion sort of ids[lo, hi) ascending, in place. */
function insertionSort(ids: Int32Array, lo: number, hi: number): void {
  for (let i = lo + 1; i < hi; i++) {
    const v = ids[i]!;
    let j = i - 1;
    while (j >= lo && ids[j]! > v) {
      ids[j + 1] = ids[j]!;
      j--;
    }
    ids[j + 1] = v;
  }
}

/**
 * Sorts the first `count` slot numbers of `ids` ascending, in place, allocating nothing:
 * insertion sort for short lists, otherwise a bottom-up merge sort through `scratch` (which must
 * hold at least `count` entries). Used to give grid queries the reference's ascending order.
 */
export function sortSlotsAscending(ids: Int32Array, count: number, scratch: Int32Array): void {
  sortSlotRange(ids, 0, count, scratch);
}

/**
 * Sorts `ids[from, to)` ascending, in place, allocating nothing (see sortSlotsAscending);
 * `scratch` must hold at least `to` entries (the same indices are used). Entries outside the
 * range are untouched.
 */
export function sortSlotRange(ids: Int32Array, from: number, to: number, scratch: Int32Array): void {
  if (to - from <= INSERTION_RUN) {
    insertionSort(ids, from, to);
    return;
  }
  for (let lo = from; lo < to; lo += INSERTION_RUN) insertionSort(ids, lo, Math.min(lo + INSERTION_RUN, to));
  let src = ids;
  let dst = scratch;
  for (let width = INSERTION_RUN; width < to - from; width *= 2) {
    for (let lo = from; lo < to; lo += 2 * width) {
      const mid = Math.min(lo + width, to);
      const hi = Math.min(lo + 2 * width, to);
      let a = lo;
      let b = mid;
      let o = lo;
      // Already in order (common: neighbouring cells often hold increasing slots): copy.
      if (mid >= hi || src[mid - 1]! <= src[mid]!) {
        while (a < hi) dst[o++] = src[a++]!;
        continue;
      }
      while (a < mid && b < hi) dst[o++] = src[a]! <= src[b]! ? src[a++]! : src[b++]!;
      while (a < mid) dst[o++] = src[a++]!;
      while (b < hi) dst[o++] = src[b++]!;
    }
    const t = src;
    src = dst;
    dst = t;
  }
  if (src !== ids) for (let i = from; i < to; i++) ids[i] = src[i]!;
}
