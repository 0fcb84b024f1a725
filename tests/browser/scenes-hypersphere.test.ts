// The hypersphere scene in the real Chromium: alone it draws on the page's one context and idles at
// zero frames, axe-clean; the pole switch changes the picture and the readouts; a closed drag loop
// closes the path; the "Show on S³" links of q-and-minus-q and interpolation carry their
// quaternions into it; at 390 px the picture is the widest thing and nothing scrolls sideways.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import { BAD_TEXT, embedAlone, frameText, sideScroll } from './scene-checks';

const ID = 'hypersphere';
const data = (page: Page, name: string) => page.getAttribute(scenes.frameOf(ID), `data-${name}`);

/** Follows scene `from`'s "Show on S³" link and waits for the hypersphere scene to draw. */
async function followLink(page: Page, from: string): Promise<string> {
  const link = page.locator(`${scenes.frameOf(from)} a[data-s3-link]`);
  const href = (await link.getAttribute('href'))!;
  await link.click();
  await page.waitForURL(/embed=hypersphere/);
  await scenes.showScene(page, ID);
  await scenes.settle(page, ID);
  return href;
}

describeInBrowser('scene hypersphere', () => {
  it('draws alone and idles; the pole switch changes picture and readouts; a closed drag loop closes', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    expect(await data(page, 'pole')).toBe('-1');
    expect(await frameText(page, ID)).toMatch(/−q is near the pole: off the map/);
    const before = await scenes.canvasPixels(page, ID);
    await page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();
    await page.locator(scenes.SCENES).getByLabel('Project from').selectOption('1');
    await expect.poll(() => data(page, 'pole')).toBe('1');
    await scenes.settle(page, ID);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(before.hash);
    const text = await frameText(page, ID);
    expect(text).toMatch(/q is near the pole: off the map/);
    expect(text).toMatch(/Seen from the pole \+1: p = v\/\(1 − w\)\. −1 is the centre/);
    expect(await data(page, 'q-on-map')).toBe('false');
    expect(await data(page, 'minus-q-on-map')).toBe('true');
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-hypersphere-pole-plus');

    // A drag out and back to the very pixel it began at: the arcball path comes back to its start.
    const box = (await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).boundingBox())!;
    const [x, y] = [box.x + box.width * 0.5, box.y + box.height * 0.5];
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 120, y - 40, { steps: 6 });
    await page.mouse.move(x, y, { steps: 6 });
    await page.mouse.up();
    await expect.poll(() => data(page, 'loop')).toBe('closed');
    expect(await frameText(page, ID)).toMatch(/The path has come back to its start/);
    expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('q-and-minus-q’s "Show on S³" carries q and −q, and its href follows the toggle', async () => {
    const app = await embedAlone('q-and-minus-q');
    const { page } = app;
    const link = page.locator(`${scenes.frameOf('q-and-minus-q')} a[data-s3-link]`);
    const first = (await link.getAttribute('href'))!;
    expect(first).toMatch(/^\?embed=hypersphere&s3=0\.766044,/); // q = (cos 40°, …)
    await page.locator(scenes.SCENES).getByRole('button', { name: 'Use −q instead of q' }).click();
    await expect
      .poll(() => link.getAttribute('href'))
      .toMatch(/^\?embed=hypersphere&s3=-0\.766044,/);
    await page
      .locator(scenes.frameOf('q-and-minus-q'))
      .getByText('More controls', { exact: true })
      .click(); // the link waits in the fold
    await followLink(page, 'q-and-minus-q');
    expect(await data(page, 'mode')).toBe('slerp');
    const text = await frameText(page, ID);
    expect(text).toMatch(/q₀ = \(w −0\.766, [^)]*\), q₁ = \(w 0\.766, /);
    expect(text).not.toMatch(BAD_TEXT);
    expect(await page.locator(scenes.frameOf(ID)).locator('.s3-link-note').isHidden()).toBe(true);
    expect(app.errors).toEqual([]);
  });

  it('interpolation’s "Show on S³" carries q₀ and q₁ the chosen way round', async () => {
    const app = await embedAlone('interpolation');
    const { page } = app;
    const from = 'interpolation';
    const link = page.locator(`${scenes.frameOf(from)} a[data-s3-link]`);
    const short = await link.getAttribute('href');
    await page.locator(scenes.frameOf(from)).getByText('More controls', { exact: true }).click();
    await page.locator(scenes.frameOf(from)).getByLabel('Way round').selectOption('long');
    await expect.poll(() => link.getAttribute('href')).not.toBe(short);
    const keys = (await frameText(page, from)).match(/q₀ = (\([^)]*\)), q₁ = (\([^)]*\))/)!;
    await followLink(page, from);
    const text = await frameText(page, ID);
    expect(text).toContain(`q₀ = ${keys[1]}, q₁ = ${keys[2]}`);
    expect(await page.locator(scenes.SCENES).getByLabel('Way').inputValue()).toBe('long');
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-hypersphere-from-interpolation');
    expect(app.errors).toEqual([]);
  });

  it('a phone at 390 px: the picture is the widest thing, nothing scrolls sideways, bad links say so', async () => {
    const app = await scenes.openInstrumented(`?embed=${ID}&s3=1,0,0;0,1,0,0`, {
      viewport: { width: 390, height: 844 },
    });
    const { page } = app;
    await scenes.showScene(page, ID);
    await scenes.settle(page, ID);
    expect(await sideScroll(page)).toBeLessThanOrEqual(0);
    const picture = (await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).boundingBox())!;
    expect(picture.width).toBeGreaterThan(300);
    const note = page.locator(`${scenes.frameOf(ID)} .s3-link-note`);
    expect(await note.innerText()).toMatch(/cannot be read: q₀: Type 4 numbers/);
    expect(await data(page, 'mode')).toBe('turn'); // it started from its own path
    await scenes.saveScreenshot(page, 'body', 'scenes-hypersphere-390');
    expect(app.errors).toEqual([]);
  });
});
