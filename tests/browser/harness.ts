// The browser-test harness: one Chromium per test worker, each page in a context of its own and reused
// by later tests with the same options (blanked in between), pages that record console errors and
// every request that leaves the app's origin.
import { readFile } from 'node:fs/promises';
import {
  chromium,
  type Browser,
  type BrowserContextOptions,
  type ConsoleMessage,
  type Page,
  type Request,
} from 'playwright-core';
import { afterAll, afterEach, beforeAll, describe, expect, inject, onTestFinished } from 'vitest';
import { CHROMIUM_ARGS } from '../../src/lecture/chromium';

/** True when a Chromium was found; under CI=true the global setup fails instead of returning false. */
export const hasBrowser = inject('chromiumPath') !== '';

/** `describe` that runs only when Chromium is present (the skip was announced in global setup). */
export const describeInBrowser = describe.skipIf(!hasBrowser);

/** URL of the served app, ending in '/'. */
export const baseUrl = (): string => inject('baseUrl');

let browser: Browser | undefined;

/**
 * The Chromium for this worker's files: with no extra flags, the worker's browser started by the
 * global setup (connected once; the connection lasts as long as the worker, and the global teardown
 * closes the browser); with extra flags, a browser of its own, never downloaded.
 */
export async function getBrowser(extraArgs: string[] = []): Promise<Browser> {
  if (extraArgs.length > 0) {
    return chromium.launch({
      executablePath: inject('chromiumPath'),
      headless: true,
      args: [...CHROMIUM_ARGS, ...extraArgs],
    });
  }
  if (!browser) {
    const endpoints = inject('browserEndpoints');
    const worker = Number(process.env.VITEST_POOL_ID ?? '1') - 1;
    browser = await chromium.connect(endpoints[worker % endpoints.length]!);
  }
  return browser;
}

/** A page of the app with what it logged and fetched. */
export interface AppPage {
  page: Page;
  /** Console errors and uncaught page errors, in order. */
  errors: string[];
  /** Console warnings, in order. */
  warnings: string[];
  /** Every request whose origin is not the app's. */
  offOrigin: string[];
  /** Lets the page go (again: nothing); a page left open is let go after its test. */
  close(): Promise<void>;
}

/** What `openApp` takes: a context's options, plus how to open and when the page is ready. */
export type OpenOptions = BrowserContextOptions & {
  /** Extra Chromium flags: the page gets a browser of its own (never reused). */
  chromiumArgs?: string[];
  /** A selector to wait for after load. */
  waitFor?: string;
  /** A script that runs in the page before the app's own, on every load. */
  initScript?: string;
};

const VIEWPORT = { width: 1280, height: 900 };

/**
 * Pages that tests have let go, by what they were opened with, oldest first. The next test that
 * asks for the same options navigates one (a new document, in the renderer process that is already
 * up): about 0.7 machine CPU-s for an embedded scene instead of 1.8, and 2.8 instead of 4.4 for the
 * whole page, measured here. Nothing is kept between documents: blank() clears the origin's storage.
 * The browser files share a worker's modules (`isolate: false`), so this pool, like the
 * connection, serves every file the worker runs; past MAX_IDLE pages the oldest one is closed.
 */
const idlePages: { key: string; page: Page }[] = [];
const MAX_IDLE = 4;

/** Keeps `page` for a later test with the same options, closing the oldest idle page past the cap. */
async function keep(key: string, page: Page): Promise<void> {
  idlePages.push({ key, page });
  if (idlePages.length > MAX_IDLE) await idlePages.shift()!.page.context().close();
}

