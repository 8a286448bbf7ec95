import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { screenshotDiff, screenshotStats, startBrowser, type E2EBrowser } from './browser';

/**
 * The built app in headless Chromium (software WebGL): both scenes draw a real picture without
 * console errors, overlays change the picture, clicking a person opens the inspector with that
 * person's data, draw calls do not grow with the crowd (10x, and 10,000 people), the page stays
 * responsive while 10,000 people simulate, and a missing WebGL gives a message, not a blank page.
 * Screenshots go to test-results/screenshots/ (git-ignored) for a reviewer to look at.
 */

const SHOTS = join(process.cwd(), 'test-results', 'screenshots');
let b: E2EBrowser;

beforeAll(async () => {
  mkdirSync(SHOTS, { recursive: true });
  b = await startBrowser();
});

afterAll(async () => {
  await b?.close();
});

type Stats = { drawCalls: number; triangles: number; people: number; subjects: number; fps: number; simMs: number; frames: number; time: number; paused: boolean; crashed: string | null; selectedUid: number | null };

const stats = (page: Page) => page.evaluate(() => window.__idleGaze!.stats()) as Promise<Stats>;

/** Waits until `n` more frames have been drawn. */
async function frames(page: Page, n: number): Promise<void> {
  const start = await page.evaluate(() => window.__idleGaze!.framesDrawn());
  await page.waitForFunction((s) => window.__idleGaze!.framesDrawn() >= s, start + n, { timeout: 60_000 });
}

/** Waits until the simulation has reached `t` simulated seconds. */
async function simTime(page: Page, t: number): Promise<void> {
  await page.waitForFunction((tt) => window.__idleGaze!.app!.sim.time >= tt, t, { timeout: 60_000 });
}

const shotCanvas = (page: Page) => page.locator('#viewport-canvas').screenshot();

