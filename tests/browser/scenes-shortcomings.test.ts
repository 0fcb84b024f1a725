// The part-1 scenes (cardan-orders, keyframe-interpolation, great-circle) in the real Chromium: each
// draws non-blank pixels, answers a synthesized drag and a key, draws nothing while idle, renders
// alone in embed mode, shows no NaN, logs no errors. The keyframe scene's frame times are PRINTED
// (not asserted). Screenshots go to test-results/screenshots/ for review.
import { afterEach, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { START, START_VIEW } from '../../src/scenes/great-circle/logic';
import { projectToPicture } from '../../src/scenes/shared/orbit-camera';
import { describeInBrowser, type AppPage } from './harness';
import {
  canvasPixels,
  glContextCount,
  idleWindow,
  openInstrumented,
  saveScreenshot,
  sceneStats,
  settle,
  showScene,
} from './scenes-support';

vi.setConfig({ testTimeout: 150_000 }); // the shared 2-core machine is slow; nothing here is timed

const frameOf = (id: string) => `#scene-${id}`;

/** Drags across the middle of the scene's picture by (dx, dy) CSS pixels, from (fx, fy) of its size. */
async function drag(
  page: Page,
  id: string,
  dx: number,
  dy: number,
  fx = 0.5,
  fy = 0.5,
): Promise<void> {
  const box = (await page.locator(`${frameOf(id)} .scene-viewport`).boundingBox())!;
  const x = box.x + box.width * fx;
  const y = box.y + box.height * fy;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 5 });
  await page.mouse.up();
}

/** Text of the scene's frame (controls and readouts). */
const frameText = (page: Page, id: string) => page.locator(frameOf(id)).innerText();

/** Types into the textbox with this accessible name and presses Enter. */
async function typeInto(page: Page, name: string, value: string): Promise<void> {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(value);
  await field.press('Enter');
}

/** The common checks: pixels, idle, no NaN, no errors; returns the frame count after settling. */
async function drawsAndIdles(app: AppPage, id: string, shot: string): Promise<void> {
  const { page } = app;
  await showScene(page, id);
  const frames = await settle(page, id);
  const px = await canvasPixels(page, id);
  expect(px.width).toBeGreaterThan(200);
  expect(px.opaque / (px.width * px.height)).toBeGreaterThan(0.02);
  expect(px.opaque / (px.width * px.height)).toBeLessThan(0.9);
  const idle = await idleWindow(page, id, frames, 2000); // the checks below run inside the window
  await saveScreenshot(page, frameOf(id), shot);
  const text = await frameText(page, id);
  expect(text).not.toMatch(/NaN|undefined|Infinity/);
  await idle();
  expect(app.errors).toEqual([]);
}

/** Pressing keys on the focused picture redraws the scene; returns the frames drawn. */
async function keysRedraw(page: Page, id: string, keys: string[]): Promise<number> {
  await page.locator(`${frameOf(id)} .scene-viewport`).focus();
  const frames = await settle(page, id);
  const before = await canvasPixels(page, id);
  for (const k of keys) await page.keyboard.press(k);
  const after = await settle(page, id);
  expect((await canvasPixels(page, id)).hash).not.toBe(before.hash);
  return after - frames;
}

