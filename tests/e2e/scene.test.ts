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

type Stats = { stepIndex: number; scene: string; drawCalls: number; triangles: number; people: number; subjects: number; fps: number; simMs: number; frames: number; time: number; paused: boolean; crashed: string | null; selectedUid: number | null };

const stats = (page: Page) => page.evaluate(() => window.__idleGaze!.stats()) as Promise<Stats>;

/** Waits until `n` more frames have been drawn. */
async function frames(page: Page, n: number): Promise<void> {
  const start = await page.evaluate(() => window.__idleGaze!.framesDrawn());
  await page.waitForFunction((s) => window.__idleGaze!.framesDrawn() >= s, start + n, { timeout: 60_000 });
}

/**
 * Runs `s` simulated seconds at once and pauses (the frame rate of a software renderer on a busy
 * machine must not decide what the tests see).
 */
async function advancePaused(page: Page, s: number): Promise<void> {
  await page.evaluate((ss) => {
    const app = window.__idleGaze!.app!;
    app.setPaused(true);
    app.advance(ss);
  }, s);
}

/**
 * The canvas as shown, with the HTML laid over it (the counter's live fps text, toolbar, inspector,
 * notices) masked by a solid box, so that two shots of a paused scene compare equal.
 */
const shotCanvas = (page: Page) =>
  page.locator('#viewport-canvas').screenshot({
    mask: ['#counter', '#toolbar', '#inspector', '#notices', '#help'].map((sel) => page.locator(sel)),
    maskColor: '#000000',
  });

