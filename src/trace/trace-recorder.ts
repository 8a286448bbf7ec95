import { roundTo } from '../sim/math/det-math';
import type { GazeEvent, SimEvent } from '../sim/events/gaze-event';
import type { SimConfig } from '../sim/config/config-schema';
import type { SimEventListener } from '../sim/events/event-bus';
import { ENTITY_KINDS } from '../sim/world/entity-kind';
import { Flag, type World } from '../sim/world/world';
import { TRACE_DECIMALS as D, TRACE_FORMAT, TRACE_VERSION, type Trace, type TraceBlink, type TraceExposure, type TraceGaze, type TracePerson, type TracePresence, type TraceProfile, type TraceTrack } from './trace-format';
import { roundBlink, roundExposure, roundGaze, roundPresence } from './trace-rounding';
import { NdjsonTraceWriter } from './ndjson-writer';
import { profileFromBehaviour } from './trace-profile';

/** Options of a TraceRecorder. */
export interface TraceRecorderOptions {
  /**
   * Streams the trace as NDJSON text chunks to this sink while the run goes on, instead of keeping
   * it in memory (for long runs: memory stays flat). Call `end()` after `sim.finish()`.
   */
  sink?: (chunk: string) => void;
  /** Samples per track chunk line in streaming mode (default 600: one minute at 10 Hz). */
  trackChunkSamples?: number;
}

/** Growing column arrays of one subject's track. */
class TrackColumns {
  t: number[] = [];
  x: number[] = [];
  y: number[] = [];
  bodyYaw: number[] = [];
  torsoYaw: number[] = [];
  headYaw: number[] = [];
  headPitch: number[] = [];
  eyeYaw: number[] = [];
  eyePitch: number[] = [];
  lid: number[] = [];
  constructor(readonly agent: number) {}

  push(w: World, slot: number, time: number): void {
    this.t.push(roundTo(time, D.time));
    this.x.push(roundTo(w.posX[slot]!, D.metres));
    this.y.push(roundTo(w.posY[slot]!, D.metres));
    this.bodyYaw.push(roundTo(w.bodyYaw[slot]!, D.radians));
    this.torsoYaw.push(roundTo(w.torsoYaw[slot]!, D.radians));
    this.headYaw.push(roundTo(w.headYaw[slot]!, D.radians));
    this.headPitch.push(roundTo(w.headPitch[slot]!, D.radians));
    this.eyeYaw.push(roundTo(w.eyeYaw[slot]!, D.radians));
    this.eyePitch.push(roundTo(w.eyePitch[slot]!, D.radians));
    this.lid.push(roundTo(w.lid[slot]!, D.lid));
  }

  get length(): number {
    return this.t.length;
  }

  /** The samples so far as a trace track; `clear` empties the columns (streaming). */
  take(clear: boolean): TraceTrack {
    const tr: TraceTrack = {
      agent: this.agent, t: this.t, x: this.x, y: this.y, bodyYaw: this.bodyYaw, torsoYaw: this.torsoYaw,
      headYaw: this.headYaw, headPitch: this.headPitch, eyeYaw: this.eyeYaw, eyePitch: this.eyePitch, lid: this.lid,
    };
    if (clear) {
      this.t = []; this.x = []; this.y = []; this.bodyYaw = []; this.torsoYaw = []; this.headYaw = [];
      this.headPitch = []; this.eyeYaw = []; this.eyePitch = []; this.lid = [];
    }
    return tr;
  }
}

/**
 * What the recorder reads of a simulation (Simulation satisfies it): the world, the configuration,
 * the clock, the scene's name and situation, the event subscription, and the behaviour (asked for
 * profiles through its optional `profileOf(uid)`).
 */
export interface RecordableSim {
  readonly world: World;
  readonly config: SimConfig;
  readonly time: number;
  readonly stepIndex: number;
  readonly ctx: { readonly scene: { readonly name: string; readonly situation: 'waiting' | 'walking' } };
  readonly gaze: unknown;
  on(listener: SimEventListener): () => void;
}

const GENDER_NAMES = ['none', 'female', 'male'] as const;

/**
 * Records a Simulation into a Trace: subscribes to its events (gazes, blinks, spawns,
 * despawns, exposures) and, when the driver calls `sample()` after each step, samples the
 * subjects' tracks at config.trace.sampleHz (a sample at every step where
 * floor(step * sampleHz / stepHz) increases, plus one at construction). Reads the simulation
 * only. In memory mode `toTrace()` returns the trace; in streaming mode (options.sink) lines are
 * written as they complete and `end()` writes the rest.
 *
 * A recorder attached to a running simulation (the app starts a new trace segment at a live
 * configuration change) leaves out the gazes that started before it was attached: they were
 * decided under the previous configuration, and the trace's config must be the one its gazes
 * were decided under. A recorder made with the simulation (time 0) sees every gaze.
 */
