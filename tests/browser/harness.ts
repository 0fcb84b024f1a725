// The browser-test harness: one Chromium per test file, pages that record console errors and
// every request that leaves the app's own origin.
import { chromium, type Browser, type BrowserContextOptions, type Page } from 'playwright-core';
import { afterAll, describe, inject } from 'vitest';

/** True when a Chromium was found; under CI=true the global setup fails instead of returning false. */
export const hasBrowser = inject('chromiumPath') !== '';

/** `describe` that runs only when Chromium is present (the skip was announced in global setup). */
export const describeInBrowser = describe.skipIf(!hasBrowser);

/** URL of the served app, ending in '/'. */
export const baseUrl = (): string => inject('baseUrl');

/** Flags for headless Chromium on a machine with no network and no GPU (WebGL via SwiftShader). */
const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-dev-shm-usage',
];

let browser: Browser | undefined;

/** Launches (once per file) the Debian Chromium; never downloads a browser. */
export async function getBrowser(extraArgs: string[] = []): Promise<Browser> {
  if (browser && extraArgs.length === 0) return browser;
  const launched = await chromium.launch({
    executablePath: inject('chromiumPath'),
    headless: true,
    args: [...CHROMIUM_ARGS, ...extraArgs],
  });
  if (extraArgs.length === 0) browser = launched;
  return launched;
}

afterAll(async () => {
  await browser?.close();
  browser = undefined;
});

/** A page of the app with what it logged and fetched. */
export interface AppPage {
  page: Page;
  /** Console errors and uncaught page errors, in order. */
  errors: string[];
  /** Console warnings, in order. */
  warnings: string[];
  /** Every request whose origin is not the app's. */
  offOrigin: string[];
  close(): Promise<void>;
}

/** Opens `path` (relative to the app, e.g. `?embed=x#y`) in a fresh context and waits for load. */
export async function openApp(
  path = '',
  options: BrowserContextOptions & { chromiumArgs?: string[]; waitFor?: string } = {},
): Promise<AppPage> {
  const { chromiumArgs = [], waitFor, ...contextOptions } = options;
  const b = await getBrowser(chromiumArgs);
  const context = await b.newContext({ viewport: { width: 1280, height: 900 }, ...contextOptions });
  const page = await context.newPage();
  const origin = new URL(baseUrl()).origin;
  const errors: string[] = [];
  const warnings: string[] = [];
  const offOrigin: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(msg.text());
    if (msg.type() === 'warning') warnings.push(msg.text());
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  page.on('request', (req) => {
    const url = req.url();
    if (url.startsWith('data:') || url.startsWith('blob:') || url === 'about:blank') return;
    if (new URL(url).origin !== origin) offOrigin.push(url);
  });
  await page.goto(new URL(path, baseUrl()).href, { waitUntil: 'load' });
  if (waitFor) await page.waitForSelector(waitFor);
  return {
    page,
    errors,
    warnings,
    offOrigin,
    close: async () => {
      await context.close();
      if (chromiumArgs.length > 0) await b.close();
    },
  };
}
