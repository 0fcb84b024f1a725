// Browser-test setup: find Chromium, build the app once, serve it with `vite preview`, share the URL,
// and start one Chromium per test worker (each test file connects to its worker's browser).
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserServer } from 'playwright-core';
import { build, preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';
import { CHROMIUM_ARGS } from '../../src/lecture/chromium';

declare module 'vitest' {
  export interface ProvidedContext {
    /** Absolute path of the Chromium binary, or '' when none was found (outside CI only). */
    chromiumPath: string;
    /** Origin + path where the built app is served, ending in '/'. */
    baseUrl: string;
    /** One Chromium per test worker: worker n (VITEST_POOL_ID) connects to entry n − 1. */
    browserEndpoints: string[];
  }
}

const INSTALL_HINT = 'install it with `apt-get install -y chromium`, or set CHROMIUM_PATH';

/** Finds Chromium; under CI=true a missing browser is a failure, elsewhere a one-line skip notice. */
function findChromium(): string {
  const path = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
  if (existsSync(path)) return path;
  if (process.env.CI === 'true') {
    throw new Error(`Browser tests cannot run: no Chromium at ${path}; ${INSTALL_HINT}.`);
  }
  console.warn(`Browser tests SKIPPED: no Chromium at ${path}; ${INSTALL_HINT}.`);
  return '';
}

let server: PreviewServer | undefined;
let browsers: BrowserServer[] = [];
let outDir = '';

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const chromiumPath = findChromium();
  project.provide('chromiumPath', chromiumPath);
  project.provide('baseUrl', '');
  project.provide('browserEndpoints', []);
  if (!chromiumPath) return async () => {};

  // Started while the app builds; never downloads a browser.
  const workers = Math.max(1, project.config.maxWorkers ?? project.vitest.config.maxWorkers ?? 1);
  const launching = Promise.all(
    Array.from({ length: workers }, () =>
      chromium.launchServer({ executablePath: chromiumPath, headless: true, args: CHROMIUM_ARGS }),
    ),
  );

  outDir = await mkdtemp(join(tmpdir(), 'quaternions-dist-'));
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  server = await preview({
    logLevel: 'warn',
    build: { outDir },
    preview: { port: 0, host: '127.0.0.1', strictPort: false, open: false },
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview did not report a URL');
  project.provide('baseUrl', url.endsWith('/') ? url : `${url}/`);
  browsers = await launching;
  project.provide(
    'browserEndpoints',
    browsers.map((b) => b.wsEndpoint()),
  );

  return async () => {
    await Promise.all(browsers.map((b) => b.close()));
    await server?.close();
    await rm(outDir, { recursive: true, force: true });
  };
}
