import type { GazeInspection } from '../sim/behaviour/gaze-inspection';
import { ENTITY_KINDS } from '../sim/world/entity-kind';
import { Flag, GAZE_MODE_NAMES } from '../sim/world/world';
import type { AppController } from './app-controller';
import { clear, el } from './dom';

const GENDERS = ['none', 'female', 'male'];
const f2 = (v: number | null | undefined, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '–' : v.toFixed(d));
const pct = (v: number | null | undefined) => (v === null || v === undefined ? '–' : `${(v * 100).toFixed(0)}%`);

/**
 * The inspector of the selected person: identity and motion from the world, and from the gaze
 * model's `inspect()` the profile, the current gaze (target, type, zone, area, remaining time),
 * the potential targets with their probabilities, the memory and the last decisions. Plain text
 * nodes only; "not available" where the model gives nothing.
 */
export class InspectorView {
  private lastUid: number | null = null;

  constructor(private readonly root: HTMLElement, private readonly onClose: () => void) {}

  /** Redraws for the app's current selection (hides when nothing is selected). */
  update(app: AppController): void {
    const uid = app.selectedUid;
    const slot = uid === null ? -1 : app.slotOf(uid);
    if (uid === null || slot < 0) {
      if (this.lastUid !== null || !this.root.classList.contains('hidden')) {
        clear(this.root);
        this.root.classList.add('hidden');
        this.root.removeAttribute('data-uid');
      }
      this.lastUid = null;
      return;
    }
    this.lastUid = uid;
    const w = app.sim.world;
    const info = app.inspect(uid);
    clear(this.root);
    this.root.classList.remove('hidden');
    this.root.setAttribute('data-uid', String(uid));
    const close = el('button', { className: 'inspector-close', text: '×', title: 'Deselect (Esc)', attrs: { type: 'button' } });
    close.addEventListener('click', this.onClose);
    const subject = w.has(slot, Flag.subject);
    this.root.append(close, el('h2', { id: 'inspector-title', text: `${subject ? 'Subject' : 'Person'} #${uid}` }));
    const speed = Math.hypot(w.velX[slot]!, w.velY[slot]!);
    this.root.appendChild(
      this.dl('inspector-person', [
        ['kind', ENTITY_KINDS[w.kind[slot]!] ?? '?'],
        ['gender', GENDERS[w.gender[slot]!] ?? '?'],
        ['position', `${f2(w.posX[slot])}, ${f2(w.posY[slot])} m`],
        ['speed', `${f2(speed)} m/s`],
        ['gaze mode', GAZE_MODE_NAMES[w.gazeMode[slot]!] ?? '?'],
        ['lids', f2(w.lid[slot])],
      ]),
    );
    if (!info) {
      this.root.appendChild(el('p', { className: 'not-available', text: 'Gaze model inspection: not available' }));
      return;
    }
    this.section('Profile', this.dl('inspector-profile', [
      ['role', info.role],
      ['situation', info.situation],
      ['personality', info.profile.personality],
      ['glance style', info.profile.glanceStyle],
      ['gender', info.profile.gender],
      ['behaviour', String(info.behaviour)],
    ]));
    this.section('Current gaze', this.currentGaze(info));
    this.section(`Potential targets (${info.targets.filter((t) => t.potential).length} of ${info.targets.length} perceived)`, this.targets(info));
    this.section('Memory', info.memory.length === 0
      ? el('p', { text: 'empty' })
      : el('ul', { id: 'inspector-memory' }, info.memory.map((m) => el('li', { text: `#${m.uid} until ${f2(m.until, 1)} s (${f2(Math.max(0, m.until - app.sim.time), 1)} s left)` }))));
    this.section('Last decisions', this.decisions(info));
  }

  private section(title: string, body: HTMLElement): void {
    this.root.appendChild(el('section', {}, [el('h3', { text: title }), body]));
  }

  private dl(id: string, rows: [string, string][]): HTMLDListElement {
    const d = el('dl', { id });
    for (const [k, v] of rows) d.append(el('dt', { text: k }), el('dd', { text: v }));
    return d;
  }

  private currentGaze(info: GazeInspection): HTMLElement {
    const g = info.gaze;
    if (!g) return el('p', { id: 'inspector-gaze', text: 'between gazes' });
    const target = g.targetId !== null ? `#${g.targetId} (${g.targetKind ?? '?'})` : g.direction;
    return this.dl('inspector-gaze', [
      ['target', target],
      ['type', g.targetType],
      ['zone', g.zone ?? '–'],
      ['area', g.area === null ? '–' : String(g.area)],
      ['reason', g.reason],
      ['remaining', `${f2(info.remainingS)} s of ${f2(g.plannedS)} s`],
      ['choice p', pct(g.choiceP)],
      ['look p', pct(g.lookP)],
    ]);
  }

  private targets(info: GazeInspection): HTMLElement {
    const pot = info.targets.filter((t) => t.potential);
    if (pot.length === 0) return el('p', { id: 'inspector-targets', text: 'none' });
    const table = el('table', { id: 'inspector-targets' });
    table.appendChild(el('tr', {}, ['target', 'type', 'zone', 'area', 'dist', 'choice', 'look'].map((h) => el('th', { text: h }))));
    for (const t of pot.slice(0, 30)) {
      const row = el('tr', { className: t.remembered ? 'remembered' : '' }, [
        el('td', { text: `#${t.uid} ${t.kind}${t.approaching ? ' →' : ''}` }),
        el('td', { text: t.type }),
        el('td', { text: t.zone }),
        el('td', { text: String(t.area), className: `area-${t.area}` }),
        el('td', { text: `${f2(t.distanceM, 1)} m` }),
        el('td', { text: t.remembered ? 'mem' : pct(t.choiceP) }),
        el('td', { text: pct(t.lookP) }),
      ]);
      table.appendChild(row);
    }
    if (pot.length > 30) table.appendChild(el('tr', {}, [el('td', { text: `… ${pot.length - 30} more`, attrs: { colspan: '7' } })]));
    return table;
  }

  private decisions(info: GazeInspection): HTMLElement {
    if (info.decisions.length === 0) return el('p', { id: 'inspector-decisions', text: 'none yet' });
    const list = el('ol', { id: 'inspector-decisions' });
    for (const d of info.decisions.slice(-6).reverse()) {
      const what = d.targetId !== null ? `#${d.targetId} ${d.targetType ?? ''}` : 'no target';
      const flags = [d.declined ? 'declined' : '', d.interrupted ? 'interrupt' : ''].filter(Boolean).join(', ');
      list.appendChild(el('li', { text: `${f2(d.time, 1)} s: ${what} · choice ${pct(d.choiceP)} · look ${pct(d.lookP)} → ${d.result}${flags ? ` (${flags})` : ''} · ${d.candidates} candidates` }));
    }
    return list;
  }
}