export class TraceRecorder {
  private readonly people = new Map<number, TracePerson>();
  private readonly gazes: TraceGaze[] = [];
  private readonly openGazes = new Map<number, GazeEvent>();
  private readonly blinks: TraceBlink[] = [];
  private readonly exposures: TraceExposure[] = [];
  private readonly presence: TracePresence[] = [];
  private readonly tracks = new Map<number, TrackColumns>();
  private readonly unsubscribe: () => void;
  private readonly writer: NdjsonTraceWriter | null;
  private readonly chunk: number;
  private readonly sampleHz: number;
  private readonly stepHz: number;
  private lastSampleStep = -1;
  /** Start of the open gaze of each agent whose start this recorder saw. */
  private readonly openStartOf = new Map<number, number>();
  private counts = { people: 0, gazes: 0, blinks: 0, exposures: 0, samples: 0, presence: 0 };
  private ended = false;

  constructor(private readonly sim: RecordableSim, options: TraceRecorderOptions = {}) {
    const cfg = sim.config;
    this.stepHz = cfg.stepHz;
    this.sampleHz = cfg.trace.tracks ? cfg.trace.sampleHz : 0;
    this.chunk = Math.max(1, options.trackChunkSamples ?? 600);
    this.writer = options.sink ? new NdjsonTraceWriter(options.sink) : null;
    this.writer?.header({
      format: TRACE_FORMAT, version: TRACE_VERSION, seed: cfg.seed, scene: String(sim.ctx.scene.name),
      situation: sim.ctx.scene.situation, stepHz: cfg.stepHz, sampleHz: this.sampleHz, config: cfg,
    });
    const w = sim.world;
    for (let s = 0; s < w.count; s++) if (w.isActive(s)) this.register(s, w.bornAt[s]!);
    this.unsubscribe = sim.on((e) => this.onEvent(e));
    this.sampleNow();
  }

  private register(slot: number, time: number): void {
    const w = this.sim.world;
    if (!w.has(slot, Flag.person)) return;
    const uid = w.uid[slot]!;
    if (this.people.has(uid)) return;
    const subject = w.has(slot, Flag.subject);
    this.people.set(uid, {
      uid,
      kind: ENTITY_KINDS[w.kind[slot]!] ?? 'person',
      gender: GENDER_NAMES[w.gender[slot]!] ?? 'none',
      subject,
      profile: subject ? this.profileOf(uid, slot) : null,
      bornS: roundTo(time, D.time),
      leftS: null,
    });
  }

  /**
   * Profiles of subjects still present that have none yet (registered before their behaviour drew
   * one, and never sampled because tracks are off): looked up from the behaviour by their slot now.
   */
  private fillMissingProfiles(): void {
    const w = this.sim.world;
    for (let s = 0; s < w.count; s++) {
      if (!w.isActive(s) || !w.has(s, Flag.subject)) continue;
      const p = this.people.get(w.uid[s]!);
      if (p && p.subject && p.profile === null) p.profile = this.profileOf(p.uid, s);
    }
  }

  private profileOf(uid: number, slot: number): TraceProfile | null {
    return profileFromBehaviour(this.sim.gaze, uid, this.sim.ctx, slot);
  }

  private onEvent(e: SimEvent): void {
    switch (e.type) {
      case 'gaze-start':
        this.openGazes.set(e.gaze.id, e.gaze);
        this.openStartOf.set(e.gaze.agent, e.gaze.start);
        return;
      case 'gaze-end': {
        // Only gazes whose start this recorder saw (a gaze's start event always comes first).
        if (!this.openGazes.delete(e.gaze.id)) return;
        this.openStartOf.delete(e.gaze.agent);
        const g = roundGaze(e.gaze);
        this.counts.gazes++;
        if (this.writer) this.writer.gaze(g);
        else this.gazes.push(g);
        return;
      }
      case 'blink': {
        const b = roundBlink(e.blink);
        this.counts.blinks++;
        if (this.writer) this.writer.blink(b);
        else this.blinks.push(b);
        return;
      }
      case 'exposure': {
        const x = roundExposure(e.agent, e.time, e.exposureS);
        this.counts.exposures++;
        if (this.writer) this.writer.exposure(x);
        else this.exposures.push(x);
        return;
      }
      case 'presence': {
        // Only the intervals of gazes this recorder saw start (the gazes it keeps); the simulation
        // emits a gaze's interval just before its end.
        if (this.openStartOf.get(e.agent) !== e.start) return;
        const x = roundPresence(e.agent, e.key, e.start, e.end);
        this.counts.presence++;
        if (this.writer) this.writer.presence(x);
        else this.presence.push(x);
        return;
      }
      case 'spawn':
        this.register(e.slot, e.time);
        return;
      case 'despawn': {
        const p = this.people.get(e.uid);
        if (!p) return;
        if (p.subject && p.profile === null) p.profile = this.profileOf(e.uid, e.slot);
        p.leftS = roundTo(e.time, D.time);
        if (this.writer) {
          this.flushTrack(e.uid, true);
          this.tracks.delete(e.uid);
          this.writer.person(p);
          this.counts.people++;
          this.people.delete(e.uid);
        }
        return;
      }
    }
  }