/** Returns a finished page to a blank, un-emulated state, as a fresh page of its context would be. */
async function blank(page: Page, options: BrowserContextOptions): Promise<void> {
  // What the app kept in this origin's storage (self-test answers, the quaternion order) goes too.
  await page.evaluate(() => {
    try {
      localStorage.clear();
    } catch {
      // An about:blank or sandboxed page has no storage to clear.
    }
  });
  await page.goto('about:blank');
  await page.emulateMedia({
    media: null,
    colorScheme: options.colorScheme ?? 'light',
    reducedMotion: options.reducedMotion ?? 'no-preference',
    forcedColors: options.forcedColors ?? 'none',
  });
  const viewport = options.viewport ?? VIEWPORT;
  const now = page.viewportSize();
  if (now?.width !== viewport.width || now.height !== viewport.height)
    await page.setViewportSize(viewport);
  await page.mouse.up();
  for (const key of ['Shift', 'Control', 'Alt', 'Meta']) await page.keyboard.up(key);
}

/** A new page in a fresh context of browser `b`, with `initScript` in place. */
async function newPage(
  b: Browser,
  options: BrowserContextOptions,
  initScript: string | undefined,
): Promise<Page> {
  const context = await b.newContext({ viewport: VIEWPORT, ...options });
  // Two test files share the 2-core machine: a wait may take longer than playwright's default 30 s.
  context.setDefaultTimeout(90_000);
  const page = await context.newPage();
  if (initScript) await page.addInitScript(initScript);
  return page;
}

/** The idle page kept under `key`, if there is one still open (taken out of the pool). */
function idlePage(key: string): Page | undefined {
  const i = idlePages.map((p) => p.key).lastIndexOf(key);
  const page = i >= 0 ? idlePages.splice(i, 1)[0]!.page : undefined;
  return page && !page.isClosed() ? page : undefined;
}

/**
 * Opens `path` (relative to the app, e.g. `?embed=x#y`) in a new document and waits for load: in
 * a page of its own context, which later tests with the same options reuse.
 */
export async function openApp(path = '', options: OpenOptions = {}): Promise<AppPage> {
  const { chromiumArgs = [], waitFor, initScript, ...contextOptions } = options;
  const own = chromiumArgs.length > 0 ? await getBrowser(chromiumArgs) : undefined;
  const key = JSON.stringify([contextOptions, initScript ?? '']);
  const page = own
    ? await newPage(own, contextOptions, initScript)
    : (idlePage(key) ?? (await newPage(await getBrowser(), contextOptions, initScript)));
  const origin = new URL(baseUrl()).origin;
  const errors: string[] = [];
  const warnings: string[] = [];
  const offOrigin: string[] = [];
  const onConsole = (msg: ConsoleMessage): void => {
    if (msg.type() === 'error') errors.push(msg.text());
    if (msg.type() === 'warning') warnings.push(msg.text());
  };
  const onPageError = (err: Error): void => void errors.push(`pageerror: ${err.message}`);
  const onRequest = (req: Request): void => {
    const url = req.url();
    if (url.startsWith('data:') || url.startsWith('blob:') || url === 'about:blank') return;
    if (new URL(url).origin !== origin) offOrigin.push(url);
  };
  page.on('console', onConsole);
  page.on('pageerror', onPageError);
  page.on('request', onRequest);
  let closed = false;
  const app: AppPage = {
    page,
    errors,
    warnings,
    offOrigin,
    close: async () => {
      if (closed) return;
      closed = true;
      page.off('console', onConsole);
      page.off('pageerror', onPageError);
      page.off('request', onRequest);
      if (own) return own.close();
      try {
        await blank(page, contextOptions);
      } catch {
        return page.context().close(); // crashed or closed: nothing to reuse
      }
      await keep(key, page);
    },
  };
  closeAfterTest(app);
  await page.goto(new URL(path, baseUrl()).href, { waitUntil: 'load' });
  if (waitFor) await page.waitForSelector(waitFor);
  return app;
}

/**
 * One page for the tests of a describe block that only read it (or, last, change it): opened once
 * before them; after them it must have logged no error and fetched nothing off the app's origin.
 */
export function sharedApp(path: string, options: OpenOptions = {}): () => AppPage {
  let app: AppPage | undefined;
  beforeAll(async () => {
    app = await openApp(path, options);
  });
  afterAll(async () => {
    expect(app!.errors).toEqual([]);
    expect(app!.offOrigin).toEqual([]);
    await app!.close();
  });
  return () => app!;
}

