import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import Ajv2020 from 'ajv/dist/2020';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { SimConfig } from '../../src/sim/config/config-schema';
import type { Trace } from '../../src/trace/trace-format';
import { startBrowser, type E2EBrowser } from './browser';

/**
 * The live panel end to end, in headless Chromium on the built app: a look probability edited
 * to 0 in the panel removes that type from the next exported trace, which validates against the
 * published schema; a malformed configuration import changes nothing; a shared link reproduces
 * the configuration in a fresh page (a tampered one is refused); an imported trace replays.
 */

let b: E2EBrowser;
/** A small viewport: software WebGL draws it faster (the panel keeps its width). */
const SMALL = { viewport: { width: 900, height: 560 } };
let exportedTrace: Buffer | null = null;

beforeAll(async () => {
  b = await startBrowser();
});
afterAll(async () => {
  await b?.close();
});

const runningConfig = (page: Page) => page.evaluate(() => JSON.parse(JSON.stringify(window.__idleGaze!.app!.config)) as SimConfig);

/**
 * Types a value into a panel field and commits it (the change event a user's Enter or Tab
 * fires). Actionability checks are skipped: they wait for animation frames, which software
 * WebGL on a loaded machine delivers only a few times a second.
 */
async function setField(page: Page, path: string, value: string): Promise<void> {
  const input = page.locator(`#panel input[data-path="${path}"]`);
  await input.evaluate((el) => {
    const d = el.closest('details');
    if (d) d.open = true;
  });
  await input.fill(value, { force: true });
  await input.dispatchEvent('change');
}

/**
 * Runs `seconds` more simulated seconds at once: pauses the app's loop and does what its loop
 * does per step (sim.step, then the trace recorder's afterStep). SwiftShader draws only a few
 * frames per second on a loaded machine, so waiting for the live loop would take minutes.
 */
async function runFor(page: Page, seconds: number): Promise<void> {
  await page.evaluate((s) => {
    const app = window.__idleGaze!.app!;
    app.setPaused(true);
    const n = Math.round(s * app.config.stepHz);
    for (let i = 0; i < n; i++) {
      app.sim.step();
      app.trace.afterStep();
    }
  }, seconds);
}

/** Clicks an export button and returns the downloaded file. */
async function download(page: Page, kind: string): Promise<{ name: string; body: Buffer }> {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30_000 }), page.locator(`#panel [data-export="${kind}"]`).click({ force: true })]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), body: readFileSync(path!) };
}

const carGazes = (t: Trace) => t.gazes.filter((g) => g.direction === 'entity' && g.targetType === 'cars').length;

