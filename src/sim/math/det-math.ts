/**
 * Deterministic trigonometry from +, -, *, / and sqrt only (all correctly rounded by IEEE 754),
 * so that every JavaScript engine computes the same bits. Math.sin, Math.cos and Math.atan2 are
 * not required by the language to be identical across engines; anything in the simulation that
 * decides, moves or is written to a trace uses these instead. Angles are in radians.
 *
 * Accuracy: |error| < 2e-9 rad for atan2, < 1e-12 for sin/cos (ample for gaze and steering).
 */

export const PI = 3.141592653589793;
export const TWO_PI = 6.283185307179586;
export const HALF_PI = 1.5707963267948966;
export const DEG = PI / 180;

/** Wraps an angle to (-PI, PI]. */
export function wrapAngle(a: number): number {
  if (a > PI || a <= -PI) {
    a = a - TWO_PI * Math.floor((a + PI) / TWO_PI);
    if (a <= -PI) a += TWO_PI;
  }
  return a;
}

/** sin on the reduced interval [-PI/4, PI/4] (Taylor to x^15). */
function sinKernel(x: number): number {
  const x2 = x * x;
  return x * (1 + x2 * (-1 / 6 + x2 * (1 / 120 + x2 * (-1 / 5040 + x2 * (1 / 362880 + x2 * (-1 / 39916800 + x2 * (1 / 6227020800 + x2 * (-1 / 1307674368000))))))));
}

/** cos on the reduced interval [-PI/4, PI/4] (Taylor to x^16). */
function cosKernel(x: number): number {
  const x2 = x * x;
  return 1 + x2 * (-1 / 2 + x2 * (1 / 24 + x2 * (-1 / 720 + x2 * (1 / 40320 + x2 * (-1 / 3628800 + x2 * (1 / 479001600 + x2 * (-1 / 87178291200 + x2 / 20922789888000)))))));
}

/** Deterministic sine of an angle in radians. */
export function dsin(a: number): number {
  const q = Math.round(a / HALF_PI);
  const r = a - q * HALF_PI;
  const m = ((q % 4) + 4) % 4;
  // m 0: sin r, 1: cos r, 2: -sin r, 3: -cos r (one call site per kernel, so that callers inline it).
  const v = (m & 1) === 0 ? sinKernel(r) : cosKernel(r);
  return m < 2 ? v : -v;
}

/** Deterministic cosine of an angle in radians. */
export function dcos(a: number): number {
  const q = Math.round(a / HALF_PI);
  const r = a - q * HALF_PI;
  const m = ((q % 4) + 4) % 4;
  // m 0: cos r, 1: -sin r, 2: -cos r, 3: sin r.
  const v = (m & 1) === 0 ? cosKernel(r) : sinKernel(r);
  return m === 0 || m === 3 ? v : -v;
}

/**
 * dcos(a) and dsin(a), the same bits, into out[i] and out[i + 1]: one argument reduction, and no
 * number returned (V8 boxes a number returned from a call it does not inline; hot loops that need
 * both call this).
 */
export function dsincos(a: number, out: Float64Array, i: number): void {
  const q = Math.round(a / HALF_PI);
  const r = a - q * HALF_PI;
  const m = ((q % 4) + 4) % 4;
  const s = sinKernel(r);
  const c = cosKernel(r);
  if (m === 0) { out[i] = c; out[i + 1] = s; }
  else if (m === 1) { out[i] = -s; out[i + 1] = c; }
  else if (m === 2) { out[i] = -c; out[i + 1] = -s; }
  else { out[i] = s; out[i + 1] = -c; }
}

/** atan on [0, 1] by argument halving twice and an odd series (converges fast for |t| <= 0.2). */
function atanUnit(t: number): number {
  // Halve the angle twice: atan(t) = 2 atan(t / (1 + sqrt(1 + t^2))).
  let u = t / (1 + Math.sqrt(1 + t * t));
  u = u / (1 + Math.sqrt(1 + u * u));
  const u2 = u * u;
  let term = u;
  let sum = u;
  for (let k = 3; k <= 23; k += 2) {
    term *= -u2;
    sum += term / k;
  }
  return 4 * sum;
}

/** Deterministic atan2(y, x) in (-PI, PI]. */
export function datan2(y: number, x: number): number {
  if (x === 0 && y === 0) return 0;
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  let a = ay <= ax ? atanUnit(ay / ax) : HALF_PI - atanUnit(ax / ay);
  if (x < 0) a = PI - a;
  return y < 0 ? -a : a;
}

/** Deterministic asin for |s| <= 1. */
export function dasin(s: number): number {
  const c = Math.sqrt(Math.max(0, 1 - s * s));
  return datan2(s, c);
}

/** Rounds to a fixed number of decimals for traces (deterministic: uses only * / and Math.round). */
export function roundTo(v: number, decimals: number): number {
  const f = 10 ** decimals;
  return Math.round(v * f) / f;
}

/** Clamps v into [lo, hi]. */
export function clamp(v: number, lo: number, hi: number): number {
  return v < lo ? lo : v > hi ? hi : v;
}
