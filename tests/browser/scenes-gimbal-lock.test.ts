// The gimbal-lock scene in the real Chromium: it draws, it answers a drag and the arrow keys, its
// sliders and typed fields set the angles, and at pitch 90° it shows the lock. Screenshots for review.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser, runAxe } from './harness';
import * as scenes from './scenes-support';
import { rendersAlone } from './scene-checks';

const FRAME = '#scene-gimbal-lock';
/**
 * The scene alone (embed mode), for what happens inside it: a fifth of the page's cost to load and
 * half of it per frame. Drags, keys, focus and the page's own text are tested on the whole page.
 */
const ALONE = '?embed=gimbal-lock';

/** The value of the named slider (Yaw, Pitch, Roll), in degrees. */
const slider = (page: Page, name: string): Promise<number> =>
  page
    .locator(`${FRAME} .scene-angle`, { hasText: name })
    .locator('input[type=range]')
    .inputValue()
    .then(Number);

/** Types degrees into the named field and presses Enter. */
async function typeAngle(page: Page, name: string, degrees: number): Promise<void> {
  const field = page.locator(scenes.SCENES).getByRole('textbox', { name: `${name} in degrees` });
  await field.fill(String(degrees));
  await field.press('Enter');
}

/** The quaternion readout's four numbers (w, x, y, z). */
async function readQuat(page: Page): Promise<number[]> {
  const text = await page.locator(`${FRAME} .scene-readout`, { hasText: 'q =' }).innerText();
  const inner = text.slice(text.lastIndexOf('(') + 1, text.lastIndexOf(')'));
  // "w 0.9490, x 0.1996, …": each component after its name.
  return inner.split(',').map((s) =>
    Number(
      s
        .trim()
        .replace(/^[wxyz] /, '')
        .replace('\u2212', '-'),
    ),
  );
}

