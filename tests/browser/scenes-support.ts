// Helpers for the scene browser tests: count WebGL contexts, read the host's frame counts, read a
// scene's pixels back from its canvas, and save screenshots for review.
import { mkdir } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { expect } from 'vitest';
import { openApp, type AppPage, type OpenOptions } from './harness';
import type { SceneStats } from '../../src/host/stats';

/**
 * Runs before the page's scripts: counts every WebGL context created (window.__glContexts holds
 * them, so a test can lose and restore one) and the listeners on window and document.
 */
const INSTRUMENT = `(() => {
  const contexts = [];
  window.__glContexts = contexts;
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    const ctx = original.call(this, type, ...rest);
    if (ctx && /webgl/.test(type) && !contexts.includes(ctx)) contexts.push(ctx);
    return ctx;
  };
  window.__globalListeners = 0;
  for (const target of [window, document]) {
    const add = target.addEventListener.bind(target);
    const remove = target.removeEventListener.bind(target);
    target.addEventListener = (...a) => { window.__globalListeners++; return add(...a); };
    target.removeEventListener = (...a) => { window.__globalListeners--; return remove(...a); };
  }
})();`;

/** Opens the app with the instrumentation in place from the first script on. */
export async function openInstrumented(path: string, options: OpenOptions = {}): Promise<AppPage> {
  return openApp(path, { ...options, initScript: INSTRUMENT });
}

/**
 * Opens the app at `path` (instrumented), scrolls to scene `id`, and waits until it has mounted,
 * drawn and gone idle; returns the page with the scene's frame count.
 */
export async function openScene(
  id: string,
  path = '',
  options: OpenOptions = {},
): Promise<{ app: AppPage; page: Page; frames: number }> {
  const app = await openInstrumented(path, options);
  await showScene(app.page, id);
  return { app, page: app.page, frames: await settle(app.page, id) };
}

/**
 * Every scene frame: the scope for finding a scene's controls by role or label. Playwright's role
 * engine reads every element in its scope, and the whole page holds some 50,000 (about 200 ms a
 * query there, 5 ms inside the frames).
 */
export const SCENES = '.scene-frame';

/** The frame of scene `id`. */
export const frameOf = (id: string): string => `#scene-${id}`;

/** The host's counters. */
export const sceneStats = (page: Page): Promise<SceneStats> =>
  page.evaluate(() => JSON.parse(JSON.stringify(window.__sceneStats)) as SceneStats);

/** WebGL contexts the page created so far. */
export const glContextCount = (page: Page): Promise<number> =>
  page.evaluate(() => (window as unknown as { __glContexts: unknown[] }).__glContexts.length);

