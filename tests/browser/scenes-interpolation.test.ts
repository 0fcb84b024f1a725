// The interpolation scene in the real Chromium: the number of ghost copies equals n (data attribute
// and readout), keys and drags respond, nothing is drawn while idle, each method and the long way
// round show, it renders alone in embed mode at 360 px; no NaN on screen, no console errors, axe clean.
import { expect, it } from 'vitest';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import { aloneAt360, BAD_TEXT, frameText, PLOT_TEXT_PX, sideScroll } from './scene-checks';

describeInBrowser('scene interpolation', () => {
  const ID = 'interpolation';

  it('shows n ghost copies for the slider’s n, draws, and idles at zero frames', async () => {
    const { app, page, frames } = await scenes.openScene(ID);
    const idle = await scenes.idleWindow(page, ID, frames, 1500); // the checks until the screenshots run inside the window
    const px = await scenes.canvasPixels(page, ID);
    expect(px.opaque / (px.width * px.height)).toBeGreaterThan(0.02);
    expect(await page.getAttribute(scenes.frameOf(ID), 'data-ghosts')).toBe('6');
    expect(await frameText(page, ID)).toMatch(/each of the 6 steps turns by 2θ\/n = 20\.0°/);
    await idle();
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-interpolation'); // may scroll: outside the window
    await page.screenshot({ path: 'test-results/screenshots/part3b-interpolation-page.png' });
    for (const n of [1, 11, 24]) {
      await page.locator(scenes.frameOf(ID)).getByLabel('Steps n').fill(String(n));
      await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-ghosts')).toBe(String(n));
      expect(await frameText(page, ID)).toContain(`each of the ${n} steps turns`);
      expect(
        await page
          .locator(`${scenes.frameOf(ID)} output`)
          .first()
          .innerText(),
      ).toBe(`n = ${n}`);
      // On the picture: the whole turn and its n steps (the 120° preset).
      expect(
        await page.locator(`${scenes.frameOf(ID)} .scene-caption .caption-full`).textContent(),
      ).toBe(`2θ = 120.0°, in ${n} step${n === 1 ? '' : 's'} of ${(120 / n).toFixed(1)}°`);
    }
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-interpolation-n24');
    expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('keys change n and turn the keyframe; a drag turns it too; the page does not scroll', async () => {
    const { app, page } = await scenes.openScene(ID);
    const viewport = page.locator(`${scenes.frameOf(ID)} .scene-viewport`);
    await viewport.focus();
    const frames = await scenes.settle(page, ID);
    const before = await scenes.canvasPixels(page, ID);
    await page.keyboard.press('+');
    await page.keyboard.press('+');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-ghosts')).toBe('8');
    const readout = await frameText(page, ID);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => frameText(page, ID)).not.toBe(readout);
    expect(await scenes.settle(page, ID)).toBeGreaterThan(frames);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(before.hash);
    const scrollY = await page.evaluate(() => window.scrollY);
    const box = (await viewport.boundingBox())!;
    const after = await frameText(page, ID);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => frameText(page, ID)).not.toBe(after);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
    expect(app.errors).toEqual([]);
  });

  it('each method and the long way round show, with det and orthogonality live, never NaN', async () => {
    const { app, page } = await scenes.openScene(ID, `?embed=${ID}`);
    const frame = page.locator(scenes.frameOf(ID));
    // The way round, the presets and the plot wait in the fold, as a reader finds them.
    await frame.getByText('More controls', { exact: true }).click();
    await frame.getByLabel('Method').selectOption('matrix');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-method')).toBe('matrix');
    const det = Number(await page.getAttribute(scenes.frameOf(ID), 'data-determinant'));
    expect(det).toBeLessThan(0.95); // the preset at t = 0.5 shrinks
    expect(await frameText(page, ID)).toMatch(/det M = 0\.\d{3}/);
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-interpolation-matrix');
    for (const m of ['nlerp', 'euler']) {
      await frame.getByLabel('Method').selectOption(m);
      await scenes.settle(page, ID);
      await scenes.saveScreenshot(page, scenes.frameOf(ID), `part3b-interpolation-${m}`);
      expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    }
    await frame.getByLabel('Method').selectOption('slerp');
    const shortTurn = Number(await page.getAttribute(scenes.frameOf(ID), 'data-step-rotation'));
    await frame.getByLabel('Way round').selectOption('long');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-arc')).toBe('long');
    const longTurn = Number(await page.getAttribute(scenes.frameOf(ID), 'data-step-rotation'));
    expect((shortTurn + longTurn) * 6).toBeCloseTo(2 * Math.PI, 6); // 120° + 240° in six steps
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-interpolation-long');
    // A preset names a short turn: it sets the way round back to short (120°, not 240°).
    await frame.getByRole('button', { name: '120° turn' }).click();
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-arc')).toBe('short');
    expect(await frameText(page, ID)).toMatch(/turns by 2θ = 120\.0°/);
    expect(await scenes.smallestPlotText(page, ID)).toBeGreaterThanOrEqual(PLOT_TEXT_PX); // the speed plot's text
    expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode at 360 px without sideways scrolling; axe finds nothing', async () => {
    const app = await aloneAt360(ID, 'part3b-interpolation-embed-360');
    expect(await sideScroll(app.page)).toBeLessThanOrEqual(0);
  });
});
