// The great-circle scene in the real Chromium: the sphere, u, v and their circle; dragging v's handle
// moves v, a drag elsewhere turns the view, the keys move v and u; the roll slider; it idles and
// renders alone in embed mode.
import { expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { START, START_VIEW } from '../../src/scenes/great-circle/logic';
import { projectToPicture } from '../../src/scenes/shared/orbit-camera';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import * as check from './scene-checks';

vi.setConfig({ testTimeout: 150_000 }); // the shared 2-core machine is slow; nothing here is timed

describeInBrowser('scene great-circle', () => {
  const ID = 'great-circle';
  /** Opens the fold with u, v, n and w in numbers, as a reader would. */
  const openMore = (page: Page) =>
    page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();
  /** The "u = (…)   v = (…)" readout line (in the fold: open it first). */
  const vectors = async (page: Page) =>
    (await check.frameText(page, ID)).match(/u = \([^)]*\)\s+v = \([^)]*\)/)?.[0] ?? '';

  it('draws the sphere, the vectors and the circle, and idles', async () => {
    const app = await scenes.openInstrumented('');
    await check.drawsAndIdles(app, ID, 'scenes-great-circle');
    await openMore(app.page);
    const text = await check.frameText(app.page, ID);
    expect(text).toMatch(/n = u×v\/\|u×v\| = \(/);
    expect(text).toMatch(/w = v×n = \(/);
    expect(text).toMatch(/What if we want to roll at the same time\? Try the roll slider/);
  });

  it('dragging the v handle moves v; dragging elsewhere turns the view; arrows move v and Shift+arrows u', async () => {
    const { app, page } = await scenes.openScene(ID);
    await openMore(page); // first: opening it may scroll the page
    const box = (await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).boundingBox())!;
    // Where v's handle is, from the scene's own projection (pure module, same numbers as the page).
    const at = projectToPicture(START_VIEW, START.v, box.width, box.height);
    const start = await vectors(page);
    await check.drag(page, ID, 30, 25, at.x / box.width, at.y / box.height);
    await expect.poll(() => vectors(page)).not.toBe(start);
    expect((await vectors(page)).startsWith(start.slice(0, start.indexOf('v =')).trim())).toBe(
      true,
    ); // u did not move
    const moved = await vectors(page);
    const pixels = await scenes.canvasPixels(page, ID);
    await check.drag(page, ID, 50, 0, 0.05, 0.9); // a corner: no handle there
    await scenes.settle(page, ID);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(pixels.hash);
    expect(await vectors(page)).toBe(moved);
    expect(await check.keysRedraw(page, ID, ['ArrowRight'])).toBeGreaterThan(0);
    const afterV = await vectors(page);
    expect(afterV).not.toBe(moved);
    await page.keyboard.press('Shift+ArrowUp');
    await expect.poll(() => vectors(page)).not.toBe(afterV);
    expect(app.errors).toEqual([]);
  });

  it('the roll slider: u still lands on v, and the message says why two vectors are not enough', async () => {
    const { app, page } = await scenes.openScene(ID, `?embed=${ID}`); // the scene alone: what it shows, not the page
    await openMore(page);
    // Halfway along (the start), without roll: the readout says the turn so far, half of the whole.
    const [, sofar, whole] =
      /now, at 50%: q_t = \(.+\), turned (\d+\.\d)° of (\d+\.\d)°/.exec(
        await check.frameText(page, ID),
      ) ?? [];
    expect(Number(sofar)).toBeCloseTo(Number(whole) / 2, 0);
    await check.typeInto(page, 'Roll about v in degrees', '90');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-roll')).toBe('90.0');
    const text = await check.frameText(page, ID);
    expect(text).toMatch(/roll about v is free: many rotations take u to v/);
    expect(text).toMatch(/\|q u q⁻¹ − v\| = 0\.000000: at 100%, u lands on v/);
    await page.locator(scenes.SCENES).getByRole('button', { name: 'Turn u onto v' }).click();
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-great-circle-roll');
    await page.locator(scenes.SCENES).getByRole('button', { name: 'Make v = −u' }).click();
    await expect.poll(() => check.frameText(page, ID)).toMatch(/v = −u: u × v = 0/);
    // The text says the half turn is about n: q_arc's numbers are (0, n), the n shown above them.
    const opposite = await check.frameText(page, ID);
    const [, n] = /n = u×v\/\|u×v\| = \((.+?)\) \(u ∥ v: one choice\)/.exec(opposite) ?? [];
    const [nx, ny, nz] = (n ?? '').split(', ');
    expect(opposite).toContain(`q_arc = (w 0.000, x ${nx}, y ${ny}, z ${nz}): u → v about n`);
    expect(opposite).not.toMatch(/NaN|undefined|Infinity/);
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode', async () => {
    await check.rendersAlone(
      await scenes.openInstrumented(`?embed=${ID}`),
      ID,
      'scenes-great-circle-embed',
    );
  });
});
