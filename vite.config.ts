// Vite builds the static app; vitest runs two projects: pure unit tests, and browser tests in Chromium.
// The plugin `lecture-page` renders the lecture (registry + derivations, typeset with KaTeX) into
// index.html at dev and build time, so the browser receives finished HTML and no KaTeX JavaScript.
import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { runnerImport, type Plugin } from 'vite';
import { defineConfig } from 'vitest/config';

const PAGE_MARKER = '<!--lecture-page-->';
const PAGE_SOURCE = fileURLToPath(new URL('./src/lecture/page-source.ts', import.meta.url));

/** Fills index.html's page marker with the rendered lecture; reloads the page when its data changes. */
function lecturePage(): Plugin {
  return {
    name: 'lecture-page',
    async transformIndexHtml(html) {
      if (!html.includes(PAGE_MARKER)) return html;
      // Loaded afresh on every request in dev, so edits to the registry or a derivation show on reload.
      const { module } = await runnerImport<typeof import('./src/lecture/page-source')>(
        PAGE_SOURCE,
        {
          configFile: false,
          logLevel: 'error',
        },
      );
      return html.replace(PAGE_MARKER, () => module.renderLecture());
    },
    handleHotUpdate({ file, server }) {
      if (/[/\\]src[/\\](lecture|derivations|math|ui[/\\]tex)/.test(file))
        server.ws.send({ type: 'full-reload' });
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
    // Two workers even on a 2-core machine: the browser files spend much of their time waiting.
    maxWorkers: Math.max(2, availableParallelism() - 1),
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
          // A worker's files share its modules: one connection to its Chromium and one pool of
          // pages for all of them (tests/browser/harness.ts), not a new one per file.
          isolate: false,
          testTimeout: 240_000,
          hookTimeout: 120_000,
        },
      },
    ],
  },
});
