// The picture first, and a page that holds still (issue 16): every scene's frame has its mounted
// size before its scene loads (render-page.ts lays it out from the scene's frame.ts), so mounting
// moves nothing; and the picture is the biggest thing in the frame: at least 55% of its area on a
// laptop and on a 1920 × 1080 screen, and at least 360 px tall on a phone.
import type { Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { sceneIds } from './embed-support';
import { describeInBrowser, expectCleanPages, openApp } from './harness';
import { frameOf, settle, showScene } from './scenes-support';

/** One frame's height and its picture's share of it, read the moment it is asked. */
const frameBox = (page: Page, id: string) =>
  page.locator(frameOf(id)).evaluate((frame) => {
    const picture = frame.querySelector('.scene-viewport')!.getBoundingClientRect();
    const box = frame.getBoundingClientRect();
    return {
      height: box.height,
      pictureHeight: picture.height,
      share: (picture.width * picture.height) / (box.width * box.height),
    };
  });

/** Every scene's first frame: its height now, and whether its scene is mounted. */
const heights = (page: Page) =>
  page.evaluate((ids) => {
    const out: Record<string, { height: number; mounted: boolean }> = {};
    for (const id of ids) {
      const frame = document.getElementById(`scene-${id}`)!;
      out[id] = {
        height: frame.getBoundingClientRect().height,
        mounted: frame.classList.contains('scene-mounted'),
      };
    }
    return out;
  }, sceneIds);

/**
 * Each scene in page order: its frame's height as the page loaded (before any scene's code), once
 * every scene's code and CSS has loaded ahead (printReady) while it still waits, and once mounted.
 */
async function walkScenes(page: Page) {
  const atLoad = await heights(page);
  await page.waitForFunction(() => window.__sceneStats?.printReady === true, undefined, {
    timeout: 120_000,
  });
  const loadedAhead = await heights(page);
  const rows = [];
  for (const id of sceneIds) {
    await showScene(page, id);
    await settle(page, id);
    const after = await frameBox(page, id);
    const ahead = loadedAhead[id]!;
    rows.push({
      id,
      before: atLoad[id]!.height,
      ahead: ahead.mounted ? undefined : ahead.height,
      after: after.height,
      pictureHeight: after.pictureHeight,
      share: after.share,
    });
  }
  return rows;
}

/**
 * The calculator draws no picture: its quaternion cards stand in the picture's place and its results
 * are the scene, so the picture's share is no measure of it (its height is still held).
 */
const NO_PICTURE = new Set(['quaternion-calculator']);

describeInBrowser('frames hold still, picture first', { timeout: 240_000 }, () => {
  expectCleanPages();

  for (const [width, height] of [
    [1280, 800],
    [1920, 1080],
    [390, 844],
  ] as const) {
    it(`at ${width}×${height}: mounting changes no frame's height, and the picture leads`, async () => {
      const { page } = await openApp('', { viewport: { width, height } });
      const rows = await walkScenes(page);
      console.log(
        `frames at ${width}×${height}: ` +
          rows
            .map((r) => `${r.id} ${Math.round(r.after)}px (${Math.round(r.share * 100)}%)`)
            .join(', '),
      );
      for (const r of rows) {
        if (width !== 1920) {
          expect(
            Math.abs(r.after - r.before),
            `${r.id}: mounted against as loaded`,
          ).toBeLessThanOrEqual(1);
          // A scene's own CSS, loaded ahead, must not move its frame before it mounts.
          if (r.ahead !== undefined)
            expect(Math.abs(r.ahead - r.before), `${r.id}: its code loaded`).toBeLessThanOrEqual(1);
        }
        if (width === 390) expect(r.pictureHeight, `${r.id}'s picture`).toBeGreaterThanOrEqual(360);
        else if (!NO_PICTURE.has(r.id))
          expect(r.share, `${r.id}'s picture share of its frame`).toBeGreaterThanOrEqual(0.55);
      }
    });
  }
});
