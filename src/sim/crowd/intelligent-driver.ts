/** Parameters of the Intelligent Driver Model: max acceleration, comfortable braking (m/s^2), jam gap (m), time headway (s). */
export interface IdmParams {
  accelMps2: number;
  brakeMps2: number;
  minGapM: number;
  headwayS: number;
}

/**
 * Acceleration of a vehicle by the Intelligent Driver Model (Treiber, Hennecke, Helbing 2000),
 * m/s^2: free-road term toward the desired speed `v0` and an interaction term with the leader
 * `gap` metres ahead (bumper to bumper) closing at `dv` m/s. Keeps distance to the car ahead and
 * stops smoothly behind a standing obstacle (a stopped bus, a stop line before a crossing).
 * Pass gap = Infinity for a free road. Uses only + - * / and sqrt (deterministic).
 */
export function idmAccel(v: number, v0: number, gap: number, dv: number, p: IdmParams): number {
  const r = v0 > 0 ? v / v0 : 1;
  const r2 = r * r;
  const free = 1 - r2 * r2;
  if (gap === Infinity) return p.accelMps2 * free;
  const sStar = p.minGapM + Math.max(0, v * p.headwayS + (v * dv) / (2 * Math.sqrt(p.accelMps2 * p.brakeMps2)));
  const g = gap > 0.1 ? gap : 0.1;
  const q = sStar / g;
  return p.accelMps2 * (free - q * q);
}
