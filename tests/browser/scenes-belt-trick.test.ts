// The belt-trick scene in the real Chromium: one context, idle at zero frames, axe-clean; after 360°
// "Untangle" flattens the ribbon only by turning the object, and says why (q = −1); after 720° it
// untangles it to flat while the object stays at q = +1; and it fits a phone.
import { expect, it } from 'vitest';
import { describeInBrowser } from './harness';
import { aloneAt360, embedAlone, frameText, typeInto } from './scene-checks';
import * as scenes from './scenes-support';

const ID = 'belt-trick';

describeInBrowser('scene belt-trick', () => {
  it('after 360° flattens only by turning the object, and says why; after 720° untangles to flat, the object held', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    const frame = page.locator(scenes.frameOf(ID));
    const untangle = frame.getByRole('slider', { name: 'Untangle' });
    await frame.getByText('More controls', { exact: true }).click(); // the object's q waits there
    await typeInto(page, 'Turned in degrees', '360');
    await expect.poll(() => frame.getAttribute('data-sign')).toBe('−1');
    expect(await frame.getAttribute('data-untangle')).toBe('object-turns');
    expect(await frameText(page, ID)).toMatch(/path ends at −1/);
    const twisted = await scenes.canvasPixels(page, ID);
    await untangle.fill('50');
    await expect.poll(() => frame.getAttribute('data-object-held')).toBe('false');
    expect(await frameText(page, ID)).toMatch(/only because the object turns: it is 180° away/);
    // All the way: flat, because the object went round once more, to +1 (360° + 360° = 720°).
    await untangle.fill('100');
    await expect.poll(() => frame.getAttribute('data-flat')).toBe('true');
    expect(await frameText(page, ID)).toMatch(
      /the object’s q = \(w 1\.0000, x 0\.0000, y 0\.0000, z 0\.0000\) {2}= \+1/,
    );
    expect(await frameText(page, ID)).toMatch(/360° \+ 360° = 720°/);

    await typeInto(page, 'Turned in degrees', '720');
    await expect.poll(() => frame.getAttribute('data-untangle')).toBe('held');
    expect(await frame.getAttribute('data-flat')).toBe('false');
    expect(await frame.getAttribute('data-object-held')).toBe('true');
    await scenes.settle(page, ID);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(twisted.hash); // two twists now
    await untangle.fill('60');
    await expect.poll(() => frame.getAttribute('data-flat')).toBe('false');
    expect(await frame.getAttribute('data-object-held')).toBe('true'); // never moves
    await untangle.fill('100');
    await expect.poll(() => frame.getAttribute('data-flat')).toBe('true');
    expect(await frame.getAttribute('data-object-held')).toBe('true');
    expect(await frame.getAttribute('data-sign')).toBe('+1');
    expect(await frameText(page, ID)).toMatch(/Untangled: the ribbon is flat/);
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-belt-trick-untangled');
    expect(app.errors).toEqual([]);
  });

  it('an arcball drag on the picture continues the path from where it was', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    const frame = page.locator(scenes.frameOf(ID));
    await typeInto(page, 'Turned in degrees', '360');
    const box = (await frame.locator('.scene-viewport').boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.45, { steps: 8 });
    await page.mouse.up();
    await frame.getByText('More controls', { exact: true }).click(); // the path's choice is there
    await expect
      .poll(() => frame.getByRole('combobox', { name: 'Path' }).inputValue())
      .toBe('drag');
    expect(await frame.getAttribute('data-sign')).toBe('neither');
    // The ribbon still starts from the 360° turn: its readout counts that turn, and then some.
    const turned = Number((await frameText(page, ID)).match(/turned so far ([\d.]+)°/)![1]);
    expect(turned).toBeGreaterThan(360);
    expect(app.errors).toEqual([]);
  });

  it('fits a phone', async () => {
    const app = await aloneAt360(ID, 'scenes-belt-trick-360');
    expect(app.errors).toEqual([]);
  });
});
