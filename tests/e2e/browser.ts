import { existsSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { chromium, type Browser, type BrowserContext, type ConsoleMessage, type Page } from 'playwright-core';

/**
 * Shared end-to-end helper: serves the built app (dist/, from `npm run build`, which `npm test`
 * runs before the e2e project) with a tiny node http server on a free localhost port, and drives
 * it in the system Chromium through playwright-core (software WebGL via SwiftShader).
 *
 * Usage:
 *   const b = await startBrowser();           // once per test file (beforeAll)
 *   const page = await b.open('?scene=busstop');
 *   ...; expect(b.consoleErrors(page)).toEqual([]);
 *   await b.close();                          // afterAll
 */

export const CHROMIUM_PATH = '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

const DIST = resolve(process.cwd(), 'dist');

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.ico': 'image/x-icon',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
  '.woff2': 'font/woff2',
};

/** Serves `root` on 127.0.0.1 at a free port; paths outside root are refused. */
export async function serveDirectory(root: string): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
      let file = normalize(join(root, path));
      if (file !== root && !file.startsWith(root + sep)) {
        res.writeHead(403).end('forbidden');
        return;
      }
      if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
      if (!existsSync(file)) {
        res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
        return;
      }
      res.writeHead(200, { 'content-type': MIME[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
      res.end(readFileSync(file));
    } catch (err) {
      res.writeHead(500, { 'content-type': 'text/plain' }).end(String(err));
    }
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const port = (server.address() as AddressInfo).port;
  return { server, url: `http://127.0.0.1:${port}/` };
}

export interface OpenOptions {
  /** Wait for `window.__idleGaze.ready` (the first frame); default true. */
  waitReady?: boolean;
  viewport?: { width: number; height: number };
  /** A script run in the page before any of its own (playwright addInitScript), e.g. to simulate missing WebGL. */
  initScript?: () => void;
}

export interface E2EBrowser {
  browser: Browser;
  context: BrowserContext;
  baseUrl: string;
  /** Opens the app with a query string (for example `?scene=busstop`) and waits for its first frame. */
  open(query?: string, options?: OpenOptions): Promise<Page>;
  /** Console errors and page errors collected on `page` so far. */
  consoleErrors(page: Page): string[];
  close(): Promise<void>;
}

/**
 * Starts the static server over dist/ and launches Chromium. Fails (never skips) with the install
 * command when the browser is missing, and with the build command when dist/ is missing.
 */
export async function startBrowser(extraArgs: string[] = []): Promise<E2EBrowser> {
  if (!existsSync(CHROMIUM_PATH)) {
    throw new Error(`Chromium not found at ${CHROMIUM_PATH}: the e2e tests need it. Install it with: apt-get install -y chromium`);
  }
  if (!existsSync(join(DIST, 'index.html'))) {
    throw new Error(`dist/index.html not found in ${DIST}: build the app first with: npm run build (npm test does this before the e2e tests)`);
  }
  const { server, url } = await serveDirectory(DIST);
  let browser: Browser;
  try {
    browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: [...CHROMIUM_ARGS, ...extraArgs], headless: true });
  } catch (err) {
    server.close();
    throw err;
  }
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const errors = new WeakMap<Page, string[]>();
  return {
    browser,
    context,
    baseUrl: url,
    async open(query = '', options = {}) {
      const page = await context.newPage();
      if (options.viewport) await page.setViewportSize(options.viewport);
      if (options.initScript) await page.addInitScript(options.initScript);
      const list: string[] = [];
      errors.set(page, list);
      page.on('console', (m: ConsoleMessage) => {
        if (m.type() === 'error') list.push(`console.error: ${m.text()}`);
      });
      page.on('pageerror', (e) => list.push(`pageerror: ${e.message}`));
      await page.goto(url + query, { waitUntil: 'load' });
      if (options.waitReady !== false) {
        await page.waitForFunction(() => window.__idleGaze !== undefined, undefined, { timeout: 30_000 });
        await page.evaluate(() => window.__idleGaze!.ready);
      }
      return page;
    },
    consoleErrors(page) {
      return [...(errors.get(page) ?? [])];
    },
    async close() {
      await context.close().catch(() => undefined);
      await browser.close().catch(() => undefined);
      await new Promise<void>((ok) => server.close(() => ok()));
    },
  };
}

/** Variance of the luminance of a PNG screenshot's pixels (0 for a flat picture), via the page's canvas decoder. */
export async function screenshotStats(page: Page, png: Buffer): Promise<{ variance: number; mean: number; distinct: number }> {
  const b64 = png.toString('base64');
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let sum = 0;
    let sum2 = 0;
    let n = 0;
    const seen = new Set<number>();
    for (let i = 0; i < px.length; i += 16) {
      const l = 0.299 * px[i]! + 0.587 * px[i + 1]! + 0.114 * px[i + 2]!;
      sum += l;
      sum2 += l * l;
      n++;
      if (seen.size < 5000) seen.add((px[i]! << 16) | (px[i + 1]! << 8) | px[i + 2]!);
    }
    const mean = sum / n;
    return { variance: sum2 / n - mean * mean, mean, distinct: seen.size };
  }, b64);
}

/** Share of pixels that differ (any channel by more than `tol`) between two same-sized PNG screenshots. */
export async function screenshotDiff(page: Page, a: Buffer, b: Buffer, tol = 8): Promise<number> {
  return page.evaluate(
    async ([da, db, t]) => {
      const load = async (d: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${d}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const g = c.getContext('2d')!;
        g.drawImage(img, 0, 0);
        return g.getImageData(0, 0, c.width, c.height).data;
      };
      const pa = await load(da as string);
      const pb = await load(db as string);
      if (pa.length !== pb.length) return 1;
      let diff = 0;
      let n = 0;
      for (let i = 0; i < pa.length; i += 4) {
        n++;
        if (Math.abs(pa[i]! - pb[i]!) > (t as number) || Math.abs(pa[i + 1]! - pb[i + 1]!) > (t as number) || Math.abs(pa[i + 2]! - pb[i + 2]!) > (t as number)) diff++;
      }
      return diff / n;
    },
    [a.toString('base64'), b.toString('base64'), tol] as const,
  );
}
