import { OVERLAY_BASE_H } from './layout-view';
import { Group, MeshBasicMaterial, MeshLambertMaterial, RingGeometry, type BufferGeometry } from 'three';
import { Gender } from '../sim/world/entity-kind';
import { Flag, type World } from '../sim/world/world';
import { writeYawPitchMatrix } from './coords';
import { InstancedPool } from './instanced-pool';
import { Palette, linearRgb } from './palette';
import {
  EYE_FWD,
  EYE_HALF_SPACING,
  EYE_UP,
  type FigureDetail,
  type FigureFit,
  fitFigure,
  HIP_H,
  NECK_H,
  eyeGeometry,
  femaleLegsGeometry,
  headGeometry,
  lidGeometry,
  maleLegsGeometry,
  seatedLegsGeometry,
  torsoGeometry,
} from './person-figure-geometry';

/** Above this many people the figures use the low level of detail. */
export const LOW_DETAIL_PEOPLE = 3000;

const SKIN = Palette.skin.map(linearRgb);
const FEMALE = linearRgb(Palette.female);
const MALE = linearRgb(Palette.male);
const NEUTRAL = linearRgb(Palette.unknownGender);
const FEMALE_LEGS = linearRgb(Palette.femaleLegs);
const MALE_LEGS = linearRgb(Palette.maleLegs);


/**
 * Every person of the world drawn as a stylised figure with one InstancedMesh per part
 * (legs by gender, torso, head by gender, eyes, lids, subject marker), so the number of draw
 * calls stays the same for any crowd size. `update(world)` writes the instance matrices straight
 * from the world's realisation arrays (body yaw, torso yaw, head yaw and pitch, eye yaw and
 * pitch, lid closure) and allocates nothing.
 */
export class PeopleView {
  readonly group = new Group();
  private readonly legsF: InstancedPool;
  private readonly legsM: InstancedPool;
  private readonly legsSeated: InstancedPool;
  /**
   * Height (m) the crowd gives seated people (scene pedestrians.body.seatedHeightM): a person of
   * this height is drawn sitting, hips at the seat, instead of as a small standing figure.
   */
  seatedHeightM = -1;
  private readonly fit: FigureFit = { scale: 1, dh: 0, seated: false };
  private readonly torso: InstancedPool;
  private readonly headF: InstancedPool;
  private readonly headM: InstancedPool;
  private readonly eyes: InstancedPool;
  private readonly lids: InstancedPool;
  private readonly markers: InstancedPool;
  private readonly pools: InstancedPool[];
  /** Number of people drawn in the last update (those drawn by someone else, `hidden`, included). */
  people = 0;
  /** Slots drawn by another view (a rigged humanoid stands there): 1 skips the figure; null draws everyone. */
  hidden: Uint8Array | null = null;
  /** Current level of detail (see FigureDetail); switches at LOW_DETAIL_PEOPLE. */
  detail: FigureDetail = 'high';
  private readonly geometries: Record<FigureDetail, BufferGeometry[]>;

  constructor() {
    this.group.name = 'people';
    const lambertVC = new MeshLambertMaterial({ vertexColors: true });
    const g = this.group;
    this.legsF = new InstancedPool('legs-female', femaleLegsGeometry(), lambertVC, g);
    this.legsM = new InstancedPool('legs-male', maleLegsGeometry(), lambertVC, g);
    this.legsSeated = new InstancedPool('legs-seated', seatedLegsGeometry(), lambertVC, g, { color: true });
    this.torso = new InstancedPool('torso', torsoGeometry(), lambertVC, g, { color: true });
    this.headF = new InstancedPool('head-female', headGeometry(true), lambertVC, g, { color: true });
    this.headM = new InstancedPool('head-male', headGeometry(false), lambertVC, g, { color: true });
    this.eyes = new InstancedPool('eyes', eyeGeometry(), new MeshBasicMaterial({ vertexColors: true }), g);
    this.lids = new InstancedPool('lids', lidGeometry(), lambertVC, g, { color: true });
    const ring = new RingGeometry(0.3, 0.38, 24).rotateX(-Math.PI / 2);
    this.markers = new InstancedPool(
      'subject-markers',
      ring,
      new MeshBasicMaterial({ color: Palette.subjectMarker, transparent: true, opacity: 0.85, depthWrite: false, toneMapped: false }),
      g,
    );
    this.pools = [this.legsF, this.legsM, this.legsSeated, this.torso, this.headF, this.headM, this.eyes, this.lids, this.markers];
    const parts = [this.legsF, this.legsM, this.torso, this.headF, this.headM, this.eyes];
    this.geometries = {
      high: parts.map((p) => p.geometry),
      low: [femaleLegsGeometry('low'), maleLegsGeometry('low'), torsoGeometry('low'), headGeometry(true, 'low'), headGeometry(false, 'low'), eyeGeometry('low')],
    };
    this.detailParts = parts;
  }

  private readonly detailParts: InstancedPool[];

  /** Swaps the parts' geometries to the given level of detail (same parts, same draw calls). */
  setDetail(detail: FigureDetail): void {
    if (detail === this.detail) return;
    this.detail = detail;
    const geos = this.geometries[detail];
    this.detailParts.forEach((p, i) => p.setGeometry(geos[i]!));
  }

