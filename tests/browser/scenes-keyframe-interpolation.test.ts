// The keyframe-interpolation scene in the real Chromium: Euler and slerp aeroplanes with their traces,
// a drag and the keys scrub the shared timeline, typed keyframes and presets change the paths, it
// plays and pauses (frame times PRINTED, not asserted), idles, and renders alone in embed mode.
import { expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser } from './harness';
import * as scenes from './scenes-support';
import * as check from './scene-checks';

vi.setConfig({ testTimeout: 150_000 }); // the shared 2-core machine is slow; nothing here is timed

describeInBrowser('scene keyframe-interpolation', () => {
  const ID = 'keyframe-interpolation';
  const tOf = async (page: Page) => Number(await page.getAttribute(scenes.frameOf(ID), 'data-t'));
  /** Opens the fold with the presets, the plot and the keyframes, as a reader would. */
  const openMore = (page: Page) =>
    page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();

  it('draws both aeroplanes with their traces, halfway through the lecture example, and idles', async () => {
    const app = await scenes.openInstrumented('');
    await check.drawsAndIdles(app, ID, 'scenes-keyframe-interpolation');
    await openMore(app.page);
    const text = await check.frameText(app.page, ID);
    expect(text).toMatch(
      /Euler \(left\): angles \(90\.0°, 90\.0°, 0\.0°\), q = \(w 0\.500, x 0\.500, y 0\.500, z −0\.500\); 120\.0° from the start/,
    );
    expect(text).toMatch(
      /Slerp \(right\): q = \(w 0\.707, x 0\.000, y 0\.000, z −0\.707\).*90\.0° from the start, speed 45\.0°\/s/,
    );
    expect(text).toMatch(/gimbal lock at t = 0\.50/);
  });

  it('a drag scrubs the shared timeline; arrows step it, Home/End jump; typed keyframes and presets change the paths', async () => {
    const { app, page, frames } = await scenes.openScene(ID);
    await check.drag(page, ID, -80, 0);
    await expect.poll(() => tOf(page)).toBeLessThan(0.45);
    expect(await scenes.settle(page, ID)).toBeGreaterThan(frames);
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    await page.keyboard.press('End');
    await expect.poll(() => tOf(page)).toBe(1);
    expect(await check.keysRedraw(page, ID, ['ArrowLeft', 'ArrowLeft'])).toBeGreaterThan(0);
    expect(await tOf(page)).toBeCloseTo(0.9, 6);
    await openMore(page);
    await check.typeInto(page, 'Roll end in degrees', '90');
    await expect.poll(() => check.frameText(page, ID)).toMatch(/Pitch end|Roll end/);
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: /Through gimbal lock/ })
      .click();
    await expect.poll(() => check.frameText(page, ID)).toMatch(/Slerp turns 30\.0° in all/);
    await page
      .locator(scenes.SCENES)
      .getByLabel('Plot', { exact: true })
      .selectOption('from-start');
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-keyframe-interpolation-lock');
    expect(await check.frameText(page, ID)).not.toMatch(/NaN|undefined/);
    expect(app.errors).toEqual([]);
  });

  it('across ±180°, slerp’s (180°, 0°, 180°) for a plain 180° yaw says, in the same readout, that it is one pose under two Euler triples', async () => {
    const { app, page } = await scenes.openScene(ID, `?embed=${ID}`);
    await openMore(page);
    await page
      .locator(scenes.SCENES)
      .getByRole('button', { name: /Across ±180°/ })
      .click();
    await expect.poll(() => check.frameText(page, ID)).toMatch(/Slerp turns 2\.0° in all/);
    const slerpLine = async () =>
      (await check.frameText(page, ID)).split('\n').find((l) => l.startsWith('Slerp (right)'))!;
    // Halfway: the readout's triple and, right after it, why it is not another pose.
    expect(await tOf(page)).toBe(0.5);
    expect(await slerpLine()).toMatch(
      /^Slerp \(right\): q = \(w 0\.000, x 0\.000, y 1\.000, z 0\.000\), as angles \(180\.0°, 0\.0°, 180\.0°\), which is \(0\.0°, 180\.0°, 0\.0°\) by another name: the same orientation has different Euler triples \(many names for one pose: Cardan angles are not unique\); /,
    );
    // At the end keyframe, yaw −179°: the same note beside slerp's end.
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    await page.keyboard.press('End');
    await expect.poll(() => tOf(page)).toBe(1);
    expect(await slerpLine()).toContain(
      '(0.0°, −179.0°, 0.0°) by another name: the same orientation has different Euler triples',
    );
    expect(await check.frameText(page, ID)).not.toMatch(/NaN|Infinity|undefined/);
    expect(app.errors).toEqual([]);
  });

  it('plays (Space on the picture, or the button), pauses, and PRINTS the frame times while playing', async () => {
    const { app, page } = await scenes.openScene(ID);
    await page.locator(scenes.SCENES).getByLabel('Speed', { exact: true }).selectOption('0.25'); // 16 s for the whole path
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    await page.keyboard.press('Home');
    const before = (await scenes.sceneStats(page)).scenes[ID]!.frames;
    await page.keyboard.press(' ');
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-playing')).toBe('true');
    // rAF timestamps over 3 s of play, and the host's frame count over the same time.
    const sample = await page.evaluate(
      (id) =>
        new Promise<{ deltas: number[]; frames: number; ms: number }>((resolve) => {
          const stamps: number[] = [];
          const f0 = window.__sceneStats!.scenes[id]!.frames;
          const t0 = performance.now();
          const step = (ts: number) => {
            stamps.push(ts);
            if (ts - stamps[0]! < 3000) requestAnimationFrame(step);
            else
              resolve({
                deltas: stamps.slice(1).map((s, i) => s - stamps[i]!),
                frames: window.__sceneStats!.scenes[id]!.frames - f0,
                ms: performance.now() - t0,
              });
          };
          requestAnimationFrame(step);
        }),
      ID,
    );
    const sorted = [...sample.deltas].sort((a, b) => a - b);
    const pick = (q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
    console.log(
      `[keyframe-interpolation playing, headless Chromium/SwiftShader] frame time median ${pick(0.5).toFixed(1)} ms, ` +
        `p95 ${pick(0.95).toFixed(1)} ms over ${sorted.length} frames; scene drew ${sample.frames} frames in ${sample.ms.toFixed(0)} ms`,
    );
    expect(sample.frames).toBeGreaterThan(3);
    await page.locator(scenes.SCENES).getByRole('button', { name: 'Pause' }).click();
    await expect.poll(() => page.getAttribute(scenes.frameOf(ID), 'data-playing')).toBe('false');
    const paused = await scenes.settle(page, ID);
    expect(paused).toBeGreaterThan(before);
    const t = Number(await page.getAttribute(scenes.frameOf(ID), 'data-t'));
    expect(t).toBeGreaterThan(0);
    expect(t).toBeLessThan(1);
    expect(app.errors).toEqual([]);
  });

  it('on a 390 × 844 phone the captions keep off the drawn spheres, and "t = 0.50" keeps to one line', async () => {
    const app = await scenes.openInstrumented('', { viewport: { width: 390, height: 844 } });
    const { page } = app;
    await scenes.showScene(page, ID);
    await scenes.settle(page, ID);
    // Drawn pixels (alpha > 0: the spheres, aeroplanes and traces; the stage is clear) under each caption.
    const under = await page.evaluate((frame) => {
      const canvas = document.querySelector<HTMLCanvasElement>(`${frame} .scene-canvas`)!;
      const box = canvas.getBoundingClientRect();
      const sx = canvas.width / box.width;
      const sy = canvas.height / box.height;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      return [...document.querySelectorAll(`${frame} .scene-caption`)].map((c) => {
        const r = c.getBoundingClientRect();
        let drawn = 0;
        for (let y = Math.floor((r.top - box.top) * sy); y < (r.bottom - box.top) * sy; y++)
          for (let x = Math.floor((r.left - box.left) * sx); x < (r.right - box.left) * sx; x++)
            if (data[(y * canvas.width + x) * 4 + 3]! > 0) drawn++;
        return `${c.textContent}: ${drawn}`;
      });
    }, scenes.frameOf(ID));
    expect(under).toEqual(['Euler angles, lerpedEuler lerp: 0', 'Quaternion slerpSlerp: 0']);
    const output = page.locator(`${scenes.frameOf(ID)} .scene-timeline output`);
    expect(await output.innerText()).toBe('t = 0.50');
    const ems = await output.evaluate(
      (e) => e.getBoundingClientRect().height / parseFloat(getComputedStyle(e).fontSize),
    );
    expect(ems).toBeLessThan(1.9); // one line (two would be 2.4 em and more)
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-keyframe-interpolation-390');
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode', async () => {
    await check.rendersAlone(
      await scenes.openInstrumented(`?embed=${ID}`),
      ID,
      'scenes-keyframe-interpolation-embed',
    );
  });
});
