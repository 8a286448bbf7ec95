/** States of a bus at its stop. */
export const BusState = { approach: 0, opening: 1, dwell: 2, closing: 3, leaving: 4 } as const;

/** Timetable and door timing of the scene's buses, seconds. */
export interface BusTiming {
  dwellS: number;
  doorS: number;
}

/**
 * Advances the door state machine of one bus by `dt` seconds. `atStop`: the bus stands at its stop
 * (centre within half a metre of stopX and nearly stopped). Writes the new state, timer and door
 * opening (0 closed .. 1 open) into the arrays at `slot`; returns true when the doors have just
 * become fully open (the moment people start to get off).
 */
export function stepBusDoors(state: Uint8Array, timer: Float64Array, door: Float64Array, slot: number, atStop: boolean, dt: number, timing: BusTiming): boolean {
  const s = state[slot]!;
  if (s === BusState.approach) {
    if (atStop) { state[slot] = BusState.opening; timer[slot] = 0; }
    return false;
  }
  if (s === BusState.leaving) return false;
  const t = timer[slot]! + dt;
  timer[slot] = t;
  if (s === BusState.opening) {
    door[slot] = t >= timing.doorS ? 1 : t / timing.doorS;
    if (t >= timing.doorS) { state[slot] = BusState.dwell; timer[slot] = 0; return true; }
  } else if (s === BusState.dwell) {
    if (t >= timing.dwellS) { state[slot] = BusState.closing; timer[slot] = 0; }
  } else if (s === BusState.closing) {
    door[slot] = t >= timing.doorS ? 0 : 1 - t / timing.doorS;
    if (t >= timing.doorS) { state[slot] = BusState.leaving; timer[slot] = 0; }
  }
  return false;
}

/** Seconds of dwell left before the doors start to close (0 unless the doors are open). */
export function dwellLeftS(state: number, timer: number, timing: BusTiming): number {
  return state === BusState.dwell ? timing.dwellS - timer : 0;
}
