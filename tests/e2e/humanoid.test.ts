import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { createProceduralHumanoid } from '../../src/lib/three';
import { exportGlb, makeTestVrm } from '../lib/three/gltf-in-node';
import { startBrowser, type E2EBrowser } from './browser';

let b: E2EBrowser;
beforeAll(async () => {
  b = await startBrowser();
});
afterAll(async () => {
  await b?.close();
});

/** Lid closure that counts as closed: a blink's peak falls between two 60 Hz steps, so a short one's sampled top can be below 1. */
const CLOSED = 0.85;

/**
 * Brings the selected subject's lids to `want` and waits for the face view to draw them: open, by
 * single steps until they are (they mostly are); closed, by running at half speed until a blink
 * starts (lids above 0 at a frame), then single steps while the lids close, until CLOSED (a blink
 * lasts 0.1-0.4 s; one whose peak was passed by then is left for the next).
 */
async function bringLids(page: Page, want: 'closed' | 'open'): Promise<number> {
  return page.evaluate(async ([want, closed]) => {
    const h = window.__idleGaze!, app = h.app!, w = app.sim.world;
    const lid = () => w.lid[app.selectedSlot()]!;
    const frames = (k: number) => new Promise<void>((ok) => { const n0 = h.view!.humanoids.faceFrames; const f = () => (h.view!.humanoids.faceFrames >= n0 + k ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); });
    if (want === 'closed') {
      app.setTimeScale(0.5);
      for (let attempt = 0; attempt < 8 && lid() < closed; attempt++) {
        for (let i = 0; i < 60 && lid() > 0; i++) app.stepOnce();
        app.setPaused(false);
        await new Promise<void>((ok) => { const f = () => (lid() > 0 ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); });
        app.setPaused(true);
        let last = -1;
        while (lid() < closed && lid() > last) { last = lid(); app.stepOnce(); }
      }
    } else {
      for (let i = 0; i < 60 && lid() > 0; i++) app.stepOnce();
    }
    await frames(2);
    return lid();
  }, [want, CLOSED] as const);
}

/**
 * Shares of the pixels around the face view's two eyes (boxes of 2.4 eyeball diameters) that are
 * sclera (bright and grey: the eye white) and iris (dark), read from the face canvas itself.
 */
function eyePixels(page: Page): Promise<{ white: number; dark: number; eyes: number }> {
  return page.evaluate(() => {
    const panel = window.__idleGaze!.view!.humanoids;
    const eyes = panel.face.eyePoints()!;
    const canvas = panel.face.canvas;
    const c = document.createElement('canvas');
    c.width = canvas.width;
    c.height = canvas.height;
    const g = c.getContext('2d')!;
    g.drawImage(canvas, 0, 0);
    let white = 0, dark = 0, n = 0;
    const r = Math.round(canvas.height * 0.03);
    for (const e of eyes) {
      const px = g.getImageData(Math.round(e.x - r), Math.round(e.y - r), 2 * r, 2 * r).data;
      for (let i = 0; i < px.length; i += 4) {
        const R = px[i]!, G = px[i + 1]!, B = px[i + 2]!, max = Math.max(R, G, B), min = Math.min(R, G, B);
        if (min > 200 && max - min < 30) white++;
        if (max < 90) dark++;
        n++;
      }
    }
    return { white: white / n, dark: dark / n, eyes: eyes.length };
  });
}

describe('The sandbox\'s rigged humanoid', () => {
  it('the face view of the selected subject shows the built-in humanoid\'s lids closing in a blink; humanoids near the camera; the user\'s own GLB and VRM', async () => {
    const page = await b.open('?scene=busstop&select=first&paused=1');
    await page.waitForFunction(() => window.__idleGaze!.view!.humanoids.faceFrames > 1);
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.status.textContent)).toBe('Character: built-in humanoid');
    expect(await bringLids(page, 'open')).toBe(0);
    const open = await eyePixels(page);
    const closedLid = await bringLids(page, 'closed');
    expect(closedLid).toBeGreaterThanOrEqual(CLOSED);
    const closed = await eyePixels(page);
    expect(open.eyes).toBe(2);
    // Open: the eye whites and irises show; closed: the lids (skin) cover them.
    expect(open.white).toBeGreaterThan(0.05);
    expect(closed.white).toBeLessThan(open.white * 0.3);
    expect(closed.dark + closed.white).toBeLessThan((open.dark + open.white) * 0.5);

    // Humanoids on the subjects near the camera, their block figures hidden.
    const near = await page.evaluate(async () => {
      const v = window.__idleGaze!.view!;
      (document.getElementById('humanoids-near') as HTMLInputElement).click();
      const f0 = v.frames;
      await new Promise<void>((ok) => { const f = () => (v.frames > f0 + 1 ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); });
      const shown = v.humanoids.crowd.group.children.filter((c) => c.visible).length;
      const hidden = v.view.people.hidden ? v.view.people.hidden.reduce((s, x) => s + x, 0) : 0;
      return { shown, hidden };
    });
    expect(near.shown).toBeGreaterThan(0);
    expect(near.hidden).toBe(near.shown);

    // The user's own character: a GLB, then a VRM (both made here from the built-in humanoid), driven as the selected subject.
    const glb = Buffer.from(await exportGlb(createProceduralHumanoid()));
    await page.setInputFiles('#character-file', { name: 'my-character.glb', mimeType: 'model/gltf-binary', buffer: glb });
    await page.waitForFunction(() => /my-character\.glb/.test(window.__idleGaze!.view!.humanoids.status.textContent ?? ''));
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.status.textContent)).toBe('Character: my-character.glb (GLB, 7 gaze bones, morph eyeBlinkLeft, eyeBlinkRight on 7 meshes)');
    const vrm = Buffer.from(await makeTestVrm());
    await page.setInputFiles('#character-file', { name: 'my-avatar.vrm', mimeType: 'application/octet-stream', buffer: vrm });
    await page.waitForFunction(() => /my-avatar\.vrm/.test(window.__idleGaze!.view!.humanoids.status.textContent ?? ''));
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.status.textContent)).toBe('Character: my-avatar.vrm (VRM 1.0, 5 gaze bones, VRM expressions blinkLeft, blinkRight)');
    // Driven as the subject (its look-at and blink expressions are checked in tests/lib/three/humanoid-gaze.test.ts).
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.face.character?.rig.drivesLids)).toBe(true);
    // A file that is not glTF is refused, saying why; the character stays.
    await page.setInputFiles('#character-file', { name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('<b>hello</b>') });
    await page.waitForFunction(() => /not loaded/.test(window.__idleGaze!.view!.humanoids.status.textContent ?? ''));
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.status.textContent)).toBe('Character: not loaded: notes.txt: not a binary glTF (GLB or VRM) file; expected the bytes "glTF" at its start');
    expect(await page.evaluate(() => window.__idleGaze!.view!.humanoids.face.character?.label)).toMatch(/^my-avatar\.vrm/);
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });
});
