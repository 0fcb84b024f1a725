// The interpolation and why-quaternions scenes in the real Chromium: the number of ghost copies
// equals n (data attribute and readout), keys and drags respond, nothing is drawn while idle, each
// renders alone in embed mode (also at 360 px), no NaN on screen, no console errors, axe clean.
// The "Time it" run is checked for units, not for speed. Screenshots go to test-results/screenshots/.
import { afterEach, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser, runAxe, type AppPage } from './harness';
import {
  canvasPixels,
  openInstrumented,
  saveScreenshot,
  idleWindow,
  settle,
  showScene,
  smallestPlotText,
} from './scenes-support';

const frameOf = (id: string) => `#scene-${id}`;
const BAD_TEXT = /NaN|undefined|Infinity/;
/** Plot text is 12 px; the viewBox follows the plot's width in whole pixels, so it may draw a hair smaller. */
const PLOT_TEXT_PX = 11.9;
const text = (page: Page, id: string) => page.locator(frameOf(id)).innerText();

/** Starts a 1.5 s window, once the scene settled, with no frame and no host tick (see idleWindow). */
const idles = async (page: Page, id: string) => idleWindow(page, id, await settle(page, id), 1500);

const noOverflow = (page: Page) =>
  page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);

describeInBrowser('scene interpolation', () => {
  const ID = 'interpolation';
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });

  it('shows n ghost copies for the slider’s n, draws, and idles at zero frames', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const idle = await idles(page, ID); // the checks until the first input run inside the window
    const px = await canvasPixels(page, ID);
    expect(px.opaque / (px.width * px.height)).toBeGreaterThan(0.02);
    expect(await page.getAttribute(frameOf(ID), 'data-ghosts')).toBe('6');
    expect(await text(page, ID)).toMatch(/each of the 6 steps turns by 2θ\/n = 20\.0°/);
    await saveScreenshot(page, frameOf(ID), 'part3b-interpolation');
    await page.screenshot({ path: 'test-results/screenshots/part3b-interpolation-page.png' });
    await idle();
    for (const n of [1, 11, 24]) {
      await page.locator(frameOf(ID)).getByLabel('Steps n').fill(String(n));
      await expect.poll(() => page.getAttribute(frameOf(ID), 'data-ghosts')).toBe(String(n));
      expect(await text(page, ID)).toContain(`each of the ${n} steps turns`);
      expect(
        await page
          .locator(`${frameOf(ID)} output`)
          .first()
          .innerText(),
      ).toBe(`n = ${n}`);
    }
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'part3b-interpolation-n24');
    expect(await text(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('keys change n and turn the keyframe; a drag turns it too; the page does not scroll', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const viewport = page.locator(`${frameOf(ID)} .scene-viewport`);
    await viewport.focus();
    const frames = await settle(page, ID);
    const before = await canvasPixels(page, ID);
    await page.keyboard.press('+');
    await page.keyboard.press('+');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-ghosts')).toBe('8');
    const readout = await text(page, ID);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => text(page, ID)).not.toBe(readout);
    expect(await settle(page, ID)).toBeGreaterThan(frames);
    expect((await canvasPixels(page, ID)).hash).not.toBe(before.hash);
    const scrollY = await page.evaluate(() => window.scrollY);
    const box = (await viewport.boundingBox())!;
    const after = await text(page, ID);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => text(page, ID)).not.toBe(after);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
    expect(app.errors).toEqual([]);
  });

  it('each method and the long way round show, with det and orthogonality live, never NaN', async () => {
    app = await openInstrumented(`?embed=${ID}`);
    const { page } = app;
    await showScene(page, ID);
    const frame = page.locator(frameOf(ID));
    await frame.getByLabel('Method').selectOption('matrix');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-method')).toBe('matrix');
    const det = Number(await page.getAttribute(frameOf(ID), 'data-determinant'));
    expect(det).toBeLessThan(0.95); // the preset at t = 0.5 shrinks
    expect(await text(page, ID)).toMatch(/det M = 0\.\d{3}/);
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'part3b-interpolation-matrix');
    for (const m of ['nlerp', 'euler']) {
      await frame.getByLabel('Method').selectOption(m);
      await settle(page, ID);
      await saveScreenshot(page, frameOf(ID), `part3b-interpolation-${m}`);
      expect(await text(page, ID)).not.toMatch(BAD_TEXT);
    }
    await frame.getByLabel('Method').selectOption('slerp');
    const shortTurn = Number(await page.getAttribute(frameOf(ID), 'data-step-rotation'));
    await frame.getByLabel('Way round').selectOption('long');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-arc')).toBe('long');
    const longTurn = Number(await page.getAttribute(frameOf(ID), 'data-step-rotation'));
    expect((shortTurn + longTurn) * 6).toBeCloseTo(2 * Math.PI, 6); // 120° + 240° in six steps
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'part3b-interpolation-long');
    // A preset names a short turn: it sets the way round back to short (120°, not 240°).
    await frame.getByRole('button', { name: '120° turn' }).click();
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-arc')).toBe('short');
    expect(await text(page, ID)).toMatch(/turns by 2θ = 120\.0°/);
    expect(await smallestPlotText(page, ID)).toBeGreaterThanOrEqual(PLOT_TEXT_PX); // the speed plot's text
    expect(await text(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('renders alone in embed mode at 360 px without sideways scrolling; axe finds nothing', async () => {
    app = await openInstrumented(`?embed=${ID}`, { viewport: { width: 360, height: 800 } });
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await showScene(page, ID);
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).opaque).toBeGreaterThan(1000);
    expect(await noOverflow(page)).toBeLessThanOrEqual(0);
    await saveScreenshot(page, 'body', 'part3b-interpolation-embed-360');
    expect(await runAxe(page, { include: frameOf(ID) })).toEqual([]);
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('scene why-quaternions', () => {
  const ID = 'why-quaternions';
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });

  it('shows the counts, drift readouts and idles at zero frames', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const idle = await idles(page, ID); // the checks until the first input run inside the window
    const row = (op: string) =>
      page.locator(`${frameOf(ID)} tr[data-op="${op}"] td`).allInnerTexts();
    expect((await row('compose-quat')).slice(0, 2)).toEqual(['16', '12']);
    expect((await row('compose-matrix')).slice(0, 2)).toEqual(['27', '18']);
    expect((await row('rotate-matrix')).slice(0, 2)).toEqual(['9', '6']);
    expect((await row('rotate-quat-fast')).slice(0, 2)).toEqual(['18', '12']);
    const q32 = Math.abs(Number(await page.getAttribute(frameOf(ID), 'data-quat-error')));
    expect(q32).toBeGreaterThan(1e-6);
    await idle();
    await page.locator(frameOf(ID)).getByLabel('Precision').selectOption('float64');
    await expect
      .poll(async () => Math.abs(Number(await page.getAttribute(frameOf(ID), 'data-quat-error'))))
      .toBeLessThan(1e-10);
    await page
      .locator(frameOf(ID))
      .getByLabel(/Repair after every step/)
      .check();
    await expect
      .poll(async () => Number(await page.getAttribute(frameOf(ID), 'data-matrix-error')))
      .toBeLessThan(1e-14);
    await saveScreenshot(page, frameOf(ID), 'part3b-why-quaternions');
    expect(await text(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('arrow keys move the plot’s cursor; “Time it” reports times with units and the page stays responsive', async () => {
    app = await openInstrumented(`?embed=${ID}`);
    const { page } = app;
    await showScene(page, ID);
    await page.locator(`${frameOf(ID)} .scene-viewport`).focus();
    const readout = await text(page, ID);
    await page.keyboard.press('Home');
    await expect.poll(() => text(page, ID)).toMatch(/After 0 steps/);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => text(page, ID)).toMatch(/After 50 steps/);
    expect(await text(page, ID)).not.toBe(readout);
    await page.getByRole('button', { name: 'Time it' }).click();
    expect(await page.getAttribute(frameOf(ID), 'data-timing')).toBe('running');
    // the page answers while timing runs: an evaluate round trip comes back quickly
    const t0 = Date.now();
    await page.evaluate(() => 1);
    expect(Date.now() - t0).toBeLessThan(1000);
    await expect
      .poll(() => page.getAttribute(frameOf(ID), 'data-timing'), { timeout: 30_000 })
      .toBe('done');
    const cells = await page
      .locator(`${frameOf(ID)} tr[data-op="compose-quat"] td`)
      .allInnerTexts();
    expect(cells[2]).toMatch(/^\d+(\.\d+)? (ns|µs)$/);
    // the cost table fits its column: no cell cut off
    expect(
      await page
        .locator(`${frameOf(ID)} .wq-table-scroll`)
        .evaluate((e) => e.scrollWidth - e.clientWidth),
    ).toBeLessThanOrEqual(0);
    expect(await text(page, ID)).toMatch(
      /Composing: (here (quaternions|matrices) took \d+\.\d× as long as (matrices|quaternions)|quaternions and matrices took about the same time)/,
    );
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'part3b-why-quaternions-timed');
    expect(await text(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  }, 60_000);

  it('renders alone in embed mode at 360 px without sideways scrolling; axe finds nothing', async () => {
    app = await openInstrumented(`?embed=${ID}`, { viewport: { width: 360, height: 800 } });
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await showScene(page, ID);
    expect(await noOverflow(page)).toBeLessThanOrEqual(0);
    await saveScreenshot(page, 'body', 'part3b-why-quaternions-embed-360');
    expect(await runAxe(page, { include: frameOf(ID) })).toEqual([]);
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('plot text', () => {
  let app: AppPage | undefined;
  afterEach(async () => {
    await app?.close();
    app = undefined;
  });

  it('the keyframe, interpolation, drift and matrix-error plots draw their text at 12 px or more, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      app = await openInstrumented('', { viewport: { width, height: 900 } });
      for (const id of [
        'keyframe-interpolation',
        'interpolation',
        'why-quaternions',
        'quaternion-matrix',
      ]) {
        await showScene(app.page, id);
        expect(await smallestPlotText(app.page, id), `${id} at ${width} px`).toBeGreaterThanOrEqual(
          PLOT_TEXT_PX,
        );
      }
      expect(app.errors).toEqual([]);
      await app.close();
      app = undefined;
    }
  });
});
