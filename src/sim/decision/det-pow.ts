/**
 * Deterministic power u^p for u in [0, 1] and p > 0, from +, -, *, / only (correctly rounded in
 * IEEE 754), because Math.pow, like Math.exp and Math.log, may differ in the last bits between
 * JavaScript engines. Used for the glance-style skew of duration draws and for the choice
 * sharpness. Relative error below 1e-13.
 */
const LN2 = 0.6931471805599453;
const SQRT2 = 1.4142135623730951;

/** Natural logarithm of x > 0. */
export function dlog(x: number): number {
  let k = 0;
  // Bring x into [sqrt(1/2), sqrt(2)) by exact multiplications by 2.
  while (x >= SQRT2) { x *= 0.5; k++; }
  while (x < SQRT2 / 2) { x *= 2; k--; }
  // ln x = 2 atanh(z), z = (x - 1) / (x + 1), |z| <= 0.1716.
  const z = (x - 1) / (x + 1);
  const z2 = z * z;
  let term = z;
  let sum = z;
  for (let n = 3; n <= 27; n += 2) {
    term *= z2;
    sum += term / n;
  }
  return 2 * sum + k * LN2;
}

/** e^y for finite y. */
export function dexp(y: number): number {
  if (y < -745) return 0;
  if (y > 709) return Infinity;
  const n = Math.round(y / LN2);
  const r = y - n * LN2;
  // Taylor series on |r| <= ln2 / 2.
  let term = 1;
  let sum = 1;
  for (let k = 1; k <= 20; k++) {
    term *= r / k;
    sum += term;
  }
  let s = sum;
  const step = n > 0 ? 2 : 0.5;
  for (let i = Math.abs(n); i > 0; i--) s *= step;
  return s;
}

/** Deterministic x^p for x >= 0, p > 0 (x^0 is 1). */
export function dpow(x: number, p: number): number {
  if (p === 1) return x;
  if (p === 0) return 1;
  if (x === 0) return 0;
  if (x === 1) return 1;
  if (p === 2) return x * x;
  return dexp(p * dlog(x));
}
