// Build time, in Node: each scene's poster, a still of its starting state drawn by the scene's own
// code. The built page is opened in headless Chromium at 1280 × 800; each scene mounts and draws its
// first picture as a reader would see it, and that picture (the frame's .scene-viewport, overlays
// and all) is saved as posters/<id>.jpg. The page is then written again with each frame's picture
// box holding its poster, so that before its scene mounts, and with scripting off, a frame shows
// the picture and the sentence that says what it is.
import { createReadStream, existsSync } from 'node:fs';
import { mkdir, readFile, stat, writeFile } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize } from 'node:path';
import { CHROMIUM_ARGS } from './chromium';

/** Where the posters go, under the build's output folder. */
export const POSTER_DIR = 'posters';

/** The screen the posters are taken on (the laptop the page is laid out for). */
const SCREEN = { width: 1280, height: 800 };

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.jpg': 'image/jpeg',
};

/** Serves `root` on a free local port (only for the posters' browser). */
async function serve(root: string): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    const file = join(root, path.endsWith('/') ? `${path}index.html` : path);
    stat(file).then(
      () => {
        res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
        createReadStream(file).pipe(res);
      },
      () => res.writeHead(404).end(),
    );
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return { server, url: `http://127.0.0.1:${port}/` };
}

/** One poster taken: the scene, and its picture's size in CSS pixels. */
export interface Poster {
  readonly id: string;
  readonly width: number;
  readonly height: number;
}

/** The <img> a frame's picture box holds before its scene mounts (decorative: the sentence beside it says what it is). */
export const posterTag = (p: Poster): string =>
  `<img class="scene-poster" src="./${POSTER_DIR}/${p.id}.jpg" alt="" width="${p.width}" height="${p.height}" loading="lazy" decoding="async">`;

/** `html` with every frame of each posted scene holding its poster first in its picture box. */
export function withPosters(html: string, posters: readonly Poster[]): string {
  const byId = new Map(posters.map((p) => [p.id, p]));
  return html.replace(
    /(<figure class="scene-frame"[^>]*\bdata-scene="([^"]+)"[^>]*>[\s\S]*?<div class="scene-viewport">)/g,
    (whole: string, _open: string, id: string) => {
      const poster = byId.get(id);
      return poster ? whole + posterTag(poster) : whole;
    },
  );
}

/** Takes every scene's poster from the built page in `outDir` and writes the page again with them. */
export async function writePosters(outDir: string, chromiumPath: string): Promise<Poster[]> {
  const { chromium } = await import('playwright-core');
  const { server, url } = await serve(outDir);
  const browser = await chromium.launch({ executablePath: chromiumPath, args: CHROMIUM_ARGS });
  const posters: Poster[] = [];
  try {
    const page = await browser.newPage({ viewport: SCREEN, reducedMotion: 'reduce' });
    await page.goto(url, { waitUntil: 'load', timeout: 120_000 });
    await mkdir(join(outDir, POSTER_DIR), { recursive: true });
    const ids = await page.evaluate(() => [
      ...new Set(
        [...document.querySelectorAll<HTMLElement>('figure.scene-frame[data-scene]')].map(
          (f) => f.dataset.scene!,
        ),
      ),
    ]);
    for (const id of ids) {
      const frame = page.locator(`figure.scene-frame[data-scene="${id}"]`).first();
      await frame.scrollIntoViewIfNeeded();
      await page.waitForFunction(
        (sceneId) => {
          const stats = window.__sceneStats;
          const s = stats?.scenes[sceneId];
          return s?.state === 'mounted' && s.frames > 0 && !stats?.pending;
        },
        id,
        { timeout: 120_000 },
      );
      await page.evaluate(() => document.fonts.ready);
      const picture = frame.locator('.scene-viewport');
      const box = await picture.boundingBox();
      if (!box) continue;
      const jpeg = await picture.screenshot({ type: 'jpeg', quality: 80 });
      await writeFile(join(outDir, POSTER_DIR, `${id}.jpg`), jpeg);
      posters.push({ id, width: Math.round(box.width), height: Math.round(box.height) });
    }
  } finally {
    await browser.close();
    server.close();
  }
  const index = join(outDir, 'index.html');
  await writeFile(index, withPosters(await readFile(index, 'utf8'), posters));
  return posters;
}

/** The Chromium to take posters with, or undefined (the frames then show their sentence alone). */
export function posterBrowser(): string | undefined {
  const path = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
  return existsSync(path) ? path : undefined;
}