describe('panel (e2e)', () => {
  it('a look probability edited to 0 removes that type from the next exported trace, which validates against the schema', async () => {
    const page = await b.open('?scene=street&seed=3', SMALL);
    // Before the edit the street's subjects do look at cars (so the check below can fail).
    await runFor(page, 6);
    const before = JSON.parse((await download(page, 'trace')).body.toString('utf8')) as Trace;
    expect(carGazes(before)).toBeGreaterThan(0);

    await setField(page, 'walking.table.cars.look', '0');
    await expect.poll(async () => (await runningConfig(page)).walking.table.cars.look).toBe(0);
    await runFor(page, 12);
    const file = await download(page, 'trace');
    expect(file.name).toMatch(/\.trace\.json$/);
    const after = JSON.parse(file.body.toString('utf8')) as Trace;
    expect(after.config.walking.table.cars.look).toBe(0);
    expect(after.gazes.length).toBeGreaterThan(20);
    expect(carGazes(after)).toBe(0);
    // Other entity types are still looked at.
    expect(after.gazes.some((g) => g.direction === 'entity')).toBe(true);

    const schema = JSON.parse(readFileSync(resolve('data/schema/trace.schema.json'), 'utf8')) as object;
    const validate = new Ajv2020({ allErrors: true, strict: false }).compile(schema);
    const ok = validate(after);
    expect(validate.errors ?? []).toEqual([]);
    expect(ok).toBe(true);
    // A broken copy must fail the schema (the check is real).
    expect(validate({ ...after, version: 2 })).toBe(false);
    exportedTrace = file.body;

    // The CSV and BML exports of the same run.
    const csv = (await download(page, 'csv')).body.toString('utf8');
    expect(csv.split('\r\n')[0]).toBe('id,agent,situation,start,end,duration,direction,targetId,targetKind,targetType,zone,area,distanceM,bearingDeg,reason,endCause');
    const bml = (await download(page, 'bml')).body.toString('utf8');
    expect(bml).toContain('<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0"');
    expect(bml).toMatch(/<gaze id="gaze-\d+" target="[^"]+" influence="(EYES|HEAD|SHOULDER)"/);
    expect(b.consoleErrors(page)).toEqual([]);
    await page.evaluate(() => localStorage.clear());
    await page.close();
  });

  it('an invalid edit is refused at the field; a malformed configuration import shows the error and changes nothing', async () => {
    const page = await b.open('?scene=street', SMALL);
    const before = await runningConfig(page);
    // Every field is there, with a tooltip giving its unit and source.
    const titles = await page.$$eval('#panel input[data-path], #panel select[data-path]', (els) => els.map((e) => [e.getAttribute('data-path'), e.getAttribute('title') ?? '']));
    expect(titles.length).toBeGreaterThan(200);
    for (const [path, title] of titles) expect(title, String(path)).toMatch(/Default from: (the paper|an outside source|our assumption)/);

    await setField(page, 'perception.zones.socialM', '-2');
    const field = page.locator('#panel input[data-path="perception.zones.socialM"]');
    await expect.poll(() => field.getAttribute('aria-invalid')).toBe('true');
    const msgId = await field.getAttribute('aria-describedby');
    expect(await page.locator(`#${msgId}`).textContent()).toMatch(/perception\.zones\.socialM: got -2/);
    expect((await runningConfig(page)).perception.zones.socialM).toBe(before.perception.zones.socialM);

    const fieldsBefore = await page.$$eval('#panel input[data-path]', (els) => els.map((e) => (e as HTMLInputElement).value));
    const bad = JSON.parse(JSON.stringify(before)) as SimConfig;
    (bad.walking.table.shops as { look: unknown }).look = 7;
    await page.setInputFiles('#import-config-input', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
    const msg = page.locator('#import-message');
    await expect.poll(() => msg.isVisible()).toBe(true);
    expect(await msg.textContent()).toMatch(/walking\.table\.shops\.look: got 7; .*1/);
    await page.setInputFiles('#import-config-input', { name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"seed": 1,') });
    await expect.poll(() => msg.textContent()).toMatch(/not valid JSON/);
    expect(await runningConfig(page)).toEqual(before);
    expect(await page.$$eval('#panel input[data-path]', (els) => els.map((e) => (e as HTMLInputElement).value))).toEqual(fieldsBefore);

    // A good import does apply (so the refusal above is meaningful).
    const good = JSON.parse(JSON.stringify(before)) as SimConfig;
    good.walking.table.shops.look = 0.5;
    await page.setInputFiles('#import-config-input', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(good)) });
    await expect.poll(async () => (await runningConfig(page)).walking.table.shops.look).toBe(0.5);
    expect(await msg.isVisible()).toBe(false);
    await page.evaluate(() => localStorage.clear());
    await page.close();
  });

  it('a shared link reproduces the configuration in a fresh page; a tampered link is refused with a message', async () => {
    const page = await b.open('?scene=street', SMALL);
    await setField(page, 'walking.table.cars.look', '0.3');
    await setField(page, 'seed', '77');
    // The seed waits for a restart; the link carries the panel's configuration, pending values included.
    await expect.poll(() => page.locator('#panel-restart-banner').isVisible()).toBe(true);
    await page.locator('#panel-share').click({ force: true });
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#config=[A-Za-z0-9_-]+$/);
    const link = await page.evaluate(() => location.href);
    const expected = await page.evaluate(() => (window as unknown as { __idleGazePanel: { model: { config: SimConfig } } }).__idleGazePanel.model.config);
    expect(expected.seed).toBe(77);
    expect((await runningConfig(page)).seed).not.toBe(77);
    await page.evaluate(() => localStorage.clear());
    await page.close();

    const fresh = await b.browser.newContext({ viewport: { width: 1280, height: 800 } });
    try {
      const p2 = await fresh.newPage();
      await p2.setViewportSize(SMALL.viewport);
      await p2.goto(link, { waitUntil: 'load', timeout: 60_000 });
      await p2.waitForFunction(() => window.__idleGaze !== undefined, undefined, { timeout: 60_000 });
      await p2.evaluate(() => window.__idleGaze!.ready);
      // The fresh page runs the linked configuration (restarted at once for the seed).
      expect(await runningConfig(p2)).toEqual(expected);
      expect(await p2.locator('#panel [data-path="walking.table.cars.look"]').inputValue()).toBe('0.3');
      expect(await p2.locator('#panel [data-path="seed"]').inputValue()).toBe('77');

      const p3 = await fresh.newPage();
      await p3.setViewportSize(SMALL.viewport);
      await p3.goto(`${link.split('#')[0]}#config=eyJ3YWxraW5nIjp7InRhYmxlIjp7ImNhcnMiOnsibG9vayI6OX19fX0`, { waitUntil: 'load', timeout: 60_000 });
      await p3.waitForFunction(() => window.__idleGaze !== undefined, undefined, { timeout: 60_000 });
      await p3.evaluate(() => window.__idleGaze!.ready);
      const notice = p3.locator('#panel-notices [data-key="link"]');
      await expect.poll(() => notice.textContent()).toMatch(/shared link was ignored[\s\S]*walking\.table\.cars\.look: got 9/);
      // The tampered link changed nothing: this context's stored state (from p2) applies.
      expect(await runningConfig(p3)).toEqual(expected);
    } finally {
      await fresh.close();
    }
  });

  it('the panel state survives a reload; a tampered stored state is ignored with a notice', async () => {
    const page = await b.open('?scene=street', SMALL);
    await setField(page, 'memory.spanS', '4');
    await expect.poll(async () => (await runningConfig(page)).memory.spanS).toBe(4);
    await page.reload({ waitUntil: 'load', timeout: 60_000 });
    await page.waitForFunction(() => window.__idleGaze !== undefined, undefined, { timeout: 60_000 });
    await page.evaluate(() => window.__idleGaze!.ready);
    expect((await runningConfig(page)).memory.spanS).toBe(4);
    expect(await page.locator('#panel [data-path="memory.spanS"]').inputValue()).toBe('4');

    await page.evaluate(() => localStorage.setItem('idle-gaze-sandbox:panel', '{"format":"idle-gaze-panel","version":1,"diff":{"memory":{"spanS":-5}}}'));
    await page.reload({ waitUntil: 'load', timeout: 60_000 });
    await page.waitForFunction(() => window.__idleGaze !== undefined, undefined, { timeout: 60_000 });
    await page.evaluate(() => window.__idleGaze!.ready);
    await expect.poll(() => page.locator('#panel-notices [data-key="storage"]').textContent()).toMatch(/stored panel state was ignored[\s\S]*memory\.spanS: got -5/);
    expect((await runningConfig(page)).memory.spanS).toBe(10);
    await page.evaluate(() => localStorage.clear());
    await page.close();
  });

  it('an imported trace replays in the scene with a timeline that scrubs', async () => {
    expect(exportedTrace).not.toBeNull();
    const trace = JSON.parse(exportedTrace!.toString('utf8')) as Trace;
    const page = await b.open('?scene=busstop', SMALL);
    await page.setInputFiles('#import-trace-input', { name: 'run.trace.json', mimeType: 'application/json', buffer: exportedTrace! });
    await expect.poll(() => page.locator('#replay-bar').isVisible()).toBe(true);
    // The view switched to the trace's scene and the live run is paused.
    expect(await page.evaluate(() => window.__idleGaze!.app!.scene.name)).toBe(trace.scene);
    expect(await page.evaluate(() => window.__idleGaze!.app!.paused)).toBe(true);

    const t = Math.round((trace.durationS * 0.6) / 0.05) * 0.05;
    await page.locator('#replay-range').fill(String(t));
    await expect.poll(() => page.locator('#replay-time').textContent()).toMatch(new RegExp(`^${t.toFixed(2)} /`));
    const shown = await page.evaluate(() => (window as unknown as { __idleGazePanel: { replayWorld: { shown: number; time: number } } }).__idleGazePanel.replayWorld.shown);
    const expectedShown = trace.tracks.subjects.filter((s) => s.t[0]! <= t && t <= s.t[s.t.length - 1]!).length;
    expect(shown).toBe(expectedShown);
    expect(shown).toBeGreaterThan(0);
    // The view draws the replayed people.
    await expect.poll(() => page.evaluate(() => window.__idleGaze!.stats().people as number)).toBe(expectedShown);

    await page.locator('#replay-exit').click({ force: true });
    await expect.poll(() => page.locator('#replay-bar').isVisible()).toBe(false);
    expect(await page.evaluate(() => window.__idleGaze!.app!.scene.name)).toBe('busstop');
    expect(b.consoleErrors(page)).toEqual([]);
    await page.close();
  });
});
