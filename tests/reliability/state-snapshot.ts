import { createHash } from 'node:crypto';
import type { SimEvent } from '../../src/sim/events/gaze-event';
import type { Simulation } from '../../src/sim/simulation';

/**
 * A digest of everything observable about a running simulation: its clock, its configuration
 * (as JSON) and every typed array and counter of the world. Two equal digests mean the state
 * was not touched. Test helper (node crypto), not part of the core.
 */
export function simDigest(sim: Simulation): string {
  const h = createHash('sha256');
  h.update(`t=${sim.time};step=${sim.stepIndex};`);
  h.update(JSON.stringify(sim.config));
  const w = sim.world as unknown as Record<string, unknown>;
  for (const k of Object.keys(w).sort()) {
    const v = w[k];
    if (ArrayBuffer.isView(v)) {
      h.update(k);
      h.update(new Uint8Array(v.buffer, v.byteOffset, v.byteLength));
    } else if (typeof v === 'number') {
      h.update(`${k}=${v};`);
    } else if (Array.isArray(v)) {
      h.update(`${k}=${JSON.stringify(v)};`);
    }
  }
  return h.digest('hex');
}

/** Records the events of a simulation as a running SHA-256 over their JSON (for "continues identically" checks). */
export class EventDigest {
  private readonly h = createHash('sha256');
  count = 0;
  constructor(sim: Simulation) {
    sim.on((e: SimEvent) => {
      this.count++;
      this.h.update(JSON.stringify(e));
      this.h.update('\n');
    });
  }
  digest(): string {
    return this.h.copy().digest('hex');
  }
}
