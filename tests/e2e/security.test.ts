import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { defaultConfig } from '../../src/sim/config/defaults';
import { getScene } from '../../src/sim/scene/scene-registry';
import { Simulation } from '../../src/sim/simulation';
import { runAndRecord } from '../../src/trace/run-and-record';
import { serializeTrace } from '../../src/trace/trace-io';
import { validateTrace } from '../../src/trace/validate-trace';
import { startBrowser, type E2EBrowser } from './browser';

/**
 * Security and crash safety of the page (issue 9):
 * - a Content Security Policy that forbids inline script and eval, served with the page and
 *   enforced (an injected inline script and an eval from a same-origin script do not run);
 * - names and labels from imported files (configuration, trace, link) shown as text, never as
 *   markup: importing strings such as `<img src=x onerror=...>` creates no element;
 * - a crash in the simulation loop shows a message, keeps the last good state and leaves the
 *   trace so far exportable.
 */

const ROOT = resolve(__dirname, '../..');
const MARKUP = '<img src=x onerror="document.title=\'pwned\'">';

/** Elements that imported markup would have created (anything with an inline handler or our img). */
async function injectedElements(page: Page): Promise<number> {
  return page.evaluate(() => document.querySelectorAll('[onerror], img[src="x"], img[src$="/x"]').length);
}

/** The CSP of the served page: the header if any, else the meta element, as directive -> sources. */
function parseCsp(text: string): Map<string, string[]> {
  const m = new Map<string, string[]>();
  for (const part of text.split(';')) {
    const [name, ...sources] = part.trim().split(/\s+/);
    if (name) m.set(name.toLowerCase(), sources);
  }
  return m;
}

let b: E2EBrowser;
/** One app page (bus stop) shared by the CSP and import tests: opening a page costs seconds of software WebGL. */
let page: Page;
beforeAll(async () => {
  b = await startBrowser();
  page = await b.open('?scene=busstop&subjects=3');
}, 120_000);
afterAll(async () => b?.close());

