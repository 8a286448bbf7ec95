import { Color } from 'three';

/**
 * The scene's colours, as hex numbers: calm, low-saturation surroundings so that the saturated
 * overlay colours (gaze lines, cones, areas) read clearly on top.
 */
export const Palette = {
  background: 0xdfe5ea,
  ground: 0xc9cdc3,
  road: 0x6f747a,
  roadMarking: 0xe9e6da,
  sidewalk: 0xb9b6ae,
  curb: 0xa29f98,
  crossing: 0xefece2,
  facade: 0xd8cdbd,
  facadeAlt: 0xc9bfb4,
  shopWindow: 0x8fb3c4,
  shopFrame: 0x5d6670,
  shelter: 0x9aa7ad,
  shelterGlass: 0xbfd6de,
  bench: 0x8a6f55,
  sign: 0x3d6f9e,
  bin: 0x55685a,
  lamp: 0x4b5158,
  lampLight: 0xfff3c4,
  picket: 0x5a5f66,
  car: [0x9aa6b2, 0xb8a58f, 0x7f8f86, 0xa48e96, 0x8c99ab, 0xc2c0b8] as readonly number[],
  carGlass: 0x4c5a66,
  bus: 0xd2b35a,
  busDoor: 0x3b4650,
  phone: 0x222428,
  bag: 0x6b4f3a,
  /** People: torso colours by gender (female warm, male cool) and skin tones. */
  female: 0xc2717c,
  femaleLegs: 0x7a4f63,
  male: 0x4f86a0,
  maleLegs: 0x3e4d5c,
  unknownGender: 0x9a9a9a,
  skin: [0xe8c4a8, 0xd6a585, 0xb98264, 0x8d5e42] as readonly number[],
  eyeWhite: 0xf7f7f2,
  pupil: 0x1b1d22,
  subjectMarker: 0xf2a33a,
  selection: 0xffd400,
  /** Gaze lines by reason. */
  gazeChoice: 0x1f9e5a,
  gazeFallback: 0x2f6fd6,
  gazeInterrupted: 0xe0452b,
  gazeUnknown: 0x8a8f99,
  targetHighlight: 0xff7a00,
  /** Attention areas 1, 2, 3. */
  area1: 0xe8473b,
  area2: 0xf0a830,
  area3: 0x3a8fd8,
  /** Proxemic zones: intimate, personal, social, public, extra. */
  zones: [0xd7263d, 0xf46036, 0x2e294e, 0x1b998b, 0x7d8491] as readonly number[],
  viewCentral: 0x2a9d8f,
  viewPeripheral: 0x8ecae6,
  blindSocial: 0x3d405b,
  blindPublic: 0x6d597a,
} as const;

/**
 * The linear-light RGB triple of an sRGB hex colour, for writing straight into instance colour
 * buffers (three.js works in linear light and encodes to sRGB on output, as `Color.setHex` does).
 */
export function linearRgb(hex: number): [number, number, number] {
  const c = new Color(hex);
  return [c.r, c.g, c.b];
}
