import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startBrowser, type E2EBrowser } from './browser';

/** What examples/walkers/main.ts exposes for this test: the simulated time and where each neck joint is drawn. */
type ExampleHook = { time(): number; heads(): { x: number; y: number }[] };
const hook = (page: Page) => page.evaluate(() => {
  const h = (window as unknown as { walkersExample: ExampleHook }).walkersExample;
  return { time: h.time(), heads: h.heads() };
});

/** Share of the pixels of each box (in the pictures' own coordinates) that differ between two same-sized PNGs by more than 8 in any channel. */
function boxDiffs(page: Page, a: Buffer, b: Buffer, boxes: { x: number; y: number; width: number; height: number }[]): Promise<number[]> {
  return page.evaluate(async ([da, db, rs]) => {
    const load = async (d: string) => {
      const img = new Image();
      img.src = `data:image/png;base64,${d}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height);
    };
    const pa = await load(da), pb = await load(db);
    return rs.map((r) => {
      let diff = 0;
      for (let y = r.y; y < r.y + r.height; y++) {
        for (let x = r.x; x < r.x + r.width; x++) {
          const i = (y * pa.width + x) * 4;
          if (Math.abs(pa.data[i]! - pb.data[i]!) > 8 || Math.abs(pa.data[i + 1]! - pb.data[i + 1]!) > 8 || Math.abs(pa.data[i + 2]! - pb.data[i + 2]!) > 8) diff++;
        }
      }
      return diff / (r.width * r.height);
    });
  }, [a.toString('base64'), b.toString('base64'), boxes] as const);
}

let b: E2EBrowser;
beforeAll(async () => {
  b = await startBrowser();
});
afterAll(async () => {
  await b?.close();
});

describe('examples/walkers: a three.js page of its own with idle gaze from the library', () => {
  it('its characters walk, and standing still they look around: the pixels of their heads change over 5 s', async () => {
    const walking = await b.open('examples/walkers/', { waitReady: false, viewport: { width: 800, height: 500 } });
    await walking.waitForFunction(() => ((window as unknown as { walkersExample?: ExampleHook }).walkersExample?.time() ?? 0) > 0.5, undefined, { timeout: 30_000 });
    const a = await hook(walking);
    await walking.waitForTimeout(1500);
    const c = await hook(walking);
    // They walk (1 to 1.4 m/s): every head has moved on the screen.
    a.heads.forEach((h, i) => expect(Math.hypot(h.x - c.heads[i]!.x, h.y - c.heads[i]!.y)).toBeGreaterThan(5));
    expect(b.consoleErrors(walking)).toEqual([]);
    await walking.close();

    // Standing still (?speed=0), only their gaze moves the heads: a box around each head on screen.
    const still = await b.open('examples/walkers/?speed=0', { waitReady: false, viewport: { width: 800, height: 500 } });
    await still.waitForFunction(() => ((window as unknown as { walkersExample?: ExampleHook }).walkersExample?.time() ?? 0) > 0.5, undefined, { timeout: 30_000 });
    const { heads } = await hook(still);
    const vp = still.viewportSize()!;
    const boxes = heads.filter((h) => h.x > 30 && h.x < vp.width - 30 && h.y > 40 && h.y < vp.height - 30).map((h) => ({ x: Math.round(h.x - 16), y: Math.round(h.y - 34), width: 32, height: 36 }));
    expect(boxes.length).toBeGreaterThanOrEqual(4);
    // One strip holding every box, shot before and after 5 s (a screenshot costs a second or two here).
    const top = Math.min(...boxes.map((r) => r.y)), bottom = Math.max(...boxes.map((r) => r.y + r.height));
    const strip = { x: 0, y: top, width: vp.width, height: bottom - top };
    const before = await still.screenshot({ clip: strip });
    await still.waitForTimeout(5000);
    const after = await still.screenshot({ clip: strip });
    const changed = await boxDiffs(still, before, after, boxes.map((r) => ({ ...r, y: r.y - top })));
    // The heads did not move (same boxes), yet what is drawn in them changed: heads turned, eyes moved, lids blinked.
    (await hook(still)).heads.forEach((h, i) => expect(Math.hypot(h.x - heads[i]!.x, h.y - heads[i]!.y)).toBeLessThan(2));
    expect(changed.filter((d) => d > 0.02).length).toBeGreaterThanOrEqual(3);
    expect(b.consoleErrors(still)).toEqual([]);
    await still.close();
  });
});
