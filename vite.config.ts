// Vite builds the static app; vitest runs two projects: pure unit tests, and browser tests in Chromium.
// The plugin `lecture-page` renders the lecture (registry + derivations, typeset with KaTeX) into
// index.html at dev and build time, so the browser receives finished HTML and no KaTeX JavaScript.
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runnerImport, type Plugin } from 'vite';
import { defineConfig } from 'vitest/config';
import type { DerivationsModule, RegistryModule } from './src/lecture/page-source';

const PAGE_MARKER = '<!--lecture-page-->';
const here = (path: string): string => fileURLToPath(new URL(path, import.meta.url));

/** Imports a TypeScript module through Vite's module runner; null when the file does not exist (yet). */
async function load<T>(path: string): Promise<T | null> {
  if (!existsSync(path)) return null;
  const { module } = await runnerImport<T>(path, { configFile: false, logLevel: 'error' });
  return module;
}

/** Fills index.html's page marker with the rendered lecture; reloads the page when its data changes. */
function lecturePage(): Plugin {
  return {
    name: 'lecture-page',
    async transformIndexHtml(html) {
      if (!html.includes(PAGE_MARKER)) return html;
      const [registry, derivations, page] = await Promise.all([
        load<RegistryModule>(here('./src/lecture/sections.ts')),
        load<DerivationsModule>(here('./src/derivations/index.ts')),
        load<typeof import('./src/lecture/page-source')>(here('./src/lecture/page-source.ts')),
      ]);
      if (!page) throw new Error('lecture-page: src/lecture/page-source.ts is missing');
      return html.replace(PAGE_MARKER, () => page.renderLecture(registry, derivations));
    },
    handleHotUpdate({ file, server }) {
      if (/[/\\]src[/\\](lecture|derivations|ui[/\\]tex)/.test(file)) server.ws.send({ type: 'full-reload' });
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [lecturePage()],
  build: {
    outDir: 'dist',
    target: 'es2022',
    reportCompressedSize: true,
  },
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/browser/**'],
          environment: 'node',
        },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/browser/global-setup.ts'],
          testTimeout: 60_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