/** The pages the running test opened (what expectCleanPages checks). */
let testPages: AppPage[] = [];

/** A page opened in a test is closed when the test has finished (after its afterEach hooks). */
function closeAfterTest(app: AppPage): void {
  try {
    onTestFinished(async () => {
      testPages = [];
      await app.close();
    });
    testPages.push(app);
  } catch {
    // Opened outside a test (in beforeAll): the hook that opened it closes it.
  }
}

/** After each test: every page it opened logged no error and fetched nothing off the app's origin. */
export function expectCleanPages(): void {
  afterEach(() => {
    for (const app of testPages) {
      expect(app.errors).toEqual([]);
      expect(app.offOrigin).toEqual([]);
    }
  });
}

/**
 * Waits until the page holds still, as it signals: fonts loaded, no scene loading, and for three
 * frames in a row the same page height and (with `selector`) the same top of that element, which
 * it returns (NaN without a selector).
 */
export function pageStill(page: Page, selector?: string): Promise<number> {
  return page.evaluate(async (sel) => {
    // The next frame, or a second without one: a stalled renderer then meets the deadline below.
    const nextFrame = () =>
      new Promise<void>((resolve) => {
        requestAnimationFrame(() => resolve());
        setTimeout(resolve, 1000);
      });
    const measure = () =>
      `${document.documentElement.scrollHeight} ${sel ? document.querySelector(sel)!.getBoundingClientRect().top : NaN}`;
    const loading = () =>
      document.fonts.status !== 'loaded' ||
      Object.values(window.__sceneStats?.scenes ?? {}).some((s) => s.state === 'loading');
    const deadline = performance.now() + 30_000;
    let last = '';
    for (let still = 0; still < 3 && performance.now() < deadline;) {
      await nextFrame();
      const now = measure();
      still = now === last && !loading() ? still + 1 : 0;
      last = now;
    }
    return Number(last.split(' ')[1]);
  }, selector);
}

/** Where screenshots for review go (gitignored). */
export const SCREENSHOT_DIR = 'test-results/screenshots';

/** Saves a full-page screenshot as test-results/screenshots/<name>.png and returns its path. */
export async function saveScreenshot(page: Page, name: string, fullPage = false): Promise<string> {
  const path = `${SCREENSHOT_DIR}/${name}.png`;
  await page.screenshot({ path, fullPage });
  return path;
}

/** One axe-core violation, cut down to what a failing test should print. */
export interface AxeViolation {
  id: string;
  impact: string | null;
  help: string;
  nodes: string[];
}

let axeSource: string | undefined;

/** Runs axe-core (injected from node_modules, never fetched) for WCAG 2.1 A and AA on the page. */
export async function runAxe(
  page: Page,
  scope: { include?: string; exclude?: string[] } = {},
): Promise<AxeViolation[]> {
  // Evaluated through the DevTools protocol, which the page's script-src does not govern; a script
  // tag (addScriptTag) would be inline, and the page's Content-Security-Policy refuses it.
  axeSource ??= await readFile('node_modules/axe-core/axe.min.js', 'utf8');
  await page.evaluate(`${axeSource}\n;void 0`);
  return page.evaluate(
    async ({ include, exclude }) => {
      type AxeResult = {
        violations: {
          id: string;
          impact: string | null;
          help: string;
          nodes: { target: string[] }[];
        }[];
      };
      const axe = (
        window as unknown as { axe: { run: (ctx: unknown, opts: unknown) => Promise<AxeResult> } }
      ).axe;
      const context = {
        include: include ? [include] : [document],
        exclude: exclude.map((e) => [e]),
      };
      const result = await axe.run(context, {
        runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
        // Every violation is still reported in full; passes and incomplete results keep one node
        // each, which spares axe building selectors for the page's ~100,000 elements.
        resultTypes: ['violations'],
      });
      return result.violations.map((v) => ({
        id: v.id,
        impact: v.impact,
        help: v.help,
        nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')),
      }));
    },
    { include: scope.include ?? null, exclude: scope.exclude ?? [] },
  );
}
