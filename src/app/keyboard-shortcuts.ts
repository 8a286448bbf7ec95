import type { AppController } from './app-controller';
import { TIME_SCALES } from './toolbar';

/** What the shortcuts drive in the view. */
export interface ShortcutTarget {
  toggleOverlays(): void;
  toggleCameraMode(mode: 'follow' | 'first-person'): void;
  escape(): void;
  toggleHelp(): void;
}

/**
 * Binds the keyboard shortcuts listed in help-popover.ts on `window`. Keys typed into form fields
 * (the panel's inputs) are left alone. Returns an unbind function.
 */
export function bindShortcuts(app: AppController, view: ShortcutTarget, scenes: readonly string[]): () => void {
  const onKey = (e: KeyboardEvent) => {
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    let handled = true;
    switch (e.key) {
      case ' ':
        app.togglePause();
        break;
      case '.':
      case 'n':
      case 'N':
        app.stepOnce();
        break;
      case '1':
      case '2': {
        const name = scenes[Number(e.key) - 1];
        if (name && name !== app.scene.name) app.setScene(name);
        break;
      }
      case 'o':
      case 'O':
        view.toggleOverlays();
        break;
      case 'f':
      case 'F':
        view.toggleCameraMode('follow');
        break;
      case 'v':
      case 'V':
        view.toggleCameraMode('first-person');
        break;
      case '+':
      case '=': {
        const i = TIME_SCALES.indexOf(app.timeScale as (typeof TIME_SCALES)[number]);
        app.setTimeScale(TIME_SCALES[Math.min(TIME_SCALES.length - 1, (i < 0 ? 2 : i) + 1)]!);
        break;
      }
      case '-': {
        const i = TIME_SCALES.indexOf(app.timeScale as (typeof TIME_SCALES)[number]);
        app.setTimeScale(TIME_SCALES[Math.max(0, (i < 0 ? 2 : i) - 1)]!);
        break;
      }
      case 'Escape':
        view.escape();
        break;
      case '?':
        view.toggleHelp();
        break;
      default:
        handled = false;
    }
    if (handled) e.preventDefault();
  };
  window.addEventListener('keydown', onKey);
  return () => window.removeEventListener('keydown', onKey);
}
