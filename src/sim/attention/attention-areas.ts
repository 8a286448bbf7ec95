import { View } from '../perception/visual-field';

/**
 * The paper's basic attention model: three areas from the intersection of social and visual
 * perception (our reading of its Fig. 2, see MODEL.md):
 * - Area 1: in the central view and sensed socially (intimate to public, outside the blind cones).
 * - Area 2: in the peripheral view (not central) and sensed socially.
 * - Area 3: perceived by one system only: seen but not sensed (the extra zone, or inside a blind
 *   cone while the head is turned toward it), or sensed but outside the view.
 * Returns 0 when neither system perceives the entity.
 */
export function attentionArea(sensed: boolean, view: number): 0 | 1 | 2 | 3 {
  if (sensed) {
    if (view === View.central) return 1;
    if (view === View.peripheral) return 2;
    return 3;
  }
  return view === View.none ? 0 : 3;
}
