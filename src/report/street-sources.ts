import type { Trace } from '../trace/trace-format';

/** Walking decision categories (config.walking.table keys) and fallback directions (config.walking.fallback.weights keys). */
export const WALK_CATEGORIES = ['sameGender', 'oppositeGender', 'shops', 'cars', 'other'] as const;
export const WALK_FALLBACKS = ['ground', 'ahead', 'left', 'right', 'otherSide'] as const;
export type WalkCategory = (typeof WALK_CATEGORIES)[number];
export type WalkFallback = (typeof WALK_FALLBACKS)[number];

/**
 * Where the street subjects' gaze time came from, by the model's own inputs: per decision
 * category, the time on targets on the subjects' side (near) and across the street (far), and
 * per fallback direction. The calibration uses it to move each input toward the time it should
 * produce (a far-side shop counts for Table 2's Other Side, not for Shops).
 */
export interface StreetSources {
  near: Record<WalkCategory, number>;
  far: Record<WalkCategory, number>;
  fallback: Record<WalkFallback, number>;
  totalS: number;
}

export function emptySources(): StreetSources {
  const z = <K extends string>(ks: readonly K[]) => Object.fromEntries(ks.map((k) => [k, 0])) as Record<K, number>;
  return { near: z(WALK_CATEGORIES), far: z(WALK_CATEGORIES), fallback: z(WALK_FALLBACKS), totalS: 0 };
}

/** The street sources of a trace's walking gazes (random/none gazes are ignored). */
export function computeStreetSources(trace: Trace): StreetSources {
  const s = emptySources();
  for (const g of trace.gazes) {
    if (g.situation !== 'walking') continue;
    const d = g.end - g.start;
    if (g.direction === 'entity') {
      const cat = (WALK_CATEGORIES as readonly string[]).includes(g.targetType) ? (g.targetType as WalkCategory) : 'other';
      if (g.farSide) s.far[cat] += d;
      else s.near[cat] += d;
    } else if ((WALK_FALLBACKS as readonly string[]).includes(g.direction)) {
      s.fallback[g.direction as WalkFallback] += d;
    } else continue;
    s.totalS += d;
  }
  return s;
}

/** Sums the sources of several runs. */
export function poolSources(list: readonly StreetSources[]): StreetSources {
  const s = emptySources();
  for (const x of list) {
    for (const k of WALK_CATEGORIES) {
      s.near[k] += x.near[k];
      s.far[k] += x.far[k];
    }
    for (const k of WALK_FALLBACKS) s.fallback[k] += x.fallback[k];
    s.totalS += x.totalS;
  }
  return s;
}
