import type { SimConfig } from '../config/config-schema';
import { dcos, DEG } from '../math/det-math';

/**
 * Visual perception (CADIA Populus): a central and a peripheral view cone about the HEAD's facing
 * (`World.headWorldYaw`: body + torso + head yaw), both up to the view range. Full angles come
 * from `config.perception.view` (central 60, peripheral 200 degrees by default, assumed from
 * human vision). Cheapest test first: range, then the central cone, then the peripheral one,
 * each a dot product against a precomputed cosine.
 */

/** Where an entity falls in the visual field. */
export const View = { none: 0, central: 1, peripheral: 2 } as const;

/** Precomputed visual-field parameters. */
export interface VisualFieldParams {
  /** cos(centralDeg / 2). */
  centralCos: number;
  /** cos(peripheralDeg / 2). */
  peripheralCos: number;
  /** The cone covers the full circle (>= 360 degrees). */
  centralAll: boolean;
  peripheralAll: boolean;
  /** View range, metres. */
  rangeM: number;
}

/** Builds the parameters from `config.perception.view` (once per configuration). */
export function visualFieldParams(v: SimConfig['perception']['view']): VisualFieldParams {
  return {
    centralCos: dcos((v.centralDeg / 2) * DEG),
    peripheralCos: dcos((v.peripheralDeg / 2) * DEG),
    centralAll: v.centralDeg >= 360,
    peripheralAll: v.peripheralDeg >= 360,
    rangeM: v.rangeM,
  };
}

/**
 * View class of the offset (dx, dy) (metres, entity minus subject, length `distM`) for a head
 * facing the unit vector (hx, hy): View.central, View.peripheral (outside central) or View.none.
 * Cone edges count as inside. An entity at distance 0 counts as central.
 */
export function viewClassOf(dx: number, dy: number, distM: number, hx: number, hy: number, p: VisualFieldParams): number {
  if (distM > p.rangeM) return View.none;
  // cos(angle between offset and head facing) * |d|
  const along = dx * hx + dy * hy;
  if (p.centralAll || along >= p.centralCos * distM) return View.central;
  if (p.peripheralAll || along >= p.peripheralCos * distM) return View.peripheral;
  return View.none;
}
