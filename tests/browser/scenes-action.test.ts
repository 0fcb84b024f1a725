// The action scene in the real Chromium: the readout's turn is 2θ for the slider's θ; stepping a
// proof panel highlights the matching part of the picture; labels do not overlap; it renders alone
// in embed mode (also at 360 px), draws no frame while idle, shows no NaN, logs no errors.
import { expect, it } from 'vitest';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import { typeInto, embedAlone, aloneAt360 } from './scene-checks';

describeInBrowser('scene action', () => {
  const ID = 'action';
  it('reads out a turn of 2θ for the slider’s θ, at several values', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action');
    for (const theta of [10, 45, 90, 135, 170]) {
      await typeInto(page, 'θ (half the turn) in degrees', String(theta));
      await scenes.settle(page, ID);
      const turn = Number(await page.getAttribute(scenes.frameOf(ID), 'data-turn-deg'));
      expect(turn).toBeCloseTo(2 * theta, 6);
      const text = await page.locator(`${scenes.frameOf(ID)} .action-turn`).innerText();
      expect(text).toContain(`θ = ${theta.toFixed(1)}°`);
      expect(text).toContain(`2θ = ${(2 * theta).toFixed(1)}°`);
      expect(await page.locator(`${scenes.frameOf(ID)} [data-label="turn"]`).innerText()).toBe(
        `2θ = ${(2 * theta).toFixed(1)}°`,
      );
    }
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action-170');
    // The keyboard moves the axis (the drag's alternative): the picture changes.
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    const before = await scenes.canvasPixels(page, ID);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowUp');
    await scenes.settle(page, ID);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(before.hash);
    expect(app.errors).toEqual([]);
  });

  it('stepping through a proof panel highlights the matching part of the picture', async () => {
    const { app, page } = await scenes.openScene(ID);
    const next = (panel: string) =>
      page.locator(`[data-derivation="${panel}"] [data-action="next"]`).click();
    // The panels sit screens below the scene, which is released meanwhile: back at the picture,
    // the highlight is that of the last step taken.
    const highlightBack = async () => {
      await scenes.showScene(page, ID);
      return page.getAttribute(scenes.frameOf(ID), 'data-highlight');
    };
    await next('action-on-v');
    await expect.poll(highlightBack).toBe('along');
    await next('action-on-w');
    await expect.poll(highlightBack).toBe('turn');
    await next('finding-a-basis');
    await expect.poll(highlightBack).toBe('axis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await expect.poll(highlightBack).toBe('basis');
    await scenes.showScene(page, ID);
    await scenes.settle(page, ID);
    expect(await page.locator(`${scenes.frameOf(ID)} .action-caption`).innerText()).toMatch(
      /finding-a-basis, step 5\): the basis/,
    );
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action-highlight-basis');
    expect(app.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    const app = await aloneAt360(ID, 'scenes-action-360');
    expect(app.errors).toEqual([]);
  });

  it('at the start pose no two labels of the picture overlap, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      const app = await embedAlone(ID, width);
      const { page } = app;
      const { count, pairs } = await scenes.overlappingPairs(
        page,
        `${scenes.frameOf(ID)} .picture-label:not([hidden])`,
      );
      expect(count).toBeGreaterThanOrEqual(6);
      expect(pairs, `at ${width} px`).toEqual([]);
      expect(app.errors).toEqual([]);
    }
  });
});