describeInBrowser('scene gimbal-lock', { timeout: 180_000 }, () => {
  it('draws an aeroplane in its rig: many non-blank pixels read back from the canvas', async () => {
    const { app, page } = await scenes.openScene('gimbal-lock');
    const px = await scenes.canvasPixels(page, 'gimbal-lock');
    expect(px.width).toBeGreaterThan(200);
    // The rig covers a good part of the picture, but not all of it (the background is clear).
    expect(px.opaque / (px.width * px.height)).toBeGreaterThan(0.03);
    expect(px.opaque / (px.width * px.height)).toBeLessThan(0.8);
    await scenes.saveScreenshot(page, FRAME, 'scenes-gimbal-lock');
    expect(app.errors).toEqual([]);
    // Every control is labelled; axe finds nothing in the frame (WCAG 2.1 A and AA).
    expect(await runAxe(page, { include: FRAME })).toEqual([]);
  });

  it('a drag on the picture turns yaw and pitch, redraws, and does not scroll the page', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock');
    const before = await scenes.canvasPixels(page, 'gimbal-lock');
    const box = (await page.locator(`${FRAME} .scene-viewport`).boundingBox())!;
    const scrollY = await page.evaluate(() => window.scrollY);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 - 20, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => slider(page, 'Yaw')).toBe(50); // 30° + 40 px · 0.5°/px
    expect(await slider(page, 'Pitch')).toBe(30); // 20° + 20 px up · 0.5°/px
    await scenes.settle(page, 'gimbal-lock');
    expect((await scenes.sceneStats(page)).scenes['gimbal-lock']!.frames).toBeGreaterThan(frames);
    expect((await scenes.canvasPixels(page, 'gimbal-lock')).hash).not.toBe(before.hash);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
    const touchAction = await page.$eval(
      `${FRAME} .scene-viewport`,
      (e) => getComputedStyle(e).touchAction,
    );
    expect(touchAction).toBe('none');
    expect(await page.evaluate(() => getComputedStyle(document.body).touchAction)).toBe('auto');
  });

  it('a touch drag turns the scene too (pointer events from a touchscreen)', async () => {
    const { page } = await scenes.openScene('gimbal-lock', ALONE, { hasTouch: true });
    const box = (await page.locator(`${FRAME} .scene-viewport`).boundingBox())!;
    const cdp = await page.context().newCDPSession(page);
    const at = (dx: number) => [
      { x: box.x + box.width / 2 + dx, y: box.y + box.height / 2, id: 1 },
    ];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
    for (const dx of [10, 20, 30, 40])
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(dx) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await expect.poll(() => slider(page, 'Yaw')).toBe(50);
  });

  it('takes focus and answers the arrow keys (yaw, pitch; Shift for roll)', async () => {
    const { page } = await scenes.openScene('gimbal-lock');
    const viewport = page.locator(`${FRAME} .scene-viewport`);
    expect(await viewport.getAttribute('aria-label')).toMatch(/Aeroplane/);
    await viewport.focus();
    const frames = await scenes.settle(page, 'gimbal-lock');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowLeft');
    await expect.poll(() => slider(page, 'Yaw')).toBe(35);
    expect(await slider(page, 'Pitch')).toBe(25);
    expect(await slider(page, 'Roll')).toBe(10);
    await scenes.settle(page, 'gimbal-lock');
    expect((await scenes.sceneStats(page)).scenes['gimbal-lock']!.frames).toBeGreaterThan(frames);
  });

  it('at pitch 90° shows the lock: rings highlighted, the message, and yaw +10° = roll −10°', async () => {
    const { page } = await scenes.openScene('gimbal-lock', ALONE);
    await typeAngle(page, 'Pitch', 90);
    await expect.poll(() => page.getAttribute(FRAME, 'data-gimbal-lock')).toBe('true');
    const note = page.locator(`${FRAME} .scene-note`);
    expect(await note.getAttribute('aria-live')).toBe('polite');
    expect(await note.innerText()).toMatch(/yaw and roll now turn about the same axis/i);
    await scenes.settle(page, 'gimbal-lock');
    await scenes.saveScreenshot(page, FRAME, 'scenes-gimbal-lock-locked');
    // The highlight is visible: the lock colour (amber) now covers many pixels.
    const amber = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('#scene-gimbal-lock .scene-canvas')!;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if (d[i]! > 180 && d[i + 1]! > 130 && d[i + 2]! < 90) n++;
      return n;
    });
    expect(amber).toBeGreaterThan(500);
    // Either locked slider does the same thing to the aeroplane.
    await typeAngle(page, 'Yaw', 40);
    await expect.poll(() => slider(page, 'Yaw')).toBe(40);
    const viaYaw = await readQuat(page);
    await typeAngle(page, 'Yaw', 30);
    await typeAngle(page, 'Roll', 5);
    await expect.poll(() => slider(page, 'Roll')).toBe(5);
    const viaRoll = await readQuat(page);
    const sign = Math.sign(viaYaw[0]!) === Math.sign(viaRoll[0]!) ? 1 : -1;
    viaYaw.forEach((c, i) => expect(c).toBeCloseTo(sign * viaRoll[i]!, 3));
    // Moving off the lock clears it.
    await typeAngle(page, 'Pitch', 60);
    await expect.poll(() => page.getAttribute(FRAME, 'data-gimbal-lock')).toBe('false');
  });

  it('the button plays into the lock, then the scene goes idle', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock', ALONE);
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: 'Play into gimbal lock' })
      .click();
    await expect
      .poll(() => page.getAttribute(FRAME, 'data-gimbal-lock'), { timeout: 20_000 })
      .toBe('true');
    const after = await scenes.settle(page, 'gimbal-lock');
    expect(after - frames).toBeGreaterThan(3); // it animated, several frames
    expect(await slider(page, 'Pitch')).toBe(90);
  });

  it('with reduced motion the button jumps straight into the lock', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock', ALONE, {
      reducedMotion: 'reduce',
    });
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: 'Play into gimbal lock' })
      .click();
    await expect.poll(() => page.getAttribute(FRAME, 'data-gimbal-lock')).toBe('true');
    expect((await scenes.settle(page, 'gimbal-lock')) - frames).toBeLessThanOrEqual(2);
  });

  it('a typed value out of range or not a number gets a message, and the angle stays', async () => {
    const { page } = await scenes.openScene('gimbal-lock');
    const field = page.locator(scenes.SCENES).getByRole('textbox', { name: 'Pitch in degrees' });
    for (const bad of ['120', 'abc', '1e400']) {
      await field.fill(bad);
      await field.press('Enter');
      expect(await field.getAttribute('aria-invalid')).toBe('true');
      expect(
        await page
          .locator(`${FRAME} .scene-angle`, { hasText: 'Pitch' })
          .locator('.scene-field-error')
          .innerText(),
      ).toMatch(/./);
      expect(await slider(page, 'Pitch')).toBe(20);
    }
    expect(await page.locator('body').innerText()).not.toContain('NaN');
    // While it shows an error, the message follows the typing: never one about an older value.
    const message = page
      .locator(`${FRAME} .scene-angle`, { hasText: 'Pitch' })
      .locator('.scene-field-error');
    await field.fill('1,5');
    await field.press('Enter');
    expect(await message.innerText()).toContain('1,5');
    await field.fill('abc');
    expect(await message.innerText()).toContain('abc');
    await field.fill('30');
    expect(await message.innerText()).toBe('');
    expect(await field.getAttribute('aria-invalid')).toBeNull();
    expect(await slider(page, 'Pitch')).toBe(20); // applied only on Enter
    await field.press('Enter');
    expect(await slider(page, 'Pitch')).toBe(30);
  });

  it('renders alone in embed mode, on the same one-context host', async () => {
    await rendersAlone(
      await scenes.openInstrumented('?embed=gimbal-lock'),
      'gimbal-lock',
      'scenes-gimbal-lock-embed',
    );
  });
});
