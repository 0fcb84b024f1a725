// The cardan-orders scene in the real Chromium: two ghosts for two Euler orders, overlapping for the
// slide's preset; typed angles and order switches separate them; a drag and the keys turn the view;
// nothing drawn while idle; renders alone in embed mode; no NaN, no console errors.
import { expect, it, vi } from 'vitest';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import * as check from './scene-checks';

vi.setConfig({ testTimeout: 150_000 }); // the shared 2-core machine is slow; nothing here is timed

describeInBrowser('scene cardan-orders', () => {
  const ID = 'cardan-orders';

  it('draws two ghosts that overlap for the slide preset, and idles at zero frames', async () => {
    const app = await scenes.openInstrumented('');
    await check.drawsAndIdles(app, ID, 'scenes-cardan-orders');
    const { page } = app;
    expect(await page.getAttribute(scenes.frameOf(ID), 'data-overlap')).toBe('true');
    const text = await check.frameText(page, ID);
    expect(text).toMatch(/equal up to sign/);
    expect(text).toMatch(/q_A = \(w 0\.000, x 0\.000, y 0\.000, z −1\.000\)/);
    expect(text).toMatch(/q_B = \(w 0\.000, x 0\.000, y 0\.000, z 1\.000\)/);
    expect(text).toMatch(/the quaternions are equal up to sign: q_B = −q_A/);
  });

  it('typing a different roll for B separates the ghosts; switching orders of the same triple too', async () => {
    const { app, page } = await scenes.openScene(ID, `?embed=${ID}`); // the scene alone: what it shows, not the page
    // The angles and orders wait in the fold, as a reader finds them.
    await page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();
    await check.typeInto(page, 'Roll B in degrees', '150');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-overlap')).toBe('false');
    expect(await check.frameText(page, ID)).toMatch(/a turn of 30\.0° takes A onto B/);
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: 'Same three angles, two orders' })
      .click();
    await expect
      .poll(() => check.frameText(page, ID))
      .toMatch(/A turns in order XYZ, B in order ZYX/);
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-cardan-orders-two-orders');
    await page
      .locator(scenes.SCENES)
      .getByLabel('Order', { exact: true })
      .nth(1)
      .selectOption('XYZ');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-relation')).toBe('equal');
    expect(app.errors).toEqual([]);
  });

  it('a drag turns the view (redraws, page does not scroll); the arrow keys do too', async () => {
    const { page, frames } = await scenes.openScene(ID);
    const before = await scenes.canvasPixels(page, ID);
    const scrollY = await page.evaluate(() => window.scrollY);
    await check.drag(page, ID, 60, 20);
    const after = await scenes.settle(page, ID);
    expect(after).toBeGreaterThan(frames);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(before.hash);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
    expect(await check.keysRedraw(page, ID, ['ArrowLeft', 'ArrowUp'])).toBeGreaterThan(0);
  });

  it('renders alone in embed mode', async () => {
    await check.rendersAlone(
      await scenes.openInstrumented(`?embed=${ID}`),
      ID,
      'scenes-cardan-orders-embed',
    );
  });
});
