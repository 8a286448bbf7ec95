import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import type { Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { SimConfig } from '../../src/sim/config/config-schema';
import { defaultConfig } from '../../src/sim/config/defaults';
import type { Trace } from '../../src/trace/trace-format';
import { serializeTrace } from '../../src/trace/trace-io';
import type { Page } from 'playwright-core';
import { serveDirectory, startBrowser, type E2EBrowser } from './browser';

/**
 * Determinism across environments (issue 9): the same seed and configuration give a
 * byte-identical trace from `npm run sim` in node and from the browser. Three traces per case,
 * compared by SHA-256 of their canonical JSON:
 * - node: `npm run sim` (src/cli/sim.ts through tsx) with the configuration as --config;
 * - the app in Chromium: the built app (dist/) restarted with the configuration through the test
 *   hook, stepped headless (no frames in between) and its trace exported, serialised canonically;
 * - the core alone in Chromium: tests/e2e/fixtures/determinism bundled by vite, which runs and
 *   serialises (and hashes with Web Crypto) inside the page.
 */

const ROOT = resolve(__dirname, '../..');
const SECONDS = 20;

interface Case { name: string; cfg: SimConfig }
function caseOf(scene: string, seed: number, subjects: number): Case {
  const cfg = defaultConfig();
  cfg.scene = scene;
  cfg.seed = seed;
  cfg.crowd.subjects = subjects;
  return { name: `${scene}, seed ${seed}, ${subjects} subjects`, cfg };
}
const CASES: Case[] = [caseOf('street', 7, 4), caseOf('busstop', 11, 3)];

const sha = (s: string) => createHash('sha256').update(s).digest('hex');

describe('the same seed and configuration give a byte-identical trace in node and in Chromium', () => {
  const dir = mkdtempSync(join(tmpdir(), 'idle-gaze-determinism-'));
  let b: E2EBrowser;
  let fixture: { server: Server; url: string };
  const nodeTraces = new Map<string, string>();
  /** One app page for every case (restarted per case): opening a page costs seconds of software WebGL. */
  let appPage: Page | null = null;

  beforeAll(async () => {
    // The core bundled for the browser, on its own page.
    await build({
      configFile: false,
      root: join(ROOT, 'tests/e2e/fixtures/determinism'),
      base: './',
      logLevel: 'warn',
      build: { outDir: join(dir, 'fixture'), emptyOutDir: true, target: 'es2022', minify: false },
    });
    fixture = await serveDirectory(join(dir, 'fixture'));
    b = await startBrowser();
    // node: npm run sim with the configuration file.
    for (const c of CASES) {
      const cfgPath = join(dir, `${c.cfg.scene}.config.json`);
      const out = join(dir, `${c.cfg.scene}.trace.json`);
      writeFileSync(cfgPath, JSON.stringify(c.cfg));
      const r = spawnSync(process.execPath, ['--import', 'tsx', join(ROOT, 'src/cli/sim.ts'), '--scenario', c.cfg.scene, '--seconds', String(SECONDS), '--seed', String(c.cfg.seed), '--subjects', String(c.cfg.crowd.subjects), '--config', cfgPath, '--out', out], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 });
      if (r.status !== 0) throw new Error(`npm run sim failed (${r.status}): ${r.stderr}`);
      nodeTraces.set(c.name, readFileSync(out, 'utf8').replace(/\n$/, ''));
    }
  }, 240_000);

  afterAll(async () => {
    await b?.close();
    await new Promise<void>((ok) => (fixture ? fixture.server.close(() => ok()) : ok()));
    rmSync(dir, { recursive: true, force: true });
  });

  for (const c of CASES) {
    it(`node trace is the configuration's own (control): ${c.name}`, () => {
      const t = JSON.parse(nodeTraces.get(c.name)!) as Trace;
      expect(t.config).toEqual(c.cfg);
      expect(t.durationS).toBe(SECONDS);
      expect(t.gazes.length).toBeGreaterThan(10);
      // Canonical: re-serialising gives the same bytes.
      expect(serializeTrace(t)).toBe(nodeTraces.get(c.name));
    });

    it(`the app in Chromium gives the same trace as npm run sim: ${c.name}`, async () => {
      appPage ??= await b.open('?paused=1');
      const page = appPage;
      const trace = await page.evaluate(
        ({ cfg, seconds }) => {
          const app = window.__idleGaze!.app!;
          app.setPaused(true);
          app.restart(cfg as never);
          app.setPaused(true);
          const steps = Math.round(seconds * app.sim.config.stepHz);
          for (let i = 0; i < steps; i++) {
            app.sim.step();
            app.trace.afterStep();
          }
          app.sim.finish();
          return app.trace.exportTrace();
        },
        { cfg: c.cfg, seconds: SECONDS },
      );
      expect(trace, 'the app recorded no trace').not.toBeNull();
      const text = serializeTrace(trace as Trace);
      const node = nodeTraces.get(c.name)!;
      if (text !== node) {
        const i = [...text].findIndex((ch, k) => ch !== node[k]);
        throw new Error(`traces differ (app ${text.length} chars, node ${node.length}); first difference at ${i}: app …${text.slice(Math.max(0, i - 80), i + 80)}… node …${node.slice(Math.max(0, i - 80), i + 80)}…`);
      }
      expect(sha(text)).toBe(sha(node));
      expect(b.consoleErrors(page)).toEqual([]);
    });

    it(`the core bundled for the browser, run and serialised in Chromium, gives the same bytes: ${c.name}`, async () => {
      const page = await b.context.newPage();
      await page.goto(`${fixture.url}index.html`);
      await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready', undefined, { timeout: 30_000 });
      const r = await page.evaluate(({ cfg, seconds }) => window.__coreRun!(cfg, seconds), { cfg: JSON.stringify(c.cfg), seconds: SECONDS });
      const node = nodeTraces.get(c.name)!;
      if (r.sha256 !== sha(node)) {
        const i = [...r.text].findIndex((ch, k) => ch !== node[k]);
        throw new Error(`traces differ (browser ${r.length} chars, node ${node.length}); first difference at ${i}: browser …${r.text.slice(Math.max(0, i - 80), i + 80)}… node …${node.slice(Math.max(0, i - 80), i + 80)}…`);
      }
      expect(r.sha256).toBe(sha(node));
      await page.close();
    });
  }
});
