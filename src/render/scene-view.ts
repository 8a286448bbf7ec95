import { Color, DirectionalLight, Fog, HemisphereLight, Scene, WebGLRenderer, type InstancedMesh, type LineSegments, type Mesh } from 'three';
import type { SimConfig } from '../sim/config/config-schema';
import type { SceneDefinition } from '../sim/scene/scene-schema';
import type { World } from '../sim/world/world';
import { AttentionAreaHelper } from './attention-area-helper';
import { BlindConeHelper } from './blind-cone-helper';
import { BusDoorsView } from './bus-doors-view';
import { CameraRig } from './camera-rig';
import { GazeLinesView } from './gaze-lines-view';
import type { GazeReasonTracker } from './gaze-reason-tracker';
import { GazeTargetHighlight } from './gaze-target-highlight';
import { LayoutView, type TileOrigins } from './layout-view';
import { SlotList, fillOverlaySlots, type OverlayFrame, type OverlayHelper, type PotentialTargetMark } from './overlay-helper';
import { Palette } from './palette';
import { PeopleView } from './people-view';
import { PersonPicker } from './person-picker';
import { PotentialTargetHelper } from './potential-target-helper';
import { PropsView } from './props-view';
import { ProxemicRingsHelper } from './proxemic-rings-helper';
import { SelectionMarker } from './selection-marker';
import { ViewConeHelper } from './view-cone-helper';

/** Names of the toggleable overlays, in toolbar order. */
export const OVERLAY_NAMES = ['view-cones', 'proxemic-rings', 'blind-cones', 'attention-areas', 'potential-targets'] as const;
export type OverlayName = (typeof OVERLAY_NAMES)[number];

/** What the scene view needs to draw one frame. */
export interface FrameInput {
  world: World;
  config: SimConfig;
  selectedSlot: number;
  reasons: GazeReasonTracker;
  potentialTargets: (slot: number) => readonly PotentialTargetMark[] | null;
}

/** Figures of the last rendered frame (from `renderer.info`). */
export interface RenderStats {
  drawCalls: number;
  triangles: number;
  people: number;
}

/**
 * The three.js view of a simulation: renderer, camera rig, lights, the static layout, and the
 * per-frame layers (props, people, gaze lines, target highlights, overlays, selection). It only
 * reads the world; `render(frame)` updates every layer from the world's arrays and draws.
 */
export class SceneView {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly rig: CameraRig;
  readonly picker = new PersonPicker();
  readonly people = new PeopleView();
  readonly props = new PropsView();
  readonly gazeLines = new GazeLinesView();
  readonly targetHighlight = new GazeTargetHighlight();
  readonly selection = new SelectionMarker();
  readonly busDoors = new BusDoorsView();
  readonly overlays: Record<OverlayName, OverlayHelper>;
  private layout: LayoutView | null = null;
  private readonly frameData: OverlayFrame;
  stats: RenderStats = { drawCalls: 0, triangles: 0, people: 0 };

