import type { World } from '../world/world';
import { scanNonFinite, type NonFiniteHit } from './scan-non-finite';

/** Thrown when a simulation's state holds NaN or Infinity; lists where. */
export class NonFiniteStateError extends Error {
  constructor(readonly hits: NonFiniteHit[], when: string) {
    super(`Non-finite state ${when}:\n${hits.map((h) => `  - ${h.path} = ${h.value}`).join('\n')}`);
    this.name = 'NonFiniteStateError';
  }
}

/**
 * Checks every floating-point typed array of the world (all slots up to its capacity, live or
 * reused) and every numeric field of it for NaN and Infinity; throws NonFiniteStateError naming
 * the array and slot. `extra` adds other state to scan (systems, index), keyed by a name.
 * `when` says at what simulated time or step the check ran, for the message. With
 * `extraNanOnly`, the extra state is checked for NaN only (infinities allowed there as sentinels).
 */
export function assertFiniteState(world: World, extra: Record<string, unknown> = {}, when = '', options: { extraNanOnly?: boolean } = {}): void {
  const hits = scanNonFinite(world, 'world');
  for (const name of Object.keys(extra)) {
    if (hits.length >= 20) break;
    hits.push(...scanNonFinite(extra[name], name, { nanOnly: options.extraNanOnly === true }));
  }
  if (hits.length > 0) throw new NonFiniteStateError(hits, when);
}
