// The gimbal-lock scene in the real Chromium: it draws, it answers a drag and the arrow keys, its
// sliders and typed fields set the angles, and at pitch 90° it shows the lock. Beside the rig, its
// quaternion twin turns by an arcball drag and about the lost axis, and the rig follows by a jump.
// Screenshots for review.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { turnAngle } from '../../src/math/arcball';
import * as Q from '../../src/math/quaternion';
import { quatOfAngles } from '../../src/scenes/gimbal-lock/twin';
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

/** The four numbers (w, x, y, z) of a quaternion readout's text. */
function quatOfText(text: string): number[] {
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

/** The quaternion readout's four numbers (w, x, y, z). */
async function readQuat(page: Page): Promise<number[]> {
  return quatOfText(await page.locator(`${FRAME} .scene-readout`, { hasText: 'q =' }).innerText());
}

/** The angle (degrees) between the orientations of two readouts' quaternions (sign-blind). */
function degreesBetween(a: number[], b: number[]): number {
  const [qa, qb] = [a, b].map(([w, x, y, z]) => Q.normalize(Q.quat(w!, x!, y!, z!)));
  return (turnAngle(Q.multiply(qb!, Q.conjugate(qa!))) * 180) / Math.PI;
}

/** The yaw, pitch and roll of the angle line ("yaw 40.0°  pitch 90.0°  roll 15.0°"). */
function anglesOfText(text: string): { yaw: number; pitch: number; roll: number } {
  const num = (name: string) =>
    Number(text.match(new RegExp(`${name} (\\S+)°`))![1]!.replace('\u2212', '-'));
  return { yaw: num('yaw'), pitch: num('pitch'), roll: num('roll') };
}

/** The shortest change between two angles in degrees, across ±180°. */
const wrapped = (d: number) => Math.abs(d - 360 * Math.round(d / 360));

/** A point on the picture as a fraction of its width and height (the rig is left, the twin right). */
async function at(page: Page, fx: number, fy: number): Promise<{ x: number; y: number }> {
  const box = (await page.locator(`${FRAME} .scene-viewport`).boundingBox())!;
  return { x: box.x + box.width * fx, y: box.y + box.height * fy };
}
/** The rig's centre and the twin's, as fractions of the picture (see layout.ts). */
const RIG = [0.27, 0.5] as const;
const TWIN = [0.8, 0.46] as const;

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

  it('a drag on the rig turns yaw and pitch, redraws, and does not scroll the page', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock');
    const before = await scenes.canvasPixels(page, 'gimbal-lock');
    const p = await at(page, ...RIG);
    const scrollY = await page.evaluate(() => window.scrollY);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 40, p.y - 20, { steps: 4 });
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
    const p = await at(page, ...RIG);
    const cdp = await page.context().newCDPSession(page);
    const touch = (dx: number) => [{ x: p.x + dx, y: p.y, id: 1 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: touch(0) });
    for (const dx of [10, 20, 30, 40])
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: touch(dx) });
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

  it('names its two objects on the picture: the Euler rig on the left, the quaternion q on the right', async () => {
    const { page } = await scenes.openScene('gimbal-lock', ALONE);
    const box = (await page.locator(`${FRAME} .scene-viewport`).boundingBox())!;
    const label = async (text: string) => {
      const l = page.locator(`${FRAME} .picture-label`, { hasText: text });
      expect(await l.isVisible()).toBe(true);
      const b = (await l.boundingBox())!;
      // Whole inside the picture.
      expect(b.x).toBeGreaterThanOrEqual(box.x);
      expect(b.x + b.width).toBeLessThanOrEqual(box.x + box.width + 0.5);
      return b.x + b.width / 2 - box.x;
    };
    expect(await label('Euler rig (yaw, pitch, roll)')).toBeLessThan(box.width / 2);
    expect(await label('Quaternion q')).toBeGreaterThan(box.width / 2);
    // Away from the lock there is no lost axis to draw.
    expect(
      await page.locator(`${FRAME} .picture-label`, { hasText: 'lost axis' }).isVisible(),
    ).toBe(false);
  });

  it('at pitch 90° a drag on the twin turns q smoothly, and the rig shows q’s angles', async () => {
    const { page } = await scenes.openScene('gimbal-lock', ALONE);
    await typeAngle(page, 'Pitch', 90);
    await typeAngle(page, 'Yaw', 40);
    await expect.poll(() => page.getAttribute(FRAME, 'data-gimbal-lock')).toBe('true');
    // At the lock the twin shows the axis the rig has lost.
    await expect
      .poll(() => page.locator(`${FRAME} .picture-label`, { hasText: 'lost axis' }).isVisible())
      .toBe(true);
    const start = await readQuat(page);
    const p = await at(page, ...TWIN);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    let last = start;
    const steps: number[] = [];
    for (let i = 1; i <= 8; i++) {
      await page.mouse.move(p.x - 4 * i, p.y + 1 * i);
      const q = await readQuat(page);
      steps.push(degreesBetween(last, q));
      last = q;
    }
    await page.mouse.up();
    // q moved every step, and by a few degrees at most (no jump in q).
    for (const d of steps) {
      expect(d).toBeGreaterThan(0.1);
      expect(d).toBeLessThan(6);
    }
    expect(degreesBetween(start, last)).toBeGreaterThan(5);
    // The rig left the lock to follow q; its angles are q's (the same rotation).
    await expect.poll(() => page.getAttribute(FRAME, 'data-gimbal-lock')).toBe('false');
    const angles = anglesOfText(
      await page.locator(`${FRAME} .scene-readout`, { hasText: 'pitch' }).first().innerText(),
    );
    const rad = (d: number) => (d * Math.PI) / 180;
    const rig = quatOfAngles({
      yaw: rad(angles.yaw),
      pitch: rad(angles.pitch),
      roll: rad(angles.roll),
    });
    expect(degreesBetween([rig.w, rig.x, rig.y, rig.z], last)).toBeLessThan(0.2);
    expect(await slider(page, 'Pitch')).toBeCloseTo(angles.pitch, 0);
    expect(await page.locator(`${FRAME} .gimbal-follow`).innerText()).toMatch(
      /^q turned .* by the drag/,
    );
  });

  it('at pitch 90° the lost-axis turn moves q by a little each frame while yaw and roll jump', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock', ALONE);
    await typeAngle(page, 'Pitch', 90);
    await typeAngle(page, 'Yaw', 40);
    await expect.poll(() => slider(page, 'Yaw')).toBe(40);
    // Click, then read the readouts on every frame until the host has no frame pending.
    const samples = await page.evaluate(
      () =>
        new Promise<{ q: string; angles: string }[]>((resolve, reject) => {
          const frame = document.querySelector<HTMLElement>('#scene-gimbal-lock')!;
          const lines = () => [...frame.querySelectorAll<HTMLElement>('.scene-readout')];
          const read = () => ({
            q: lines().find((l) => l.textContent!.startsWith('q ='))!.textContent!,
            angles: lines().find((l) => l.textContent!.startsWith('yaw '))!.textContent!,
          });
          const out = [read()];
          [...frame.querySelectorAll('button')]
            .find((b) => b.textContent === 'Turn about the lost axis')!
            .click();
          const deadline = performance.now() + 30_000;
          const tick = () => {
            out.push(read());
            if (out.length > 3 && !window.__sceneStats!.pending) return resolve(out);
            if (performance.now() > deadline) return reject(new Error('the turn never ended'));
            requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        }),
    );
    const qSteps = samples
      .slice(1)
      .map((s, i) => degreesBetween(quatOfText(samples[i]!.q), quatOfText(s.q)));
    const yawSteps = samples
      .slice(1)
      .map((s, i) => wrapped(anglesOfText(s.angles).yaw - anglesOfText(samples[i]!.angles).yaw));
    const rollSteps = samples
      .slice(1)
      .map((s, i) => wrapped(anglesOfText(s.angles).roll - anglesOfText(samples[i]!.angles).roll));
    // q: a smooth 30° turn, a few degrees a frame at most (2 s at 10 frames a second or more).
    expect(Math.max(...qSteps)).toBeLessThan(5);
    expect(degreesBetween(quatOfText(samples[0]!.q), quatOfText(samples.at(-1)!.q))).toBeCloseTo(
      30,
      0,
    );
    // The rig: yaw and roll jump by 90° between two frames.
    expect(Math.max(...yawSteps)).toBeGreaterThan(80);
    expect(Math.max(...rollSteps)).toBeGreaterThan(80);
    const end = anglesOfText(samples.at(-1)!.angles);
    expect(end).toEqual({ yaw: 130, pitch: 60, roll: 105 });
    // The readouts say so, highlighted.
    const follow = page.locator(`${FRAME} .gimbal-follow`);
    expect(await follow.innerText()).toMatch(
      /^q turned 30\.0° about the lost axis, at most \d+\.\d° a step\. The rig could only follow by a jump: yaw jumped from 40\.0° to 130\.0°, roll from 15\.0° to 105\.0°, in one step where q turned \d\.\d+°\.$/,
    );
    expect(await follow.evaluate((e) => e.classList.contains('has-jump'))).toBe(true);
    expect(await page.getAttribute(FRAME, 'data-rig-jumped')).toBe('true');
    expect((await scenes.settle(page, 'gimbal-lock')) - frames).toBeGreaterThan(3);
    await scenes.saveScreenshot(page, FRAME, 'scenes-gimbal-lock-lost-axis');
    // Moving the rig again clears the line back to its hint.
    await typeAngle(page, 'Pitch', 50);
    await expect.poll(() => follow.innerText()).toMatch(/^Drag the aeroplane on the right/);
    expect(await page.getAttribute(FRAME, 'data-rig-jumped')).toBe('false');
  });

  it('with reduced motion the lost-axis turn jumps to its end at once', async () => {
    const { page, frames } = await scenes.openScene('gimbal-lock', ALONE, {
      reducedMotion: 'reduce',
    });
    await typeAngle(page, 'Pitch', 90);
    await typeAngle(page, 'Yaw', 40);
    await expect.poll(() => slider(page, 'Yaw')).toBe(40);
    const before = await scenes.settle(page, 'gimbal-lock');
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: 'Turn about the lost axis' })
      .click();
    await expect
      .poll(() => page.locator(`${FRAME} .gimbal-follow`).innerText())
      .toMatch(
        /^q turned 30\.0° about the lost axis, at most 30\.0° a step\..*yaw jumped from 40\.0° to 130\.0°/,
      );
    expect(await slider(page, 'Pitch')).toBe(60);
    expect((await scenes.settle(page, 'gimbal-lock')) - before).toBeLessThanOrEqual(2);
    expect(before).toBeGreaterThanOrEqual(frames);
  });

  it('a start from presenter mode (pitch 85°) turns the twin too: q is the rig’s', async () => {
    const { page } = await scenes.openScene('gimbal-lock', ALONE);
    await page.evaluate(() => {
      const frame = document.querySelector<HTMLElement>('#scene-gimbal-lock')!;
      frame.dataset.sceneStart = JSON.stringify([{ pitch: (85 * Math.PI) / 180 }]);
      frame.dispatchEvent(new Event('quaternions:scene-start'));
    });
    await expect.poll(() => slider(page, 'Pitch')).toBe(85);
    const rad = (d: number) => (d * Math.PI) / 180;
    const want = quatOfAngles({ yaw: rad(30), pitch: rad(85), roll: rad(15) });
    await expect
      .poll(async () => degreesBetween(await readQuat(page), [want.w, want.x, want.y, want.z]))
      .toBeLessThan(0.02);
  });

  it('renders alone in embed mode, on the same one-context host', async () => {
    await rendersAlone(
      await scenes.openInstrumented('?embed=gimbal-lock'),
      'gimbal-lock',
      'scenes-gimbal-lock-embed',
    );
  });
});