describe('the sandbox in the browser', () => {
  it('draws each scene (non-blank, no console errors) and saves screenshots with overlays on', async () => {
    for (const scene of ['street', 'busstop'] as const) {
      const page = await b.open(`?scene=${scene}`);
      await simTime(page, 1.5);
      await frames(page, 2);
      const plain = await shotCanvas(page);
      writeFileSync(join(SHOTS, `${scene}.png`), plain);
      const s = await screenshotStats(page, plain);
      // A flat or nearly flat picture (blank canvas, clear colour only) has a luminance variance near 0.
      expect(s.variance, `${scene} luminance variance`).toBeGreaterThan(150);
      expect(s.distinct, `${scene} distinct colours`).toBeGreaterThan(200);
      const st = await stats(page);
      expect(st.people).toBeGreaterThan(10);
      expect(st.crashed).toBeNull();
      expect(page.url()).toContain(`scene=${scene}`);
      expect(await page.evaluate(() => window.__idleGaze!.stats().scene)).toBe(scene);

      // Overlays for the first subject (selected), and gaze lines for all: the reviewer's screenshot.
      await page.evaluate(() => {
        const h = window.__idleGaze!;
        h.app!.select(h.subjects()[0]!);
        for (const n of ['view-cones', 'proxemic-rings', 'blind-cones', 'attention-areas', 'potential-targets'] as const) h.view!.setOverlay(n, 'selected');
      });
      await frames(page, 2);
      const withOverlays = await page.screenshot();
      writeFileSync(join(SHOTS, `${scene}-overlays.png`), withOverlays);
      expect(b.consoleErrors(page), `${scene} console errors`).toEqual([]);
      await page.close();
    }
  });

  it('toggling an overlay changes the picture, and toggling it back restores it', async () => {
    const page = await b.open('?scene=busstop');
    await simTime(page, 1);
    await page.evaluate(() => window.__idleGaze!.app!.setPaused(true));
    await frames(page, 2);
    const before = await shotCanvas(page);
    await page.selectOption('#overlay-proxemic-rings', 'all');
    await frames(page, 2);
    const on = await shotCanvas(page);
    await page.selectOption('#overlay-proxemic-rings', 'off');
    await frames(page, 2);
    const after = await shotCanvas(page);
    const changed = await screenshotDiff(page, before, on);
    const restored = await screenshotDiff(page, before, after);
    // Rings around 9 subjects cover well over 0.5% of the picture; a paused scene redraws identically.
    expect(changed).toBeGreaterThan(0.005);
    expect(restored).toBeLessThan(0.001);
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('clicking a person selects them and the inspector shows their data', async () => {
    const page = await b.open('?scene=busstop');
    await simTime(page, 2);
    await page.evaluate(() => window.__idleGaze!.app!.setPaused(true));
    await frames(page, 1);
    // A subject drawn in the open part of the viewport with nobody else within 1 m (so the click is unambiguous).
    const target = await page.evaluate(() => {
      const h = window.__idleGaze!;
      const w = h.app!.sim.world;
      for (const uid of h.subjects()) {
        const s = h.app!.slotOf(uid);
        let alone = true;
        for (let i = 0; i < w.count; i++) {
          if (i === s || !w.isActive(i) || (w.flags[i]! & 4) === 0) continue;
          if (Math.hypot(w.posX[i]! - w.posX[s]!, w.posY[i]! - w.posY[s]!) < 1) alone = false;
        }
        const p = h.screenPointOf(uid);
        if (alone && p && p.x > 360 && p.x < 900 && p.y > 90 && p.y < 700) return { uid, ...p };
      }
      return null;
    });
    expect(target, 'a subject standing alone in view').not.toBeNull();
    await page.mouse.click(target!.x, target!.y);
    await page.waitForSelector('#inspector:not(.hidden)', { timeout: 10_000 });
    expect((await stats(page)).selectedUid).toBe(target!.uid);
    await frames(page, 2);
    await page.waitForFunction((uid) => document.getElementById('inspector')?.getAttribute('data-uid') === String(uid), target!.uid, { timeout: 10_000 });
    const title = await page.textContent('#inspector-title');
    expect(title).toContain(`#${target!.uid}`);
    const expected = await page.evaluate((uid) => {
      const i = window.__idleGaze!.app!.inspect(uid);
      return i ? { personality: i.profile.personality, glance: i.profile.glanceStyle } : null;
    }, target!.uid);
    expect(expected, 'the gaze model inspects the subject').not.toBeNull();
    const profile = await page.textContent('#inspector-profile');
    expect(profile).toContain(expected!.personality);
    expect(profile).toContain(expected!.glance);
    expect(await page.textContent('#inspector')).toContain('Potential targets');
    // Esc deselects and hides the inspector.
    await page.keyboard.press('Escape');
    await page.waitForSelector('#inspector.hidden', { state: 'attached', timeout: 10_000 });
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('draw calls stay the same for a crowd ten times larger, and for 10,000 people; the page stays responsive', async () => {
    const overlays = 'overlays=view-cones:all,proxemic-rings:all,blind-cones:all,attention-areas:all';
    const measure = async (query: string, settleS: number) => {
      const page = await b.open(`${query}&${overlays}`, { viewport: { width: 800, height: 500 } });
      await simTime(page, settleS);
      await frames(page, 2);
      const r = await page.evaluate(() => ({ s: window.__idleGaze!.stats(), layers: window.__idleGaze!.drawnLayers() }));
      return { page, stats: r.s as unknown as Stats, layers: r.layers };
    };
    const small = await measure('?scene=street&scale=1', 3);
    const large = await measure('?scene=street&scale=10', 3);
    expect(large.stats.people).toBeGreaterThan(small.stats.people * 5);
    // Every drawn layer is one draw call, whatever the crowd: calls = layers, and the same layers give the same calls.
    expect(small.stats.drawCalls).toBe(small.layers.length);
    expect(large.stats.drawCalls).toBe(large.layers.length);
    const common = small.layers.filter((l) => large.layers.includes(l));
    if (common.length === small.layers.length && common.length === large.layers.length) expect(large.stats.drawCalls).toBe(small.stats.drawCalls);
    else expect(Math.abs(large.stats.drawCalls - small.stats.drawCalls)).toBeLessThanOrEqual(Math.abs(large.layers.length - small.layers.length));
    await small.page.close();
    await large.page.close();

    // 10,000 people (street ambient flows x 550 plus its subjects), simulated time-sliced on the main thread.
    const page = await b.open('?scene=street&scale=550', { viewport: { width: 800, height: 500 } });
    await frames(page, 2);
    const s10k = await stats(page);
    const layers10k = await page.evaluate(() => window.__idleGaze!.drawnLayers());
    expect(s10k.people).toBeGreaterThanOrEqual(9000);
    expect(s10k.drawCalls).toBe(layers10k.length);
    expect(s10k.drawCalls).toBeLessThanOrEqual(small.stats.drawCalls + 4);
    // Responsiveness: a click on the help button shows the popover within a bound while 10k people simulate.
    const t0 = Date.now();
    await page.click('#help-button');
    await page.waitForSelector('#help:not(.hidden)', { timeout: 10_000 });
    const clickMs = Date.now() - t0;
    // Main-thread gaps: the longest wait of a 0 ms timer over ~2 s (one step plus one frame at most).
    const maxGapMs = await page.evaluate(
      () =>
        new Promise<number>((done) => {
          let last = performance.now();
          let max = 0;
          const end = last + 2000;
          const tick = () => {
            const now = performance.now();
            max = Math.max(max, now - last);
            last = now;
            if (now < end) setTimeout(tick, 0);
            else done(max);
          };
          setTimeout(tick, 0);
        }),
    );
    const after = await stats(page);
    console.log(`10k: people ${s10k.people}, draw calls ${s10k.drawCalls} (small crowd ${small.stats.drawCalls}, 10x ${large.stats.drawCalls}), sim step ${after.simMs.toFixed(1)} ms, fps ${after.fps.toFixed(1)}, click ${clickMs} ms, max main-thread gap ${maxGapMs.toFixed(0)} ms`);
    expect(after.crashed).toBeNull();
    expect(after.time).toBeGreaterThan(s10k.time);
    // Bounds for a software renderer on 2 shared cores: generous, but they fail if stepping ever blocks for seconds.
    expect(clickMs).toBeLessThan(5000);
    expect(maxGapMs).toBeLessThan(4000);
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('shows a clear message instead of a blank page when WebGL is unavailable', async () => {
    const page = await b.open('', {
      waitReady: false,
      initScript: () => {
        const orig = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
          if (type === 'webgl' || type === 'webgl2' || type === 'experimental-webgl') return null;
          return (orig as (this: HTMLCanvasElement, t: string, ...r: unknown[]) => RenderingContext | null).call(this, type, ...rest);
        } as typeof HTMLCanvasElement.prototype.getContext;
      },
    });
    await page.waitForSelector('#webgl-error', { timeout: 20_000 });
    const text = await page.textContent('#webgl-error');
    expect(text).toContain('WebGL');
    expect(await page.locator('#viewport-canvas').count()).toBe(0);
    expect(await page.evaluate(() => window.__idleGaze!.error)).toContain('webgl');
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });
});
