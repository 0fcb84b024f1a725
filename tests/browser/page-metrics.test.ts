// The whole page as a reader's browser measures it, at 1280×800 and 390×844: load, largest
// contentful paint, long tasks, layout shift over a full scroll, DOM size, scenes and GPU memory
// left after it, JS heap; and a frame of keyframe playback split into its JavaScript and the rest.
// PRINTED for the report, one line each: they are timings, not asserted; only the layout shift,
// which is no timing, is held to at most 0.005.
import { expect, it } from 'vitest';
import { describeInBrowser, expectCleanPages, openApp } from './harness';
import { frameOf, SCENES, showScene } from './scenes-support';
import {
  METRICS_INIT_SCRIPT,
  frameSplit,
  jsHeapMb,
  layoutShift,
  mountedIds,
  pageSize,
  scrollThrough,
  taskMetrics,
  type Spread,
} from './page-metrics';

const ms = (n: number | undefined) => (n === undefined ? 'not reported' : `${Math.round(n)} ms`);

describeInBrowser('page metrics', () => {
  expectCleanPages();

  for (const viewport of [
    { width: 1280, height: 800 },
    { width: 390, height: 844 },
  ]) {
    const size = `${viewport.width}×${viewport.height}`;
    it(`at ${size}: load, LCP, long tasks, CLS over a full scroll, DOM, scenes and heap (printed)`, async () => {
      const { page } = await openApp('', { viewport, initScript: METRICS_INIT_SCRIPT });
      const loaded = await pageSize(page);
      const scrollStart = await page.evaluate(() => performance.now());
      const most = await scrollThrough(page);
      const tasks = await taskMetrics(page);
      const shift = await layoutShift(page, scrollStart);
      const atLoad = await layoutShift(page, 0, scrollStart);
      const scrolled = await pageSize(page);
      const mounted = await mountedIds(page);
      const gpu = await page.evaluate(() => window.__sceneStats!.gpu());
      const heap = await jsHeapMb(page);
      const log = (line: string) => console.log(`[page metrics ${size}] ${line}`);
      log(`load ${ms(tasks.loadMs)}, LCP ${ms(tasks.lcpMs)}`);
      log(
        `long tasks: ${tasks.count} (${tasks.duringLoad} during load), ${ms(tasks.totalMs)} in all, ` +
          `the longest ${ms(tasks.longestMs)}; over 200 ms after load: ${tasks.over200AfterLoad.length}` +
          (tasks.over200AfterLoad.length
            ? ` (${tasks.over200AfterLoad.map((t) => `${ms(t.duration)} at ${ms(t.start)}`).join(', ')})`
            : ''),
      );
      log(
        `CLS over the scroll ${shift.cls.toFixed(4)} (before it, during load: ${atLoad.cls.toFixed(4)})`,
      );
      for (const s of shift.largest)
        log(
          `  shift ${s.value.toFixed(4)} at ${ms(s.at)}: ${s.sources.join(', ') || '(no source)'}`,
        );
      log(
        `DOM ${loaded.elements} elements after load, ${scrolled.elements} after the scroll; ` +
          `page ${scrolled.height} px tall`,
      );
      log(
        `after the scroll: ${mounted.length} scenes mounted (at most ${most} at once), GPU ${JSON.stringify(gpu)}, ` +
          `JS heap ${heap === undefined ? 'not reported' : `${heap.toFixed(1)} MB`}`,
      );
      expect(scrolled.height).toBeGreaterThan(viewport.height); // it did scroll a page
      // The page holds still (issue 16 §2): frames have their size before their scenes mount.
      expect(
        atLoad.cls + shift.cls,
        'layout shift over the load and a full scroll',
      ).toBeLessThanOrEqual(0.005);
    });
  }

  it('keyframe playback at 1280×800: a frame’s JavaScript (update and render) and the rest (printed)', async () => {
    const ID = 'keyframe-interpolation';
    const { page } = await openApp('?debug', { viewport: { width: 1280, height: 800 } });
    await showScene(page, ID);
    const scene = page.locator(frameOf(ID));
    await page.locator(SCENES).getByLabel('Speed', { exact: true }).selectOption('0.25');
    await scene.locator('.scene-viewport').focus();
    await page.keyboard.press('Home');
    await page.keyboard.press(' ');
    await expect.poll(() => scene.getAttribute('data-playing')).toBe('true');
    const split = await frameSplit(page, 3000);
    const f = (x: Spread) => `median ${x.median.toFixed(1)} ms, p95 ${x.p95.toFixed(1)} ms`;
    console.log(
      `[page metrics keyframe playback 1280×800] over ${split.frames} frames: JavaScript (update and render call) ${f(split.js)}; ` +
        `raster (the rest of the frame) ${f(split.raster)}, of which the copy into the scene's canvas, waiting for the WebGL raster, ` +
        `${f(split.copy)}; whole frame ${f(split.whole)}`,
    );
    expect(split.frames).toBeGreaterThan(3);
  });
});