  constructor(readonly canvas: HTMLCanvasElement) {
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: false, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio || 1));
    this.renderer.info.autoReset = true;
    this.scene.background = new Color(Palette.background);
    this.scene.fog = new Fog(Palette.background, 90, 320);
    const hemi = new HemisphereLight(0xf4f6f8, 0x9a9484, 2.1);
    const sun = new DirectionalLight(0xffffff, 1.5);
    sun.position.set(-30, 60, 40);
    this.scene.add(hemi, sun);
    this.rig = new CameraRig(canvas, 1);
    this.overlays = {
      'view-cones': new ViewConeHelper(),
      'proxemic-rings': new ProxemicRingsHelper(),
      'blind-cones': new BlindConeHelper(),
      'attention-areas': new AttentionAreaHelper(),
      'potential-targets': new PotentialTargetHelper(),
    };
    this.scene.add(this.props.group, this.busDoors.group, this.people.group, this.gazeLines.object, this.targetHighlight.object, this.selection.object);
    for (const name of OVERLAY_NAMES) this.scene.add(this.overlays[name].object);
    this.frameData = {
      world: null as unknown as World,
      config: null as unknown as SimConfig,
      selectedSlot: -1,
      selected: new SlotList(),
      subjects: new SlotList(),
      potentialTargets: () => null,
    };
  }

  /**
   * Rebuilds the static ground for a (new) scene and its tiles, and frames the camera on `focus`
   * (sim metres) from above the middle of the road, looking along the street.
   */
  setScene(scene: SceneDefinition, tiles: TileOrigins, focus: { x: number; y: number }): void {
    if (this.layout) {
      this.scene.remove(this.layout.object);
      this.layout.dispose();
    }
    this.layout = new LayoutView(scene, tiles);
    const seated = (scene as { pedestrians?: { body?: { seatedHeightM?: number } } }).pedestrians?.body?.seatedHeightM ?? -1;
    this.people.seatedHeightM = seated;
    this.gazeLines.seatedHeightM = seated;
    this.rig.seatedHeightM = seated;
    this.busDoors.offsetsM = scene.vehicles.buses?.doorOffsetsM ?? [];
    this.scene.add(this.layout.object);
    const road = scene.layout.road;
    const roadMid = (road.yMin + road.yMax) / 2;
    if (scene.situation === 'waiting') this.rig.frame(focus.x, focus.y, focus.x + 9, road.yMin - 2.5, 11);
    else this.rig.frame(focus.x, focus.y, focus.x + 24, roadMid, 8);
  }

  resize(width: number, height: number): void {
    this.renderer.setSize(width, height, false);
    this.rig.resize(width / Math.max(1, height));
  }

  /**
   * Updates every layer from the world and draws one frame. With `updateLayers` false only the
   * camera moves and the layers keep what they showed (the last good state after a crash).
   */
  render(frame: FrameInput, updateLayers = true): void {
    const w = frame.world;
    if (!updateLayers) {
      this.rig.update(w, -1);
      this.draw();
      return;
    }
    const f = this.frameData;
    f.world = w;
    f.config = frame.config;
    f.selectedSlot = frame.selectedSlot;
    f.potentialTargets = frame.potentialTargets;
    fillOverlaySlots(w, frame.selectedSlot, f.subjects, f.selected);
    this.props.update(w);
    this.busDoors.update(w);
    this.people.update(w);
    this.gazeLines.update(w, frame.reasons, frame.selectedSlot);
    this.targetHighlight.update(w);
    for (const name of OVERLAY_NAMES) this.overlays[name].update(f);
    this.selection.update(w, frame.selectedSlot);
    this.rig.update(w, frame.selectedSlot);
    this.draw();
  }

  private draw(): void {
    this.renderer.render(this.scene, this.rig.camera);
    const info = this.renderer.info.render;
    this.stats.drawCalls = info.calls;
    this.stats.triangles = info.triangles;
    this.stats.people = this.people.people;
  }

  /** Names of every drawable object of the scene, drawn or not: a fixed set, whatever the crowd. */
  layerNames(): string[] {
    const out: string[] = [];
    this.scene.traverse((o) => {
      const m = o as Partial<Mesh & LineSegments>;
      if (m.isMesh || m.isLineSegments) out.push(o.name || o.type);
    });
    return out.sort();
  }

  /**
   * Names of the objects the renderer drew in the last frame (visible meshes and lines with
   * something to draw): each is one draw call, whatever the number of people.
   */
  drawnLayers(): string[] {
    const out: string[] = [];
    this.scene.traverseVisible((o) => {
      const m = o as Partial<InstancedMesh & LineSegments & Mesh>;
      if (!(m.isMesh || m.isLineSegments)) return;
      if (m.isInstancedMesh && (m as InstancedMesh).count === 0) return;
      const g = m.geometry!;
      if (g.drawRange.count === 0) return;
      out.push(o.name || o.type);
    });
    return out.sort();
  }

  dispose(): void {
    this.layout?.dispose();
    this.props.dispose();
    this.busDoors.dispose();
    this.people.dispose();
    this.gazeLines.dispose();
    this.targetHighlight.dispose();
    this.selection.dispose();
    for (const name of OVERLAY_NAMES) this.overlays[name].dispose();
    this.rig.dispose();
    this.renderer.dispose();
  }
}