  /** Writes every person's parts from the world. */
  update(world: World): void {
    const n = world.count;
    // Level of detail by crowd size, with hysteresis so it does not flicker at the threshold.
    if (this.detail === 'high' && this.people > LOW_DETAIL_PEOPLE) this.setDetail('low');
    else if (this.detail === 'low' && this.people < LOW_DETAIL_PEOPLE * 0.8) this.setDetail('high');
    for (const p of this.pools) p.ensure(n * (p === this.eyes || p === this.lids ? 2 : 1));
    const legsF = this.legsF.matrices;
    const legsM = this.legsM.matrices;
    const legsS = this.legsSeated.matrices;
    const legsSC = this.legsSeated.colors;
    let nS = 0;
    const torso = this.torso.matrices;
    const torsoC = this.torso.colors;
    const headF = this.headF.matrices;
    const headFC = this.headF.colors;
    const headM = this.headM.matrices;
    const headMC = this.headM.colors;
    const eyes = this.eyes.matrices;
    const lids = this.lids.matrices;
    const lidsC = this.lids.colors;
    const markers = this.markers.matrices;
    let nF = 0;
    let nM = 0;
    let nLF = 0;
    let nLM = 0;
    let nT = 0;
    let nE = 0;
    let nMk = 0;
    let nL = 0;
    const { flags, posX, posY, bodyYaw, torsoYaw, headYaw, headPitch, eyeYaw, eyePitch, lid, height, gender, uid } = world;
    const needed = Flag.active | Flag.person;
    const hidden = this.hidden;
    let nHidden = 0;
    for (let i = 0; i < n; i++) {
      const f = flags[i]!;
      if ((f & needed) !== needed) continue;
      if (hidden !== null && hidden[i] === 1) { nHidden++; continue; }
      const fit = fitFigure(height[i]!, this.seatedHeightM, this.fit);
      const seated = fit.seated;
      const s = fit.scale;
      const dh = fit.dh;
      const x = posX[i]!;
      const z = -posY[i]!;
      const female = gender[i] === Gender.female;
      const by = bodyYaw[i]!;
      const ty = by + torsoYaw[i]!;
      const hy = ty + headYaw[i]!;
      const hp = headPitch[i]!;
      // Heads are counted per gender (nF, nM); legs go to the seated pool or the standing one.
      if (seated) {
        writeYawPitchMatrix(legsS, nS * 16, x, 0, z, by, 0, s, s, s);
        const lc = female ? FEMALE_LEGS : MALE_LEGS;
        legsSC[nS * 3] = lc[0];
        legsSC[nS * 3 + 1] = lc[1];
        legsSC[nS * 3 + 2] = lc[2];
        nS++;
      }
      const hi = female ? nF : nM;
      if (female) {
        if (!seated) writeYawPitchMatrix(legsF, nLF++ * 16, x, 0, z, by, 0, s, s, s);
        nF++;
      } else {
        if (!seated) writeYawPitchMatrix(legsM, nLM++ * 16, x, 0, z, by, 0, s, s, s);
        nM++;
      }
      writeYawPitchMatrix(torso, nT * 16, x, HIP_H * s + dh, z, ty, 0, s, s, female ? s * 0.88 : s);
      const tc = female ? FEMALE : gender[i] === Gender.male ? MALE : NEUTRAL;
      torsoC[nT * 3] = tc[0];
      torsoC[nT * 3 + 1] = tc[1];
      torsoC[nT * 3 + 2] = tc[2];
      nT++;
      const neckH = NECK_H * s + dh;
      const skin = SKIN[uid[i]! % SKIN.length]!;
      const hm = female ? headF : headM;
      const hc = female ? headFC : headMC;
      writeYawPitchMatrix(hm, hi * 16, x, neckH, z, hy, hp, s, s, s);
      hc[hi * 3] = skin[0];
      hc[hi * 3 + 1] = skin[1];
      hc[hi * 3 + 2] = skin[2];
      // Eyes: centre in the head frame rotated by R = Ry(hy) Rz(hp) (see coords.ts), then oriented along the gaze.
      const c = Math.cos(hy);
      const sn = Math.sin(hy);
      const cp = Math.cos(hp);
      const sp = Math.sin(hp);
      const ey = hy + eyeYaw[i]!;
      const ep = hp + eyePitch[i]!;
      const l = lid[i]!;
      for (let side = -1; side <= 1; side += 2) {
        const a = EYE_FWD * s;
        const b = EYE_UP * s;
        const cc = side * EYE_HALF_SPACING * s;
        const ex = x + c * cp * a - c * sp * b + sn * cc;
        const eh = neckH + sp * a + cp * b;
        const ez = z - sn * cp * a + sn * sp * b + c * cc;
        writeYawPitchMatrix(eyes, nE++ * 16, ex, eh, ez, ey, ep, s, s, s);
        // Only closing lids are instanced (most of the time every lid is open: nothing to draw).
        if (l > 0.02) {
          writeYawPitchMatrix(lids, nL * 16, ex, eh, ez, hy, hp, s, s * Math.min(1, l), s);
          lidsC[nL * 3] = skin[0] * 0.92;
          lidsC[nL * 3 + 1] = skin[1] * 0.92;
          lidsC[nL * 3 + 2] = skin[2] * 0.92;
          nL++;
        }
      }
      if (f & Flag.subject) writeYawPitchMatrix(markers, nMk++ * 16, x, OVERLAY_BASE_H, z, 0, 0, s, 1, s);
    }
    this.legsF.commit(nLF);
    this.headF.commit(nF);
    this.legsM.commit(nLM);
    this.legsSeated.commit(nS);
    this.headM.commit(nM);
    this.torso.commit(nT);
    this.eyes.commit(nE);
    this.lids.commit(nL);
    this.markers.commit(nMk);
    this.people = nT + nHidden;
  }

  dispose(): void {
    const geos = new Set([...this.pools.map((p) => p.geometry), ...this.geometries.high, ...this.geometries.low]);
    const mats = new Set(this.pools.map((p) => p.material));
    for (const p of this.pools) p.dispose();
    for (const g of geos) g.dispose();
    for (const m of mats) m.dispose();
  }
}
