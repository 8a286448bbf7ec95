import { chromium } from 'playwright-core';
import { serveDirectory, CHROMIUM_ARGS } from './tests/e2e/browser';
const { server, url } = await serveDirectory('/work/main/dist');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS, headless: true });
const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
const page = await ctx.newPage();
const T0 = Date.now();
const log = (...a: unknown[]) => console.log(((Date.now() - T0) / 1000).toFixed(1), ...a);
await page.goto(url + '?scene=street&seed=3&speed=4', { waitUntil: 'load' });
log('loaded');
await page.waitForFunction(() => (window as any).__idleGaze !== undefined, undefined, { timeout: 30000 });
await page.evaluate(() => (window as any).__idleGaze.ready);
log('ready');
for (let i = 0; i < 8; i++) { await page.waitForTimeout(2000); log(await page.evaluate(() => JSON.stringify({ t: (window as any).__idleGaze.app.sim.time.toFixed(1), ...(window as any).__idleGaze.app.stats }))); }
await browser.close(); server.close();
