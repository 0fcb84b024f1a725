// The rotation-ball scene in the real Chromium, embedded alone: one WebGL context, no frame while
// idle, no NaN, no axe violation; a 360° turn reads 1 crossing and not shrinkable, a 720° turn 2
// crossings and shrinkable, and the shrink slider at 1 makes the loop a point; at 390 px nothing
// passes the frame and the picture is the biggest thing in it.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import { BAD_TEXT, embedAlone, frameText, rendersAlone } from './scene-checks';

const ID = 'rotation-ball';
const FRAME = scenes.frameOf(ID);

/** The frame's data attribute `name` (data-<name>), once it has the value `want`. */
const attribute = (page: Page, name: string) => () => page.getAttribute(FRAME, `data-${name}`);

describeInBrowser('scene rotation-ball', () => {
  it('alone: draws, idles, one context; 360° crosses once and cannot shrink, 720° twice and shrinks to a point', async () => {
    const app = await embedAlone(ID); // one context, idle 2 s at 0 frames, no NaN, axe clean
    const { page } = app;
    await rendersAlone(app, ID, 'scenes-rotation-ball');
    const controls = page.locator(scenes.SCENES);
    const shrink = controls.getByRole('slider', { name: 'Shrink the loop' });
    expect(await shrink.isDisabled()).toBe(true); // no 360° or 720° loop yet
    expect(await frameText(page, ID)).toMatch(/No turn yet/);

    await controls.getByRole('button', { name: '360°', exact: true }).click();
    await expect.poll(attribute(page, 'crossings')).toBe('1');
    expect(await page.getAttribute(FRAME, 'data-shrinkable')).toBe('false');
    expect(await page.getAttribute(FRAME, 'data-end-sign')).toBe('−1');
    const at360 = await frameText(page, ID);
    expect(at360).toMatch(/crosses the surface: 1 \(odd\)/);
    expect(at360).toMatch(/shrinkable to a point: no/);
    expect(at360).toMatch(/crosses the surface once.*never shrink/s);
    expect(at360).not.toMatch(BAD_TEXT);
    expect(await page.locator(`${FRAME} [data-label^="jump-"]:not([hidden])`).count()).toBe(2);
    const frames360 = await scenes.settle(page, ID);
    const pixels360 = await scenes.canvasPixels(page, ID);
    // Trying to shrink it: the loop gets smaller only by letting its end leave no turn.
    await shrink.fill('50');
    await expect.poll(() => frameText(page, ID)).toMatch(/the end is now 180° from no turn/);
    await shrink.fill('100');
    await expect.poll(() => frameText(page, ID)).toMatch(/360° \+ 360° = 720°/);

    await controls.getByRole('button', { name: '720°', exact: true }).click();
    await expect.poll(attribute(page, 'crossings')).toBe('2');
    expect(await shrink.inputValue()).toBe('0'); // a new loop starts unshrunk
    expect(await page.getAttribute(FRAME, 'data-shrinkable')).toBe('true');
    expect(await page.getAttribute(FRAME, 'data-end-sign')).toBe('+1');
    expect(await frameText(page, ID)).toMatch(/crosses the surface: 2 \(even\)/);
    expect(await shrink.isDisabled()).toBe(false);
    expect(await scenes.settle(page, ID)).toBeGreaterThan(frames360);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(pixels360.hash);

    // Shrinking: past u = 0.5 the two crossings have cancelled; at 1 the loop is the point 0.
    await shrink.fill('70');
    await expect.poll(attribute(page, 'loop-crossings')).toBe('0');
    expect(Number(await page.getAttribute(FRAME, 'data-loop-reach-deg'))).toBeLessThan(180);
    await shrink.fill('100');
    await expect.poll(attribute(page, 'loop-reach-deg')).toBe('0.000');
    const shrunk = await frameText(page, ID);
    expect(shrunk).toMatch(/single point 0/);
    expect(shrunk).toMatch(/reaches θ = 0\.0°: a single point/);
    expect(shrunk).not.toMatch(BAD_TEXT);
    expect(await page.getAttribute(FRAME, 'data-crossings')).toBe('2'); // the path itself still crosses twice

    // Play runs u from 0 again; the slider stops it where it is.
    await controls.getByRole('button', { name: 'Play: shrink the 720° loop' }).click();
    await expect
      .poll(async () => Number(await page.getAttribute(FRAME, 'data-shrink-u')))
      .toBeGreaterThan(0);
    await shrink.fill('20');
    await expect.poll(attribute(page, 'shrink-u')).toBe('0.20');
    const frames = await scenes.settle(page, ID);
    expect(await page.getAttribute(FRAME, 'data-shrink-u')).toBe('0.20'); // it stopped
    expect((await scenes.sceneStats(page)).scenes[ID]!.frames).toBe(frames);
    await scenes.saveScreenshot(page, FRAME, 'scenes-rotation-ball-shrinking');
    expect(app.errors).toEqual([]);
  });

  it('on a 390 px phone: nothing passes the frame, and the picture is the biggest thing in it', async () => {
    const app = await embedAlone(ID, 390);
    const { page } = app;
    await page.locator(scenes.SCENES).getByRole('button', { name: '720°', exact: true }).click();
    await expect.poll(attribute(page, 'crossings')).toBe('2');
    await scenes.settle(page, ID);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      390,
    );
    const fit = await page.evaluate((sel) => {
      const frame = document.querySelector<HTMLElement>(sel)!;
      const right = frame.getBoundingClientRect().right;
      const over = [...frame.querySelectorAll<HTMLElement>('*')]
        .filter(
          (e) => e.getClientRects().length > 0 && e.getBoundingClientRect().right > right + 0.5,
        )
        .map((e) => `${e.tagName.toLowerCase()}.${e.className}`);
      const area = (e: Element) => {
        const r = e.getBoundingClientRect();
        return r.width * r.height;
      };
      const picture = area(frame.querySelector('.scene-viewport')!);
      const biggest = Math.max(...[...frame.querySelectorAll('.scene-controls > *')].map(area));
      return { over, picture, biggest };
    }, FRAME);
    expect(fit.over).toEqual([]);
    expect(fit.picture).toBeGreaterThan(fit.biggest);
    await scenes.saveScreenshot(page, 'body', 'scenes-rotation-ball-390');
    expect(app.errors).toEqual([]);
  });
});
