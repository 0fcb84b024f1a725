// The scene host in the real Chromium: one WebGL context for the whole page, no frames while idle,
// a clear message without WebGL or after a lost context, and a redraw on restore (leaks and ?debug:
// scenes-host-debug.test.ts).
import { expect, it } from 'vitest';
import { describeInBrowser, pageStill } from './harness';
import {
  canvasPixels,
  glContextCount,
  idleWindow,
  openInstrumented,
  openScene,
  saveScreenshot,
  sceneStats,
} from './scenes-support';

const NO_WEBGL = /needs WebGL/;

describeInBrowser('scene host', { timeout: 180_000 }, () => {
  it('keeps one WebGL context while scrolling through every scene, with no context warning', async () => {
    const app = await openInstrumented('');
    const { page } = app;
    const screen = await page.evaluate(() => window.innerHeight);
    const height = () => page.evaluate(() => document.documentElement.scrollHeight);
    // To the very bottom: the page grows as scenes mount, so its height is read at each step.
    for (let y = 0; y <= (await height()); y += screen) {
      // A screen at a time: every part of the page passes through the viewport.
      await page.evaluate((top) => window.scrollTo(0, top), y);
      await pageStill(page); // the scenes that came near have loaded
      expect(await glContextCount(page)).toBeLessThanOrEqual(1);
    }
    const frameIds = await page.$$eval('figure.scene-frame[data-scene]', (fs) =>
      fs.map((f) => f.getAttribute('data-scene')),
    );
    expect(frameIds.length).toBeGreaterThan(5);
    const stats = await sceneStats(page);
    expect(stats.contexts).toBe(1);
    expect(await glContextCount(page)).toBe(1);
    // Every scene mounted on the way; those two screens behind were released again.
    for (const id of frameIds)
      expect([id, stats.scenes[id!]?.state]).toEqual([
        id,
        expect.stringMatching(/^(mounted|released)$/),
      ]);
    expect(stats.scenes['gimbal-lock']?.state).toBe('released');
    expect(app.warnings.join('\n')).not.toMatch(/Too many active WebGL contexts/);
    expect(app.errors).toEqual([]);
  });

  it('draws zero frames while the page is idle for 2 s', async () => {
    const { page, frames } = await openScene('gimbal-lock');
    const idle = await idleWindow(page, 'gimbal-lock', frames, 2000);
    await idle(); // no frame drawn, not even an empty frame callback ran
  });

  it('does not load, update or draw scenes far from the viewport', async () => {
    const app = await openInstrumented('');
    const stats = await sceneStats(app.page);
    const far = Object.values(stats.scenes).filter((s) => !s.near);
    expect(far.length).toBeGreaterThan(0);
    for (const s of far) expect(s.frames).toBe(0);
    // The gimbal frame is not near on first load of the full page: three.js has not been loaded.
    if (!stats.scenes['gimbal-lock']?.near) expect(stats.contexts).toBe(0);
  });

  it('with WebGL disabled, the frame shows its message and the prose still works', async () => {
    const app = await openInstrumented('', {
      chromiumArgs: ['--disable-webgl', '--disable-webgl2'],
    });
    const { page } = app;
    await page.locator('#scene-gimbal-lock').scrollIntoViewIfNeeded();
    await page.waitForFunction(
      () => window.__sceneStats?.scenes['gimbal-lock']?.state === 'no-webgl',
    );
    const message = page.locator('#scene-gimbal-lock .scene-message');
    await expect.poll(() => message.isVisible()).toBe(true);
    expect(await message.innerText()).toMatch(NO_WEBGL);
    expect(await page.locator('body').innerText()).toContain('Quaternion');
    expect((await sceneStats(page)).webgl).toBe('unavailable');
    expect(await glContextCount(page)).toBe(0);
    expect(app.errors).toEqual([]);
    await saveScreenshot(page, '#scene-gimbal-lock', 'scenes-host-no-webgl');
  });

  it('a lost context shows the message in the frame; the restored context redraws the scene', async () => {
    const { page, frames } = await openScene('gimbal-lock');
    await page.evaluate(() => {
      const gl = (window as unknown as { __glContexts: WebGL2RenderingContext[] }).__glContexts[0]!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose =
        gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
    });
    await page.waitForFunction(() => window.__sceneStats?.webgl === 'lost');
    const message = page.locator('#scene-gimbal-lock .scene-message');
    expect(await message.isVisible()).toBe(true);
    expect(await message.innerText()).toMatch(/context/);
    await page.evaluate(() =>
      (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext(),
    );
    await page.waitForFunction(() => window.__sceneStats?.webgl === 'ok');
    await page.waitForFunction(
      (n) => (window.__sceneStats?.scenes['gimbal-lock']?.frames ?? 0) > n,
      frames,
    );
    expect(await message.isVisible()).toBe(false);
    expect((await canvasPixels(page, 'gimbal-lock')).opaque).toBeGreaterThan(1000);
    expect(await glContextCount(page)).toBe(1);
  });
});
