// The why-quaternions scene in the real Chromium: the operation counts, the drift readouts, nothing
// drawn while idle, the plot's cursor on the arrow keys, and "Time it" (checked for units, not for
// speed); it renders alone in embed mode at 360 px; no NaN on screen, no console errors, axe clean.
import { expect, it } from 'vitest';
import { describeInBrowser, runAxe } from './harness';
import * as scenes from './scenes-support';
import { BAD_TEXT, frameText, sideScroll } from './scene-checks';

describeInBrowser('scene why-quaternions', () => {
  const ID = 'why-quaternions';

  it('shows the counts, drift readouts and idles at zero frames', async () => {
    const { app, page, frames } = await scenes.openScene(ID);
    const idle = await scenes.idleWindow(page, ID, frames, 1500); // the checks until the first input run inside the window
    const row = (op: string) =>
      page.locator(`${scenes.frameOf(ID)} tr[data-op="${op}"] td`).allTextContents();
    // The counts' table waits folded under "More controls": its numbers are there to be read.
    expect((await row('compose-quat')).slice(0, 2)).toEqual(['16', '12']);
    expect((await row('compose-matrix')).slice(0, 2)).toEqual(['27', '18']);
    expect((await row('rotate-matrix')).slice(0, 2)).toEqual(['9', '6']);
    expect((await row('rotate-quat-fast')).slice(0, 2)).toEqual(['18', '12']);
    const q32 = Math.abs(Number(await page.getAttribute(scenes.frameOf(ID), 'data-quat-error')));
    expect(q32).toBeGreaterThan(1e-6);
    await idle();
    await page.locator(scenes.frameOf(ID)).getByLabel('Precision').selectOption('float64');
    await expect
      .poll(async () =>
        Math.abs(Number(await page.getAttribute(scenes.frameOf(ID), 'data-quat-error'))),
      )
      .toBeLessThan(1e-10);
    await page
      .locator(scenes.frameOf(ID))
      .getByLabel(/Repair after every step/)
      .check();
    await expect
      .poll(async () => Number(await page.getAttribute(scenes.frameOf(ID), 'data-matrix-error')))
      .toBeLessThan(1e-14);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-why-quaternions');
    expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  });

  it('arrow keys move the plot’s cursor; “Time it” reports times with units and the page stays responsive', async () => {
    const { app, page } = await scenes.openScene(ID, `?embed=${ID}`);
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    const readout = await frameText(page, ID);
    await page.keyboard.press('Home');
    await expect.poll(() => frameText(page, ID)).toMatch(/After 0 steps/);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => frameText(page, ID)).toMatch(/After 50 steps/);
    expect(await frameText(page, ID)).not.toBe(readout);
    // The cost table and "Time it" are under "More controls": opened as a reader does.
    await page.locator(scenes.frameOf(ID)).getByText('More controls', { exact: true }).click();
    // Before timing, a time cell says what to do, not a placeholder dash.
    expect(
      (
        await page.locator(`${scenes.frameOf(ID)} tr[data-op="compose-quat"] td`).allInnerTexts()
      )[2],
    ).toBe('press “Time it”');
    await page.locator(scenes.SCENES).getByRole('button', { name: 'Time it' }).click();
    expect(await page.getAttribute(scenes.frameOf(ID), 'data-timing')).toBe('running');
    // the page answers while timing runs: an evaluate round trip comes back quickly
    const t0 = Date.now();
    await page.evaluate(() => 1);
    expect(Date.now() - t0).toBeLessThan(1000);
    await expect
      .poll(() => page.getAttribute(scenes.frameOf(ID), 'data-timing'), { timeout: 30_000 })
      .toBe('done');
    const cells = await page
      .locator(`${scenes.frameOf(ID)} tr[data-op="compose-quat"] td`)
      .allInnerTexts();
    expect(cells[2]).toMatch(/^\d+(\.\d+)? (ns|µs)$/);
    // the cost table fits its column: no cell cut off
    expect(
      await page
        .locator(`${scenes.frameOf(ID)} .wq-table-scroll`)
        .evaluate((e) => e.scrollWidth - e.clientWidth),
    ).toBeLessThanOrEqual(0);
    expect(await frameText(page, ID)).toMatch(
      /Composing: (here (quaternions|matrices) took \d+\.\d× as long as (matrices|quaternions)|quaternions and matrices took about the same time)/,
    );
    await scenes.settle(page, ID);
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'part3b-why-quaternions-timed');
    expect(await frameText(page, ID)).not.toMatch(BAD_TEXT);
    expect(app.errors).toEqual([]);
  }, 60_000);

  it('renders alone in embed mode at 360 px without sideways scrolling; axe finds nothing', async () => {
    const app = await scenes.openInstrumented(`?embed=${ID}`, {
      viewport: { width: 360, height: 800 },
    });
    const { page } = app;
    expect(await page.locator('figure.scene-frame').count()).toBe(1);
    await scenes.showScene(page, ID);
    expect(await sideScroll(page)).toBeLessThanOrEqual(0);
    await scenes.saveScreenshot(page, 'body', 'part3b-why-quaternions-embed-360');
    expect(await runAxe(page, { include: scenes.frameOf(ID) })).toEqual([]);
    expect(app.errors).toEqual([]);
  });
});