  /** Call after every simulation step: samples the subjects' tracks when a sample is due. */
  sample(): void {
    if (this.sampleHz <= 0) return;
    const s = this.sim.stepIndex;
    if (s === this.lastSampleStep) return;
    const due = Math.floor((s * this.sampleHz) / this.stepHz) > Math.floor(((s - 1) * this.sampleHz) / this.stepHz);
    if (due) this.sampleNow();
  }

  private sampleNow(): void {
    if (this.sampleHz <= 0) return;
    this.lastSampleStep = this.sim.stepIndex;
    const w = this.sim.world;
    const time = this.sim.time;
    for (let s = 0; s < w.count; s++) {
      if ((w.flags[s]! & (Flag.active | Flag.subject)) !== (Flag.active | Flag.subject)) continue;
      const uid = w.uid[s]!;
      if (!this.people.has(uid)) this.register(s, w.bornAt[s]!);
      const p = this.people.get(uid);
      if (p && p.subject && p.profile === null) p.profile = this.profileOf(uid, s);
      let tr = this.tracks.get(uid);
      if (!tr) {
        tr = new TrackColumns(uid);
        this.tracks.set(uid, tr);
      }
      tr.push(w, s, time);
      this.counts.samples++;
      if (this.writer && tr.length >= this.chunk) this.flushTrack(uid, false);
    }
  }

  private flushTrack(uid: number, _final: boolean): void {
    const tr = this.tracks.get(uid);
    if (!tr || tr.length === 0 || !this.writer) return;
    this.writer.track(tr.take(true));
  }

  /** Open gazes (not yet ended) as trace records with endCause null, ascending id. */
  private openGazeRecords(): TraceGaze[] {
    const ids = [...this.openGazes.keys()].sort((a, b) => a - b);
    return ids.map((id) => roundGaze(this.openGazes.get(id)!));
  }

  /** The trace so far (memory mode). Call after sim.finish() for a complete trace. */
  toTrace(): Trace {
    if (this.writer) throw new Error('TraceRecorder is streaming to a sink; use end() instead of toTrace()');
    const cfg = this.sim.config;
    const gazes = [...this.gazes, ...this.openGazeRecords()].sort((a, b) => a.id - b.id);
    this.fillMissingProfiles();
    const people = [...this.people.values()].sort((a, b) => a.uid - b.uid).map((p) => ({ ...p }));
    const uids = [...this.tracks.keys()].sort((a, b) => a - b);
    const subjects = uids.map((u) => {
      const tr = this.tracks.get(u)!.take(false);
      return { ...tr, t: [...tr.t], x: [...tr.x], y: [...tr.y], bodyYaw: [...tr.bodyYaw], torsoYaw: [...tr.torsoYaw], headYaw: [...tr.headYaw], headPitch: [...tr.headPitch], eyeYaw: [...tr.eyeYaw], eyePitch: [...tr.eyePitch], lid: [...tr.lid] };
    });
    return {
      format: TRACE_FORMAT,
      version: TRACE_VERSION,
      seed: cfg.seed,
      scene: String(this.sim.ctx.scene.name),
      situation: this.sim.ctx.scene.situation,
      durationS: roundTo(this.sim.time, D.time),
      stepHz: cfg.stepHz,
      config: JSON.parse(JSON.stringify(cfg)) as Trace['config'],
      people,
      gazes,
      blinks: this.blinks.map((b) => ({ ...b })),
      exposures: this.exposures.map((x) => ({ ...x, exposureS: { ...x.exposureS } })),
      presence: this.presence.map((x) => ({ ...x })),
      tracks: { sampleHz: this.sampleHz, subjects },
    };
  }

  /** Streaming mode: writes the remaining people, open gazes and track samples, then the end line. Idempotent. */
  end(): void {
    if (!this.writer) throw new Error('TraceRecorder is not streaming; use toTrace()');
    if (this.ended) return;
    this.ended = true;
    for (const g of this.openGazeRecords()) {
      this.counts.gazes++;
      this.writer.gaze(g);
    }
    this.fillMissingProfiles();
    const uids = [...this.people.keys()].sort((a, b) => a - b);
    for (const u of uids) {
      this.writer.person(this.people.get(u)!);
      this.counts.people++;
    }
    const tuids = [...this.tracks.keys()].sort((a, b) => a - b);
    for (const u of tuids) this.flushTrack(u, true);
    this.writer.end(roundTo(this.sim.time, D.time), this.counts);
    this.unsubscribe();
  }

  /** Stops listening to the simulation. */
  dispose(): void {
    this.unsubscribe();
  }
}