/** Scrolls frame `#scene-<id>` into view and waits until its scene is mounted and has drawn. */
export async function showScene(page: Page, id: string): Promise<void> {
  await page.locator(`#scene-${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction(
    (sceneId) => {
      const s = window.__sceneStats?.scenes[sceneId];
      return s?.state === 'mounted' && s.frames > 0;
    },
    id,
    { timeout: 30_000 },
  );
}

/**
 * Waits until scene `id` is idle, as the page signals it: for two frames in a row, no frame pending
 * in the host's loop, no new frame drawn by the scene, no font loading and no scene loading (either
 * may change the layout and so the picture's size). Returns the scene's frame count.
 */
export function settle(page: Page, id: string): Promise<number> {
  return page.evaluate(async (sceneId) => {
    // The next frame, or a second without one: a stalled renderer then meets the deadline below.
    const nextFrame = () =>
      new Promise<void>((resolve) => {
        requestAnimationFrame(() => resolve());
        setTimeout(resolve, 1000);
      });
    const deadline = performance.now() + 60_000;
    let frames = -1;
    for (let quiet = 0; quiet < 2;) {
      await nextFrame();
      const stats = window.__sceneStats;
      const now = stats?.scenes[sceneId]?.frames ?? 0;
      const still =
        stats !== undefined &&
        !stats.pending &&
        document.fonts.status === 'loaded' &&
        !Object.values(stats.scenes).some((s) => s.state === 'loading');
      quiet = still && now === frames ? quiet + 1 : 0;
      frames = now;
      if (performance.now() > deadline) throw new Error(`scene ${sceneId} never went idle`);
    }
    return frames;
  }, id);
}

/**
 * Starts a window in which scene `id` (now at `frames`) must stay idle. The returned check, called
 * after other work, waits until the window has lasted `ms`, then asserts that the scene drew no
 * frame and the host ran no frame callback at all since the window began.
 */
export async function idleWindow(
  page: Page,
  id: string,
  frames: number,
  ms: number,
): Promise<() => Promise<void>> {
  const { ticks } = await sceneStats(page);
  const start = Date.now();
  return async () => {
    await page.waitForTimeout(Math.max(0, ms - (Date.now() - start)));
    const after = await sceneStats(page);
    expect(after.scenes[id]!.frames, `${id}: frames drawn while idle`).toBe(frames);
    expect(after.ticks, 'frame callbacks while idle').toBe(ticks);
  };
}

/** The scene's canvas pixels: how many are not transparent, and a hash of all of them. */
export function canvasPixels(
  page: Page,
  id: string,
): Promise<{ width: number; height: number; opaque: number; hash: number }> {
  return page.evaluate((sceneId) => {
    const canvas = document.querySelector<HTMLCanvasElement>(`#scene-${sceneId} .scene-canvas`);
    if (!canvas) throw new Error('no canvas');
    const { width, height } = canvas;
    const data = canvas.getContext('2d')!.getImageData(0, 0, width, height).data;
    let opaque = 0;
    let hash = 2166136261;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3]! > 0) opaque++;
      hash = Math.imul(
        hash ^ (data[i]! | (data[i + 1]! << 8) | (data[i + 2]! << 16) | (data[i + 3]! << 24)),
        16777619,
      );
    }
    return { width, height, opaque, hash: hash >>> 0 };
  }, id);
}

/** Saves a screenshot of the frame into test-results/screenshots/<name>.png. */
export async function saveScreenshot(page: Page, selector: string, name: string): Promise<void> {
  await mkdir('test-results/screenshots', { recursive: true });
  await page.locator(selector).screenshot({ path: `test-results/screenshots/${name}.png` });
}

/** The smallest text in the scene's plots, in CSS pixels as drawn (font size × the SVG's scale). */
export function smallestPlotText(page: Page, id: string): Promise<number> {
  return page.evaluate((frame) => {
    const sizes = [
      ...document.querySelectorAll<SVGSVGElement>(`${frame} :is(svg.scene-plot, svg.qm-plot)`),
    ].flatMap((svg) => {
      const box = svg.viewBox.baseVal;
      const scale = box && box.width > 0 ? svg.getBoundingClientRect().width / box.width : 1;
      return [...svg.querySelectorAll('text')].map(
        (t) => parseFloat(getComputedStyle(t).fontSize) * scale,
      );
    });
    return sizes.length > 0 ? Math.min(...sizes) : NaN;
  }, `#scene-${id}`);
}

/** The pairs of elements matching `selector` whose boxes overlap, each as "text / text" (none: []). */
export async function overlappingPairs(
  page: Page,
  selector: string,
): Promise<{ count: number; pairs: string[] }> {
  const boxes = await page.locator(selector).evaluateAll((els) =>
    els.map((e) => {
      const r = e.getBoundingClientRect();
      return {
        text: e.textContent ?? '',
        left: r.left,
        right: r.right,
        top: r.top,
        bottom: r.bottom,
      };
    }),
  );
  const pairs = boxes.flatMap((a, i) =>
    boxes
      .slice(i + 1)
      .filter((b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom)
      .map((b) => `${a.text} / ${b.text}`),
  );
  return { count: boxes.length, pairs };
}
