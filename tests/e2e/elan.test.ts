import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readEaf } from '../../src/eaf/eaf-reader';
import { observationsFromEaf } from '../../src/observe/eaf-observations';
import { eafFormatProblems } from '../eaf/eaf-format-rules';
import { startBrowser, type E2EBrowser } from './browser';

/**
 * ELAN in the panel, end to end on the built app, one page of the metro platform (a scene from
 * data/scenes alone, by ?scene=metro): the ELAN button exports the run as EAF 3.0 that follows the
 * format and reads back; importing the scene's sample observations (an EAF file) puts them beside
 * the live statistics; an EAF that breaks the scheme is refused with its tier, time and value.
 */

let b: E2EBrowser;
let page: Page;
beforeAll(async () => {
  b = await startBrowser();
  page = await b.open('?scene=metro&seed=2', { viewport: { width: 900, height: 560 } });
});
afterAll(async () => {
  await b?.close();
});

/** Runs simulated seconds at once (what the app's loop does per step; see panel.test.ts). */
async function runFor(seconds: number): Promise<void> {
  await page.evaluate((s) => {
    const app = window.__idleGaze!.app!;
    app.setPaused(true);
    for (let i = 0, n = Math.round(s * app.config.stepHz); i < n; i++) {
      app.sim.step();
      app.trace.afterStep();
    }
  }, seconds);
}

const statsText = () => page.evaluate(() => document.querySelector('#stats-chart')!.textContent ?? '');
const sample = readFileSync(resolve(process.cwd(), 'data', 'observations', 'metro-sample.eaf'));

describe('ELAN in the panel (e2e)', () => {
  it('?scene=metro runs the metro platform; the ELAN button exports EAF 3.0 of the scheme that observe reads', async () => {
    expect(await page.evaluate(() => window.__idleGaze!.app!.scene.name)).toBe('metro');
    expect(await page.locator('#scene-select').inputValue()).toBe('metro');
    await runFor(40);
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30_000 }), page.locator('#panel [data-export="eaf"]').click({ force: true })]);
    expect(dl.suggestedFilename()).toMatch(/^idle-gaze-metro-seed2-t\d+\.eaf$/);
    const text = readFileSync((await dl.path())!, 'utf8');
    expect(eafFormatProblems(text)).toEqual([]);
    const o = observationsFromEaf([{ name: 'panel.eaf', doc: readEaf(text) }]).observed;
    expect(o.situation).toBe('waiting');
    expect(o.subjects).toBeGreaterThanOrEqual(8);
    expect(o.table1!.cells.some((c) => c.lookedS > 0)).toBe(true);
  });

  it('imports observations (the sample EAF) and shows the live statistics against them; a bad EAF changes nothing', async () => {
    expect(await statsText()).toMatch(/paper share/);
    await page.setInputFiles('#import-observations-input', { name: 'metro-sample.eaf', mimeType: 'application/xml', buffer: sample });
    await page.waitForFunction(() => (document.querySelector('#stats-chart')!.textContent ?? '').includes('metro-sample'), undefined, { timeout: 20_000 });
    const t = await statsText();
    expect(t).toMatch(/vs Observed: metro-sample\.eaf/);
    expect(t).toMatch(/observed share/);
    // social person in the sample: 9 s looked at of 105 s present.
    const row = await page.evaluate(() => [...document.querySelectorAll('#stats-chart tr[data-key="social.person"] td')].map((td) => td.textContent));
    expect(row[2]).toBe('8.6%');
    const bad = sample.toString('utf8').replace('<ANNOTATION_VALUE>down-left</ANNOTATION_VALUE>', '<ANNOTATION_VALUE>sideways</ANNOTATION_VALUE>');
    await page.setInputFiles('#import-observations-input', { name: 'bad.eaf', mimeType: 'application/xml', buffer: Buffer.from(bad) });
    const msg = page.locator('#import-message');
    await msg.waitFor({ state: 'visible', timeout: 20_000 });
    expect(await msg.textContent()).toMatch(/Observations not imported \(nothing changed\):\s*bad\.eaf: tier "gaze-target@P2", 43\.000-47\.000 s, value "sideways": not a value of the gaze-target vocabulary/);
    expect(await statsText()).toMatch(/vs Observed: metro-sample\.eaf/);
    expect(b.consoleErrors(page)).toEqual([]);
  });
});