describe('the sandbox in the browser', () => {
  const VIEW = { width: 1024, height: 640 };

  it('street: a non-blank picture without console errors; an overlay changes the picture and toggling it back restores it', async () => {
    const page = await b.open('?scene=street', { viewport: VIEW });
    expect(page.url()).toContain('scene=street');
    await advancePaused(page, 3);
    await frames(page, 2);
    const plain = await shotCanvas(page);
    writeFileSync(join(SHOTS, 'street.png'), plain);
    const s = await screenshotStats(page, plain);
    // A blank canvas (clear colour only) has a luminance variance near 0 and a handful of colours.
    expect(s.variance, 'luminance variance').toBeGreaterThan(150);
    expect(s.distinct, 'distinct colours').toBeGreaterThan(200);
    const st = await stats(page);
    expect(st.scene).toBe('street');
    expect(st.people).toBeGreaterThan(10);
    expect(st.crashed).toBeNull();

    await page.selectOption('#overlay-proxemic-rings', 'all');
    await frames(page, 2);
    const on = await shotCanvas(page);
    await page.selectOption('#overlay-proxemic-rings', 'off');
    await frames(page, 2);
    const after = await shotCanvas(page);
    // Rings around 16 subjects cover well over 0.5% of the picture; a paused scene redraws identically.
    expect(await screenshotDiff(page, plain, on)).toBeGreaterThan(0.005);
    expect(await screenshotDiff(page, plain, after)).toBeLessThan(0.001);

    // The reviewer's screenshot: every overlay for the first subject, gaze lines for all.
    await page.evaluate(() => {
      const h = window.__idleGaze!;
      h.app!.select(h.subjects()[0]!);
      for (const n of ['view-cones', 'proxemic-rings', 'blind-cones', 'attention-areas', 'potential-targets'] as const) h.view!.setOverlay(n, 'selected');
    });
    await frames(page, 2);
    writeFileSync(join(SHOTS, 'street-overlays.png'), await page.screenshot());
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('bus stop: a non-blank picture; clicking a person selects them and the inspector shows their data', async () => {
    const page = await b.open('?scene=busstop', { viewport: VIEW });
    await advancePaused(page, 3);
    await frames(page, 2);
    const plain = await shotCanvas(page);
    writeFileSync(join(SHOTS, 'busstop.png'), plain);
    const s = await screenshotStats(page, plain);
    expect(s.variance, 'luminance variance').toBeGreaterThan(150);
    expect(s.distinct, 'distinct colours').toBeGreaterThan(200);
    expect((await stats(page)).scene).toBe('busstop');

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
        if (alone && p && p.x > 360 && p.x < 640 && p.y > 90 && p.y < 560) return { uid, ...p };
      }
      return null;
    });
    expect(target, 'a subject standing alone in view').not.toBeNull();
    await page.mouse.click(target!.x, target!.y);
    await page.waitForSelector('#inspector:not(.hidden)', { timeout: 20_000 });
    expect((await stats(page)).selectedUid).toBe(target!.uid);
    await page.waitForFunction((uid) => document.getElementById('inspector')?.getAttribute('data-uid') === String(uid), target!.uid, { timeout: 20_000 });
    expect(await page.textContent('#inspector-title')).toContain(`#${target!.uid}`);
    const expected = await page.evaluate((uid) => {
      const i = window.__idleGaze!.app!.inspect(uid);
      return i ? { personality: i.profile.personality, glance: i.profile.glanceStyle, gender: i.profile.gender } : null;
    }, target!.uid);
    expect(expected, 'the gaze model inspects the subject').not.toBeNull();
    const profile = await page.textContent('#inspector-profile');
    expect(profile).toContain(expected!.personality);
    expect(profile).toContain(expected!.glance);
    expect(profile).toContain(expected!.gender);
    const text = (await page.textContent('#inspector')) ?? '';
    expect(text).toContain('Potential targets');
    expect(text).toContain('Last decisions');

    // The reviewer's screenshot: the clicked subject's overlays.
    for (const n of ['view-cones', 'proxemic-rings', 'blind-cones', 'attention-areas', 'potential-targets']) await page.selectOption(`#overlay-${n}`, 'selected');
    await frames(page, 2);
    writeFileSync(join(SHOTS, 'busstop-overlays.png'), await page.screenshot());

    // Esc deselects and hides the inspector.
    await page.keyboard.press('Escape');
    await page.waitForSelector('#inspector.hidden', { state: 'attached', timeout: 20_000 });
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('draw calls stay the same for a crowd ten times larger and for 10,000 people; the page stays responsive', { timeout: 180_000 }, async () => {
    const page = await b.open('?scene=street&scale=1&paused=1&overlays=view-cones:all,proxemic-rings:all,blind-cones:all,attention-areas:all', { viewport: { width: 640, height: 400 } });
    /** Restarts at crowd scale `scale`, runs `s` seconds, draws, and reports the draw calls and the drawn layers. */
    const at = async (scale: number, s: number) => {
      await page.evaluate(([sc, ss]) => {
        const app = window.__idleGaze!.app!;
        app.restart({ ...app.config, crowd: { ...app.config.crowd, scale: sc! } });
        app.setPaused(true);
        app.advance(ss!);
      }, [scale, s]);
      await frames(page, 2);
      const r = await page.evaluate(() => ({ s: window.__idleGaze!.stats(), layers: window.__idleGaze!.drawnLayers(), all: window.__idleGaze!.layerNames() }));
      return { stats: r.s as unknown as Stats, layers: r.layers, all: r.all };
    };
    const small = await at(1, 2);
    const large = await at(10, 2);
    expect(large.stats.people).toBeGreaterThan(small.stats.people * 5);
    // The scene holds the same fixed set of drawables for any crowd; each drawn one is one draw call,
    // so calls = drawn layers <= that fixed set. (Which layers are non-empty at an instant, e.g. lids
    // mid-blink or a passing car, may differ; with the same drawn layers the calls are equal.)
    const check = (r: typeof small) => {
      expect(r.all).toEqual(small.all);
      expect(r.stats.drawCalls).toBe(r.layers.length);
      expect(r.layers.every((l) => small.all.includes(l))).toBe(true);
      expect(r.stats.drawCalls).toBeLessThanOrEqual(small.all.length);
      const same = r.layers.length === small.layers.length && r.layers.every((l, i) => l === small.layers[i]);
      if (same) expect(r.stats.drawCalls).toBe(small.stats.drawCalls);
    };
    check(small);
    check(large);

    // 10,000 people (the street's flows x 550 plus its subjects), simulated time-sliced on the main thread.
    const big = await at(550, 0.05);
    expect(big.stats.people).toBeGreaterThanOrEqual(9000);
    check(big);
    /** The longest wait of a 0 ms timer over `ms` milliseconds: how long the main thread was blocked at most. */
    const longestGap = (ms: number) =>
      page.evaluate(
        (span) =>
          new Promise<number>((done) => {
            let last = performance.now();
            let max = 0;
            const end = last + span;
            const tick = () => {
              const now = performance.now();
              max = Math.max(max, now - last);
              last = now;
              if (now < end) setTimeout(tick, 0);
              else done(max);
            };
            setTimeout(tick, 0);
          }),
        ms,
      );
    // Paused, the page only draws: the longest gap is one frame of rendering 10k people.
    const drawOnlyGap = await longestGap(3000);
    const running = await stats(page);
    await page.evaluate(() => window.__idleGaze!.app!.setPaused(false));
    const runningGap = await longestGap(4000);
    await page.waitForFunction((i) => window.__idleGaze!.app!.sim.stepIndex > i, running.stepIndex, { timeout: 120_000 });
    // A click while 10k simulate, dispatched in the page (the software renderer's frames take seconds
    // here, and playwright's pointer input waits for frames): the handler runs at the next gap.
    const t0 = Date.now();
    await page.dispatchEvent('#panel-toggle', 'click');
    const collapsed = await page.evaluate(() => document.getElementById('panel-wrap')!.classList.contains('collapsed'));
    const clickMs = Date.now() - t0;
    expect(collapsed).toBe(true);
    const after = (await stats(page)) as Stats & { simMsMax: number; stepsPerFrameMax: number };
    const fixedLayers = small.all.length;
    console.log(
      `draw calls: ${small.stats.drawCalls} (${small.stats.people} people), ${large.stats.drawCalls} (${large.stats.people}), ${big.stats.drawCalls} (${big.stats.people}); fixed drawables ${fixedLayers}; ` +
        `10k running: sim step ${after.simMs.toFixed(1)} ms (max ${after.simMsMax.toFixed(1)}), ${after.stepsPerFrameMax} steps/frame max, ${after.fps.toFixed(2)} fps; ` +
        `longest main-thread gap ${drawOnlyGap.toFixed(0)} ms paused, ${runningGap.toFixed(0)} ms running; click handled in ${clickMs} ms`,
    );
    expect(after.crashed).toBeNull();
    expect(after.time).toBeGreaterThan(running.time);
    // Time-sliced: a slow step is never followed by another in the same frame (each 10k step is over the 10 ms budget)...
    if (after.simMsMax > 10) expect(after.stepsPerFrameMax).toBe(1);
    // ...so simulating blocks the page for about one step more than drawing alone does (a loose
    // bound: a software renderer's frame time varies with the machine's load by a factor of ~1.5).
    expect(runningGap).toBeLessThan(2 * drawOnlyGap + 4 * after.simMsMax + 2000);
    // Two protocol round trips (dispatch, then read back), each waiting at most one gap.
    expect(clickMs).toBeLessThan(2 * Math.max(runningGap, drawOnlyGap) + 2000);
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });

  it('shows a clear message instead of a blank page when WebGL is unavailable', async () => {
    const page = await b.open('', {
      waitReady: false,
      viewport: { width: 640, height: 400 },
      initScript: () => {
        const orig = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
          if (type === 'webgl' || type === 'webgl2' || type === 'experimental-webgl') return null;
          return (orig as (this: HTMLCanvasElement, t: string, ...r: unknown[]) => RenderingContext | null).call(this, type, ...rest);
        } as typeof HTMLCanvasElement.prototype.getContext;
      },
    });
    await page.waitForSelector('#webgl-error', { timeout: 20_000 });
    expect(await page.textContent('#webgl-error')).toContain('needs WebGL');
    expect(await page.locator('#viewport-canvas').count()).toBe(0);
    expect(await page.evaluate(() => window.__idleGaze!.error)).toContain('webgl');
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });
});