describe('the page is protected by a Content Security Policy', () => {

  it('serves a policy whose script-src forbids inline script and eval', async () => {
    const res = await fetch(b.baseUrl);
    const html = await res.text();
    const header = res.headers.get('content-security-policy');
    const meta = /<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]+)"/i.exec(html)?.[1] ?? null;
    const policy = header ?? meta;
    expect(policy, 'no Content-Security-Policy header or meta in the served index.html').not.toBeNull();
    const csp = parseCsp(policy!);
    const script = csp.get('script-src') ?? csp.get('default-src');
    expect(script, 'no script-src or default-src').toBeDefined();
    for (const bad of ["'unsafe-inline'", "'unsafe-eval'", "'unsafe-hashes'", 'data:', 'blob:', '*', 'http:', 'https:']) expect(script).not.toContain(bad);
    expect(csp.get('object-src')).toEqual(["'none'"]);
    expect(csp.get('default-src')).toEqual(["'self'"]);
    // The built page has no inline script of its own (it would be blocked).
    expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
    // The source page the build starts from has the same policy.
    expect(readFileSync(resolve(ROOT, 'index.html'), 'utf8')).toContain(policy!);
  });

  it('runs the app itself without any policy violation', async () => {
    await page.waitForFunction(() => (window.__idleGaze!.stats().time as number) > 0.5, undefined, { timeout: 30_000 });
    expect(b.consoleErrors(page).filter((e) => /Content Security Policy/i.test(e))).toEqual([]);
  });

  it('blocks an injected inline script, and eval and new Function in same-origin script', async () => {
    // A same-origin script (allowed by 'self') that tries eval and new Function: CSP must refuse both.
    await page.route('**/__csp-probe.js', (r) =>
      r.fulfill({
        contentType: 'text/javascript',
        body: "window.__probe = {}; try { eval('1'); window.__probe.eval = 'ran'; } catch (e) { window.__probe.eval = e.name; } try { new Function('return 1')(); window.__probe.fn = 'ran'; } catch (e) { window.__probe.fn = e.name; } try { setTimeout('window.__probe.timer = \"ran\"', 0); } catch (e) { window.__probe.timer = e.name; }",
      }),
    );
    const violations = await page.evaluate(async () => {
      const seen: string[] = [];
      document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective}:${e.blockedURI}`));
      const inline = document.createElement('script');
      inline.textContent = 'window.__inlineRan = true;';
      document.body.appendChild(inline);
      const probe = document.createElement('script');
      probe.src = '/__csp-probe.js';
      await new Promise<void>((ok, ko) => { probe.onload = () => ok(); probe.onerror = () => ko(new Error('probe script did not load')); document.body.appendChild(probe); });
      await new Promise((r) => setTimeout(r, 200));
      return seen;
    });
    const ran = await page.evaluate(() => ({ inline: (window as unknown as { __inlineRan?: boolean }).__inlineRan ?? false, probe: (window as unknown as { __probe?: Record<string, string> }).__probe }));
    expect(ran.inline).toBe(false);
    expect(ran.probe?.eval).toBe('EvalError');
    expect(ran.probe?.fn).toBe('EvalError');
    expect(ran.probe?.timer).not.toBe('ran');
    expect(violations.some((v) => v.startsWith('script-src') && v.endsWith('inline'))).toBe(true);
    expect(violations.some((v) => v.endsWith('eval'))).toBe(true);
  });
});

describe('names and labels from imported files are shown as text, never as markup', () => {
  beforeAll(async () => {
    await page.waitForSelector('#import-config-input', { state: 'attached', timeout: 30_000 });
  });

  async function importMessage(): Promise<string> {
    await page.waitForFunction(() => { const m = document.getElementById('import-message'); return m !== null && !m.hidden && (m.textContent ?? '') !== ''; }, undefined, { timeout: 10_000 });
    return page.evaluate(() => document.getElementById('import-message')!.textContent ?? '');
  }

  it('a configuration whose values hold markup: the error shows the markup as text', async () => {
    const cfg = defaultConfig() as unknown as Record<string, unknown>;
    cfg.scene = MARKUP;
    (cfg.memory as Record<string, unknown>).spanS = MARKUP;
    const before = await page.evaluate(() => JSON.stringify(window.__idleGaze!.app!.config));
    await page.setInputFiles('#import-config-input', { name: 'evil-config.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(cfg)) });
    const text = await importMessage();
    expect(text).toContain('scene: got "<img src=x');
    expect(text).toContain('memory.spanS: got "<img src=x');
    expect(await injectedElements(page)).toBe(0);
    expect(await page.title()).not.toBe('pwned');
    // Refused: the running configuration is the one before the import.
    expect(await page.evaluate(() => JSON.stringify(window.__idleGaze!.app!.config))).toBe(before);
  });

  it('a file whose name is markup: the message names it as text', async () => {
    await page.setInputFiles('#import-config-input', { name: `${MARKUP}.json`, mimeType: 'application/json', buffer: Buffer.alloc(0) });
    const text = await importMessage();
    expect(text).toContain(`'${MARKUP}.json' is empty`);
    expect(await injectedElements(page)).toBe(0);
  });

  it('a trace whose target types hold markup replays without creating an element', async () => {
    const cfg = defaultConfig();
    cfg.scene = 'busstop';
    cfg.crowd.subjects = 2;
    const trace = runAndRecord(new Simulation(cfg, getScene('busstop')), 5);
    expect(trace.gazes.length).toBeGreaterThan(0);
    for (const g of trace.gazes) g.targetType = MARKUP;
    expect(validateTrace(trace).ok).toBe(true);
    await page.setInputFiles('#import-trace-input', { name: `${MARKUP}.json`, mimeType: 'application/json', buffer: Buffer.from(serializeTrace(trace)) });
    // The replay runs, its timeline labelled with the file's name (as text).
    await page.waitForFunction(() => document.querySelector('.replaying') !== null, undefined, { timeout: 15_000 });
    await page.waitForTimeout(500);
    expect(await page.evaluate(() => document.body.textContent ?? '')).toContain(`${'<img src=x'}`);
    expect(await injectedElements(page)).toBe(0);
    expect(await page.title()).not.toBe('pwned');
  });

  it('a shared link whose configuration holds markup: the refusal shows it as text', async () => {
    const evil = Buffer.from(JSON.stringify({ scene: MARKUP })).toString('base64url');
    const p = await b.open(`?scene=busstop#config=${evil}`);
    await p.waitForTimeout(1000);
    expect(await p.evaluate(() => document.body.textContent ?? '')).toContain('<img src=x');
    expect(await injectedElements(p)).toBe(0);
    expect(await p.evaluate(() => window.__idleGaze!.app!.config.scene)).toBe('busstop');
    await p.close();
  });
});

