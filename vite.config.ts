// Vite builds the static app; vitest runs two projects: pure unit tests, and browser tests in Chromium.
// The plugin `lecture-page` renders the lecture (registry + derivations, typeset with KaTeX) into
// index.html at dev and build time, so the browser receives finished HTML and no KaTeX JavaScript.
import { createHash } from 'node:crypto';
import { availableParallelism } from 'node:os';
import { resolve } from 'node:path';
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

/**
 * The built page's Content-Security-Policy. Scripts come only from the page's own origin, plus the
 * inline scripts the build itself wrote (allowed by their hashes, so one injected at run time never
 * runs). Inline style attributes stay allowed: KaTeX positions every glyph with them. Fonts may be
 * data: URIs (Vite inlines the smallest KaTeX font). Images may be blob: URLs: Save picture decodes a
 * scene's SVG overlay through one (src/host/picture). Not in dev: Vite's dev server injects styles.
 */
function contentSecurityPolicy(html: string): string {
  const hashes = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map(
    ([, body]) => `'sha256-${createHash('sha256').update(body!).digest('base64')}'`,
  );
  return [
    "default-src 'self'",
    ['script-src', "'self'", ...hashes].join(' '),
    "style-src 'self' 'unsafe-inline'",
    "font-src 'self' data:",
    "img-src 'self' blob:",
    "object-src 'none'",
    "base-uri 'self'",
    "form-action 'self'",
  ].join('; ');
}

/**
 * After the build is written: each scene's poster, taken from the built page in headless Chromium
 * (src/lecture/posters.ts). Without Chromium the build says so, and the frames show their sentence
 * alone until their scenes mount. POSTERS=0 skips them.
 */
function scenePosters(): Plugin {
  let outDir = '';
  return {
    name: 'scene-posters',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      if (process.env.POSTERS === '0') return;
      const { posterBrowser, writePosters } = await import('./src/lecture/posters');
      const chromium = posterBrowser();
      if (!chromium) {
        this.warn('no Chromium (set CHROMIUM_PATH): the scenes have no posters in this build');
        return;
      }
      const start = performance.now();
      const posters = await writePosters(outDir, chromium);
      const ms = Math.round(performance.now() - start);
      this.info(`${posters.length} scene posters taken in ${ms} ms`);
    },
  };
}

/** Puts the policy first in the built page's head, before anything it governs. */
function lockedDown(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler: (html) =>
        html.replace(
          /<head>/,
          () =>
            `<head>\n    <meta http-equiv="Content-Security-Policy" content="${contentSecurityPolicy(html)}" />`,
        ),
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [lecturePage(), lockedDown(), scenePosters()],
  build: {
    outDir: 'dist',
    target: 'es2022',
    reportCompressedSize: true,
    rollupOptions: {
      // embed.js, for course pages (src/course/embed.ts): at a fixed name, importing nothing.
      input: {
        index: fileURLToPath(new URL('./index.html', import.meta.url)),
        embed: fileURLToPath(new URL('./src/course/embed.ts', import.meta.url)),
      },
      output: {
        entryFileNames: (chunk) =>
          chunk.name === 'embed' ? 'embed.js' : 'assets/[name]-[hash].js',
      },
    },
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
