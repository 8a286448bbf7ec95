import { BufferGeometry, DynamicDrawUsage, Float32BufferAttribute, LineBasicMaterial, LineSegments, type BufferAttribute } from 'three';
import { Flag, GazeMode, type World } from '../sim/world/world';
import { eyeCentre, type MutablePoint3 } from './eye-point';
import { ReasonCode, type GazeReasonTracker } from './gaze-reason-tracker';
import { nextPowerOfTwo } from './instanced-pool';
import { Palette, linearRgb } from './palette';

const COLORS: readonly (readonly [number, number, number])[] = [
  linearRgb(Palette.gazeUnknown),
  linearRgb(Palette.gazeChoice),
  linearRgb(Palette.gazeFallback),
  linearRgb(Palette.gazeInterrupted),
];

/**
 * One line per subject from the eyes to the point its gaze aims at (world.gazePoint), coloured by
 * the current gaze's reason (green chosen target, blue fallback direction, red after an
 * interruption, grey unknown). All lines are one merged LineSegments buffer: one draw call.
 */
export class GazeLinesView {
  readonly object: LineSegments;
  private readonly geometry = new BufferGeometry();
  private capacity = 0;
  private readonly eye: MutablePoint3 = { x: 0, y: 0, z: 0 };
  /** `all`: every subject; `selected`: the selected person only; `off`: none. */
  mode: 'off' | 'selected' | 'all' = 'all';
  /** Height of seated people (see PeopleView.seatedHeightM). */
  seatedHeightM = -1;
  /** Lines drawn in the last update. */
  drawn = 0;

  constructor() {
    this.object = new LineSegments(this.geometry, new LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.9, depthWrite: false, toneMapped: false }));
    this.object.name = 'gaze-lines';
    this.object.frustumCulled = false;
    this.object.renderOrder = 9;
    this.grow(64);
  }

  private grow(lines: number): void {
    if (lines <= this.capacity) return;
    this.capacity = nextPowerOfTwo(lines, 64);
    const pos = new Float32BufferAttribute(new Float32Array(this.capacity * 6), 3);
    const col = new Float32BufferAttribute(new Float32Array(this.capacity * 6), 3);
    pos.setUsage(DynamicDrawUsage);
    col.setUsage(DynamicDrawUsage);
    this.geometry.setAttribute('position', pos);
    this.geometry.setAttribute('color', col);
  }

  update(world: World, reasons: GazeReasonTracker, selectedSlot: number): void {
    this.grow(world.count);
    const pos = this.geometry.getAttribute('position') as BufferAttribute;
    const col = this.geometry.getAttribute('color') as BufferAttribute;
    const P = pos.array as Float32Array;
    const C = col.array as Float32Array;
    let n = 0;
    const need = Flag.active | Flag.person;
    const lo = this.mode === 'selected' ? Math.max(0, selectedSlot) : 0;
    const hi = this.mode === 'off' ? 0 : this.mode === 'selected' ? (selectedSlot >= 0 ? selectedSlot + 1 : 0) : world.count;
    for (let i = lo; i < hi; i++) {
      const f = world.flags[i]!;
      if ((f & need) !== need) continue;
      if (this.mode === 'all' && (f & Flag.subject) === 0) continue;
      if (world.gazeMode[i] === GazeMode.none) continue;
      eyeCentre(world, i, this.seatedHeightM, this.eye);
      const o = n * 6;
      P[o] = this.eye.x;
      P[o + 1] = this.eye.y;
      P[o + 2] = this.eye.z;
      P[o + 3] = world.gazePointX[i]!;
      P[o + 4] = world.gazePointH[i]!;
      P[o + 5] = -world.gazePointY[i]!;
      const c = COLORS[reasons.reasonOf(world.uid[i]!)] ?? COLORS[ReasonCode.unknown]!;
      C[o] = c[0];
      C[o + 1] = c[1];
      C[o + 2] = c[2];
      C[o + 3] = c[0];
      C[o + 4] = c[1];
      C[o + 5] = c[2];
      n++;
    }
    for (const a of [pos, col]) {
      a.clearUpdateRanges();
      a.addUpdateRange(0, n * 6);
      a.needsUpdate = true;
    }
    this.geometry.setDrawRange(0, n * 2);
    this.object.visible = n > 0;
    this.drawn = n;
  }

  dispose(): void {
    this.geometry.dispose();
    (this.object.material as LineBasicMaterial).dispose();
  }
}