describe('a crash in the simulation loop shows a message and keeps the last good state and the trace', () => {
  /** SHA-256 of every typed array of the page's world (in the page, Web Crypto). */
  async function worldDigest(page: Page): Promise<string> {
    return page.evaluate(async () => {
      const w = window.__idleGaze!.app!.sim.world as unknown as Record<string, unknown>;
      const parts: Uint8Array[] = [];
      for (const k of Object.keys(w).sort()) {
        const v = w[k];
        if (ArrayBuffer.isView(v)) parts.push(new Uint8Array(v.buffer, v.byteOffset, v.byteLength));
        else if (typeof v === 'number') parts.push(new TextEncoder().encode(`${k}=${v};`));
      }
      const all = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
      let o = 0;
      for (const p of parts) { all.set(p, o); o += p.length; }
      const d = await crypto.subtle.digest('SHA-256', all);
      return [...new Uint8Array(d)].map((x) => x.toString(16).padStart(2, '0')).join('');
    });
  }

  /** Pauses, runs `steps` good steps headless (no frames), and returns the digest and time of that last good state. */
  async function goodState(page: Page, steps: number): Promise<{ digest: string; time: number; gazes: number }> {
    await page.evaluate((n) => {
      const app = window.__idleGaze!.app!;
      app.setPaused(true);
      for (let i = 0; i < n; i++) {
        app.sim.step();
        app.trace.afterStep();
      }
    }, steps);
    return { digest: await worldDigest(page), time: await page.evaluate(() => window.__idleGaze!.app!.sim.time), gazes: await page.evaluate(() => window.__idleGaze!.app!.trace.exportTrace()!.gazes.length) };
  }

  /** Makes one system of the next step throw (the hook's injectFault when the app has one and the fault is at the start of a step). */
  async function injectFault(page: Page, system: 'crowd' | 'realisation'): Promise<void> {
    await page.evaluate((sys) => {
      const app = window.__idleGaze!.app! as unknown as { injectFault?: (m: string) => void; sim: Record<string, { update: () => void }> };
      if (sys === 'crowd' && typeof app.injectFault === 'function') app.injectFault('injected test fault');
      else app.sim[sys]!.update = () => { throw new Error('injected test fault'); };
    }, system);
    await page.evaluate(() => window.__idleGaze!.app!.setPaused(false));
    await page.waitForFunction(() => window.__idleGaze!.stats().crashed !== null, undefined, { timeout: 30_000 });
  }

  let page: Page;
  beforeAll(async () => {
    page = await b.open('?scene=busstop&subjects=3&paused=1');
  }, 120_000);

  it('stops on an exception at the start of a step, says so, keeps the world as it was and exports the trace so far', async () => {
    const good = await goodState(page, 60);
    await injectFault(page, 'crowd');
    // A message is shown, naming the error.
    const msg = await page.evaluate(() => { const m = document.getElementById('message'); return m && !m.classList.contains('hidden') ? m.textContent ?? '' : null; });
    expect(msg, 'no visible message after the crash').not.toBeNull();
    expect(msg).toContain('injected test fault');
    // The loop stopped and the world is the last good one (nothing reset).
    await page.waitForTimeout(300);
    expect(await worldDigest(page)).toBe(good.digest);
    const after = await page.evaluate(() => ({ people: window.__idleGaze!.stats().people as number, frames: window.__idleGaze!.framesDrawn() }));
    expect(after.people).toBeGreaterThan(0);
    await page.waitForTimeout(300);
    expect(await page.evaluate(() => window.__idleGaze!.framesDrawn())).toBeGreaterThan(after.frames); // the view still draws the kept state
    // The trace so far can be exported from the message, and is a valid trace up to the last good step.
    const [download] = await Promise.all([
      page.waitForEvent('download', { timeout: 60_000 }),
      page.locator('#message').getByRole('button', { name: /export trace/i }).click({ timeout: 60_000 }),
    ]);
    const path = await download.path();
    const trace = JSON.parse(readFileSync(path!, 'utf8')) as unknown;
    const v = validateTrace(trace);
    expect(v.ok, v.ok ? '' : v.issues.map((i) => i.message).join('\n')).toBe(true);
    if (v.ok) {
      expect(v.value.gazes.length).toBeGreaterThanOrEqual(good.gazes);
      // Trace times are rounded to 0.1 ms (TRACE_DECIMALS.time = 4).
      expect(v.value.durationS).toBeGreaterThanOrEqual(good.time - 5e-5);
      expect(v.value.durationS).toBeLessThanOrEqual(good.time + 1 / v.value.stepHz + 5e-5);
    }
    expect(b.consoleErrors(page).filter((e) => !/injected test fault/.test(e))).toEqual([]);
  });

  it('after an exception late in a step (people already moved), shows the last completed step, not a half-done one', async () => {
    // Restart from the message, then fault in the last system of a step (realisation), after the
    // crowd moved everyone and the behaviour decided: the kept state must be the last whole step.
    await page.locator('#message').getByRole('button', { name: /restart/i }).click({ timeout: 60_000 });
    await page.waitForFunction(() => window.__idleGaze!.stats().crashed === null, undefined, { timeout: 30_000 });
    const good = await goodState(page, 60);
    await injectFault(page, 'realisation');
    await page.waitForTimeout(300);
    expect(await worldDigest(page), 'the world shown after the crash is not the last completed step').toBe(good.digest);
  });
});