describeInBrowser('scene cardan-orders', () => {
  const ID = 'cardan-orders';
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });

  it('draws two ghosts that overlap for the slide preset, and idles at zero frames', async () => {
    app = await openInstrumented('');
    await drawsAndIdles(app, ID, 'scenes-cardan-orders');
    const { page } = app;
    expect(await page.getAttribute(frameOf(ID), 'data-overlap')).toBe('true');
    const text = await frameText(page, ID);
    expect(text).toMatch(/equal up to sign/);
    expect(text).toMatch(/q_A = \(0\.000, 0\.000, 0\.000, −1\.000\)/);
    expect(text).toMatch(/q_B = \(0\.000, 0\.000, 0\.000, 1\.000\)\s+q_B = −q_A: equal up to sign/);
  });

  it('typing a different roll for B separates the ghosts; switching orders of the same triple too', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    await typeInto(page, 'Roll B in degrees', '150');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-overlap')).toBe('false');
    expect(await frameText(page, ID)).toMatch(/a turn of 30\.0° takes A onto B/);
    await page.getByRole('button', { name: 'Same three angles, two orders' }).click();
    await expect.poll(() => frameText(page, ID)).toMatch(/A turns in order XYZ, B in order ZYX/);
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'scenes-cardan-orders-two-orders');
    await page.getByLabel('Order', { exact: true }).nth(1).selectOption('XYZ');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-relation')).toBe('equal');
    expect(app.errors).toEqual([]);
  });

  it('a drag turns the view (redraws, page does not scroll); the arrow keys do too', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const frames = await settle(page, ID);
    const before = await canvasPixels(page, ID);
    const scrollY = await page.evaluate(() => window.scrollY);
    await drag(page, ID, 60, 20);
    const after = await settle(page, ID);
    expect(after).toBeGreaterThan(frames);
    expect((await canvasPixels(page, ID)).hash).not.toBe(before.hash);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
    expect(await keysRedraw(page, ID, ['ArrowLeft', 'ArrowUp'])).toBeGreaterThan(0);
  });

  it('renders alone in embed mode', async () => {
    app = await openInstrumented(`?embed=${ID}`);
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await showScene(page, ID);
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).opaque).toBeGreaterThan(1000);
    expect(await glContextCount(page)).toBe(1);
    await saveScreenshot(page, 'body', 'scenes-cardan-orders-embed');
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('scene keyframe-interpolation', () => {
  const ID = 'keyframe-interpolation';
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });
  const tOf = async (page: Page) => Number(await page.getAttribute(frameOf(ID), 'data-t'));

  it('draws both aeroplanes with their traces, halfway through the lecture example, and idles', async () => {
    app = await openInstrumented('');
    await drawsAndIdles(app, ID, 'scenes-keyframe-interpolation');
    const text = await frameText(app.page, ID);
    expect(text).toMatch(
      /Euler \(left\): angles \(90\.0°, 90\.0°, 0\.0°\), q = \(0\.500, 0\.500, 0\.500, −0\.500\); 120\.0° from the start/,
    );
    expect(text).toMatch(
      /Slerp \(right\): q = \(0\.707, 0\.000, 0\.000, −0\.707\).*90\.0° from the start, speed 45\.0°\/s/,
    );
    expect(text).toMatch(/gimbal lock at t = 0\.50/);
  });

  it('a drag scrubs the shared timeline; arrows step it, Home/End jump; typed keyframes and presets change the paths', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const frames = await settle(page, ID);
    await drag(page, ID, -80, 0);
    await expect.poll(() => tOf(page)).toBeLessThan(0.45);
    expect(await settle(page, ID)).toBeGreaterThan(frames);
    await page.locator(`${frameOf(ID)} .scene-viewport`).focus();
    await page.keyboard.press('End');
    await expect.poll(() => tOf(page)).toBe(1);
    expect(await keysRedraw(page, ID, ['ArrowLeft', 'ArrowLeft'])).toBeGreaterThan(0);
    expect(await tOf(page)).toBeCloseTo(0.9, 6);
    await typeInto(page, 'Roll end in degrees', '90');
    await expect.poll(() => frameText(page, ID)).toMatch(/Pitch end|Roll end/);
    await page.getByRole('button', { name: /Through gimbal lock/ }).click();
    await expect.poll(() => frameText(page, ID)).toMatch(/Slerp turns 30\.0° in all/);
    await page.getByLabel('Plot', { exact: true }).selectOption('from-start');
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'scenes-keyframe-interpolation-lock');
    expect(await frameText(page, ID)).not.toMatch(/NaN|undefined/);
    expect(app.errors).toEqual([]);
  });

  it('plays (Space on the picture, or the button), pauses, and PRINTS the frame times while playing', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    await page.getByLabel('Speed', { exact: true }).selectOption('0.25'); // 16 s for the whole path
    await page.locator(`${frameOf(ID)} .scene-viewport`).focus();
    await page.keyboard.press('Home');
    const before = (await sceneStats(page)).scenes[ID]!.frames;
    await page.keyboard.press(' ');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-playing')).toBe('true');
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
    await page.getByRole('button', { name: 'Pause' }).click();
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-playing')).toBe('false');
    const paused = await settle(page, ID);
    expect(paused).toBeGreaterThan(before);
    const t = Number(await page.getAttribute(frameOf(ID), 'data-t'));
    expect(t).toBeGreaterThan(0);
    expect(t).toBeLessThan(1);
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode', async () => {
    app = await openInstrumented(`?embed=${ID}`);
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await showScene(page, ID);
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).opaque).toBeGreaterThan(1000);
    expect(await glContextCount(page)).toBe(1);
    await saveScreenshot(page, 'body', 'scenes-keyframe-interpolation-embed');
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('scene great-circle', () => {
  const ID = 'great-circle';
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });
  /** The "u = (…)   v = (…)" readout line. */
  const vectors = async (page: Page) =>
    (await frameText(page, ID)).match(/u = \([^)]*\)\s+v = \([^)]*\)/)?.[0] ?? '';

  it('draws the sphere, the vectors and the circle, and idles', async () => {
    app = await openInstrumented('');
    await drawsAndIdles(app, ID, 'scenes-great-circle');
    const text = await frameText(app.page, ID);
    expect(text).toMatch(/n = u×v\/\|u×v\| = \(/);
    expect(text).toMatch(/w = v×n = \(/);
    expect(text).toMatch(/What if we want to roll at the same time\?/);
  });

  it('dragging the v handle moves v; dragging elsewhere turns the view; arrows move v and Shift+arrows u', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    await settle(page, ID);
    const box = (await page.locator(`${frameOf(ID)} .scene-viewport`).boundingBox())!;
    // Where v's handle is, from the scene's own projection (pure module, same numbers as the page).
    const at = projectToPicture(START_VIEW, START.v, box.width, box.height);
    const start = await vectors(page);
    await drag(page, ID, 30, 25, at.x / box.width, at.y / box.height);
    await expect.poll(() => vectors(page)).not.toBe(start);
    expect((await vectors(page)).startsWith(start.slice(0, start.indexOf('v =')).trim())).toBe(
      true,
    ); // u did not move
    const moved = await vectors(page);
    const pixels = await canvasPixels(page, ID);
    await drag(page, ID, 50, 0, 0.05, 0.9); // a corner: no handle there
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).hash).not.toBe(pixels.hash);
    expect(await vectors(page)).toBe(moved);
    expect(await keysRedraw(page, ID, ['ArrowRight'])).toBeGreaterThan(0);
    const afterV = await vectors(page);
    expect(afterV).not.toBe(moved);
    await page.keyboard.press('Shift+ArrowUp');
    await expect.poll(() => vectors(page)).not.toBe(afterV);
    expect(app.errors).toEqual([]);
  });

  it('the roll slider: u still lands on v, and the message says why two vectors are not enough', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    // Halfway along (the start), without roll: the readout says the turn so far, half of the whole.
    const [, sofar, whole] =
      /now, at 50%: q_t = \(.+\), turned (\d+\.\d)° of (\d+\.\d)°/.exec(
        await frameText(page, ID),
      ) ?? [];
    expect(Number(sofar)).toBeCloseTo(Number(whole) / 2, 0);
    await typeInto(page, 'Roll about v in degrees', '90');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-roll')).toBe('90.0');
    const text = await frameText(page, ID);
    expect(text).toMatch(/roll about v is free: many rotations take u to v/);
    expect(text).toMatch(/\|q u q⁻¹ − v\| = 0\.000000: at 100%, u lands on v/);
    await page.getByRole('button', { name: 'Turn u onto v' }).click();
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'scenes-great-circle-roll');
    await page.getByRole('button', { name: 'Make v = −u' }).click();
    await expect.poll(() => frameText(page, ID)).toMatch(/v = −u: u × v = 0/);
    expect(await frameText(page, ID)).not.toMatch(/NaN|undefined|Infinity/);
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode', async () => {
    app = await openInstrumented(`?embed=${ID}`);
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await showScene(page, ID);
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).opaque).toBeGreaterThan(1000);
    expect(await glContextCount(page)).toBe(1);
    await saveScreenshot(page, 'body', 'scenes-great-circle-embed');
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('part-1 scene layout', () => {
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });

  /** Readouts that scroll sideways, and elements that stick out past the frame's right edge. */
  const overflows = (page: Page, id: string) =>
    page.evaluate((sel) => {
      const frame = document.querySelector(sel)!;
      const right = frame.getBoundingClientRect().right;
      const clipped = [...frame.querySelectorAll<HTMLElement>('.scene-readout')]
        .filter((e) => e.scrollWidth > e.clientWidth + 1)
        .map((e) => e.textContent!.slice(0, 40));
      const past = [...frame.querySelectorAll('*')]
        .filter((e) => e.getBoundingClientRect().right > right + 0.5)
        .map((e) => `${e.tagName}.${e.className}`);
      return { clipped, past };
    }, frameOf(id));

  for (const width of [1280, 375]) {
    it(`at ${width} px no readout is cut off and nothing pokes past the frame`, async () => {
      app = await openInstrumented('', { viewport: { width, height: 800 } });
      for (const id of ['cardan-orders', 'great-circle', 'keyframe-interpolation']) {
        await showScene(app.page, id);
        await settle(app.page, id);
        expect(await overflows(app.page, id), id).toEqual({ clipped: [], past: [] });
        await saveScreenshot(app.page, frameOf(id), `layout-${id}-${width}`);
      }
      if (width === 375) {
        const [a, b] = await app.page
          .locator(`${frameOf('keyframe-interpolation')} .scene-caption`)
          .evaluateAll((els) => els.map((e) => e.getBoundingClientRect().toJSON() as DOMRect));
        const apart =
          a!.right <= b!.left || b!.right <= a!.left || a!.bottom <= b!.top || b!.bottom <= a!.top;
        expect(apart).toBe(true);
      }
    });
  }
});
