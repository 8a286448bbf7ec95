import type { OverlayMode } from '../render/overlay-helper';
import { OVERLAY_NAMES, type OverlayName } from '../render/scene-view';

/**
 * What a link can set (all optional): `?scene=busstop|street`, `scale=` (crowd.scale), `subjects=`,
 * `seed=`, `paused=1`, `speed=` (time scale), `trace=on|off`, `overlays=name:mode,...` (for example
 * `overlays=view-cones:all,proxemic-rings:selected`), `select=first` (select the first subject).
 */
export interface UrlOptions {
  scene: string | null;
  scale: number | null;
  subjects: number | null;
  seed: number | null;
  paused: boolean;
  speed: number | null;
  trace: 'on' | 'off' | null;
  overlays: Partial<Record<OverlayName, OverlayMode>>;
  selectFirst: boolean;
  /** Problems found in the link, shown to the user (bad values are ignored, never half-applied). */
  problems: string[];
}

function num(params: URLSearchParams, name: string, problems: string[], check: (v: number) => boolean, expected: string): number | null {
  const raw = params.get(name);
  if (raw === null || raw === '') return null;
  const v = Number(raw);
  if (!Number.isFinite(v) || !check(v)) {
    problems.push(`?${name}=${raw} ignored: expected ${expected}`);
    return null;
  }
  return v;
}

/** Parses a query string (`location.search`). */
export function parseUrlOptions(search: string, sceneNames: readonly string[]): UrlOptions {
  const p = new URLSearchParams(search);
  const problems: string[] = [];
  let scene = p.get('scene');
  if (scene !== null && !sceneNames.includes(scene)) {
    problems.push(`?scene=${scene} ignored: expected one of ${sceneNames.join(', ')}`);
    scene = null;
  }
  const overlays: Partial<Record<OverlayName, OverlayMode>> = {};
  const ov = p.get('overlays');
  if (ov) {
    for (const part of ov.split(',')) {
      const [name, mode = 'all'] = part.split(':');
      if (!(OVERLAY_NAMES as readonly string[]).includes(name ?? '') || !['off', 'selected', 'all'].includes(mode)) {
        problems.push(`?overlays entry "${part}" ignored: expected name[:off|selected|all] with name one of ${OVERLAY_NAMES.join(', ')}`);
        continue;
      }
      overlays[name as OverlayName] = mode as OverlayMode;
    }
  }
  const traceRaw = p.get('trace');
  const trace = traceRaw === 'on' || traceRaw === 'off' ? traceRaw : null;
  if (traceRaw !== null && trace === null) problems.push(`?trace=${traceRaw} ignored: expected on or off`);
  return {
    scene,
    scale: num(p, 'scale', problems, (v) => v > 0 && v <= 1000, 'a number in (0, 1000]'),
    subjects: num(p, 'subjects', problems, (v) => Number.isInteger(v) && v >= 0 && v <= 200000, 'an integer in [0, 200000]'),
    seed: num(p, 'seed', problems, (v) => Number.isInteger(v) && v >= 0 && v <= 4294967295, 'an integer in [0, 4294967295]'),
    paused: p.get('paused') === '1' || p.get('paused') === 'true',
    speed: num(p, 'speed', problems, (v) => v > 0 && v <= 16, 'a number in (0, 16]'),
    trace,
    overlays,
    selectFirst: p.get('select') === 'first',
    problems,
  };
}
