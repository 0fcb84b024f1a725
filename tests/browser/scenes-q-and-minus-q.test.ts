// The q-and-minus-q scene in the real Chromium: −q leaves the pixels identical, slerp q → −q turns
// 360°, and no control reaches past the frame, in the page and alone, at 1280 and 375 px.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import { embedAlone, aloneAt360 } from './scene-checks';

/** Elements inside the frame whose right edge passes the frame's right edge (more than 0.5 px). */
async function overflowingRight(page: Page, id: string): Promise<string[]> {
  return page.evaluate((sel) => {
    const frame = document.querySelector<HTMLElement>(sel)!;
    const right = frame.getBoundingClientRect().right;
    return Array.from(frame.querySelectorAll<HTMLElement>('*'))
      .filter((e) => e.getClientRects().length > 0 && e.getBoundingClientRect().right > right + 0.5)
      .map(
        (e) =>
          `${e.tagName.toLowerCase()}.${e.className} right=${e.getBoundingClientRect().right.toFixed(0)} > ${right.toFixed(0)}`,
      );
  }, scenes.frameOf(id));
}

describeInBrowser('scene q-and-minus-q', () => {
  const ID = 'q-and-minus-q';
  const viewportShot = (page: Page) =>
    page.locator(`${scenes.frameOf(ID)} .scene-viewport`).screenshot();

  it('switching q to −q leaves the pixels identical, at t = 0 and mid-slerp', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    const toggle = page.locator(scenes.SCENES).getByRole('button', { name: 'Use −q instead of q' });
    for (const presses of [0, 6]) {
      await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
      for (let i = 0; i < presses; i++) await page.keyboard.press('ArrowRight');
      await toggle.focus(); // the same focus in both shots
      const frames = await scenes.settle(page, ID);
      const pixels = await scenes.canvasPixels(page, ID);
      const shot = await viewportShot(page);
      const sign = await page.getAttribute(scenes.frameOf(ID), 'data-sign');
      await toggle.click();
      await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-sign')).not.toBe(sign);
      expect(await scenes.settle(page, ID)).toBeGreaterThan(frames); // it did draw again
      expect(await scenes.canvasPixels(page, ID)).toEqual(pixels);
      expect(Buffer.compare(await viewportShot(page), shot)).toBe(0);
    }
    expect(await page.locator(scenes.frameOf(ID)).innerText()).toMatch(
      /identical, entry for entry/,
    );
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-q-and-minus-q');
    expect(app.errors).toEqual([]);
  });

  it('slerp from q to −q turns the aeroplane a full 360°', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    await page.locator(scenes.SCENES).getByRole('slider', { name: 'slerp t' }).fill('0.5');
    await expect
      .poll(async () => Number(await page.getAttribute(scenes.frameOf(ID), 'data-turn-deg')))
      .toBeCloseTo(180, 6);
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-q-and-minus-q-half');
    await page.locator(scenes.SCENES).getByRole('slider', { name: 'slerp t' }).fill('1');
    await expect
      .poll(async () => Number(await page.getAttribute(scenes.frameOf(ID), 'data-turn-deg')))
      .toBeCloseTo(360, 6);
    expect(await page.locator(scenes.frameOf(ID)).innerText()).toMatch(
      /turned from q so far: 360\.0°/,
    );
    expect(await page.locator(scenes.frameOf(ID)).innerText()).not.toMatch(/Erratum 4/); // folded
    await page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();
    expect(await page.locator(scenes.frameOf(ID)).innerText()).toMatch(/Erratum 4/);
    expect(app.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    await aloneAt360(ID, 'scenes-q-and-minus-q-360');
  });

  it('no control reaches past the frame’s right edge, at 1280 and 375 px, in the page and alone, also mid-slerp as −q', async () => {
    for (const [path, width] of [
      ['', 1280],
      ['', 375],
      [`?embed=${ID}`, 375],
    ] as const) {
      const { app, page } = await scenes.openScene(ID, path, { viewport: { width, height: 900 } });
      expect(await overflowingRight(page, ID)).toEqual([]);
      // the controls column holds its content: nothing wider than the column
      expect(
        await page
          .locator(`${scenes.frameOf(ID)} .scene-controls`)
          .evaluate((e) => e.scrollWidth - e.clientWidth),
      ).toBeLessThanOrEqual(0);
      await page
        .locator(scenes.SCENES)
        .getByRole('button', { name: 'Use −q instead of q' })
        .click();
      await page.locator(scenes.SCENES).getByRole('slider', { name: 'slerp t' }).fill('0.37');
      await scenes.settle(page, ID);
      expect(await overflowingRight(page, ID)).toEqual([]);
      await scenes.saveScreenshot(
        page,
        scenes.frameOf(ID),
        `scenes-q-and-minus-q-fit-${path ? 'alone' : 'page'}-${width}`,
      );
      expect(app.errors).toEqual([]);
      await app.close();
    }
  }, 180_000);
});
