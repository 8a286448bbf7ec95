import type { TraceProfile } from './trace-format';

/** What the recorder can ask the behaviour for: a profile per subject uid (optional method). */
interface ProfileSource {
  profileOf?: (uid: number) => unknown;
  /** IdleGazeSystem.inspect(ctx, slot): its `profile` field. */
  inspect?: (ctx: unknown, slot: number) => unknown;
}

function pick(o: Record<string, unknown>, ...keys: string[]): unknown {
  for (const k of keys) if (k in o) return o[k];
  return undefined;
}

/**
 * The profile of a subject as the trace stores it (personality and glance style), read from the
 * behaviour's optional `profileOf(uid)`, else from `inspect(ctx, slot).profile`; null when the behaviour has none (yet) for that uid.
 * Accepts `{ personality: 'extrovert'|'introvert', glanceStyle: 'short'|'long' }` or the boolean
 * forms `{ extrovert: boolean, shortGlancer: boolean }`.
 */
export function profileFromBehaviour(behaviour: unknown, uid: number, ctx?: unknown, slot?: number): TraceProfile | null {
  const src = behaviour as ProfileSource | null;
  if (!src) return null;
  let p: unknown = null;
  if (typeof src.profileOf === 'function') p = src.profileOf(uid);
  else if (typeof src.inspect === 'function' && ctx !== undefined && slot !== undefined && slot >= 0) {
    const ins = src.inspect(ctx, slot) as { uid?: unknown; profile?: unknown } | null;
    if (ins && ins.uid === uid) p = ins.profile;
  }
  if (p === null || typeof p !== 'object') return null;
  const o = p as Record<string, unknown>;
  let personality = pick(o, 'personality');
  if (personality === undefined) {
    const e = pick(o, 'extrovert', 'isExtrovert');
    if (typeof e === 'boolean') personality = e ? 'extrovert' : 'introvert';
  }
  let glanceStyle = pick(o, 'glanceStyle', 'glance', 'style');
  if (glanceStyle === undefined) {
    const s = pick(o, 'shortGlancer', 'isShortGlancer');
    if (typeof s === 'boolean') glanceStyle = s ? 'short' : 'long';
  }
  if ((personality !== 'extrovert' && personality !== 'introvert') || (glanceStyle !== 'short' && glanceStyle !== 'long')) return null;
  return { personality, glanceStyle };
}
