// The part-3 scenes action, q-and-minus-q and quaternion-matrix in the real Chromium: the action's
// readout turn is 2θ for the slider's θ; stepping a proof panel highlights the picture; −q leaves the
// pixels identical and slerp q → −q turns 360°; the matrix readouts equal src/math's matrices; each
// renders alone in embed mode (also at 360 px), draws no frame while idle, shows no NaN, logs no errors.
import { readFile } from 'node:fs/promises';
import { afterEach, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import * as M4 from '../../src/math/mat4';
import * as Q from '../../src/math/quaternion';
import { fromRotationMatrix, leftMatrix, rightInverseMatrix } from '../../src/math/rotation-matrix';
import { describeInBrowser, runAxe, type AppPage } from './harness';
import {
  canvasPixels,
  glContextCount,
  openInstrumented,
  overlappingPairs,
  saveScreenshot,
  idleWindow,
  settle,
  showScene,
} from './scenes-support';

const frameOf = (id: string) => `#scene-${id}`;
let app: AppPage | undefined;
afterEach(async () => {
  await app?.close();
  app = undefined;
});

/** Embed mode: one frame, mounted, drawn, idle at zero frames for 2 s, no NaN, no errors. */
async function embedAlone(id: string, width = 1280): Promise<Page> {
  app = await openInstrumented(`?embed=${id}`, { viewport: { width, height: 900 } });
  const { page } = app;
  expect(await page.locator('figure.scene-frame').count()).toBe(1);
  await showScene(page, id);
  const frames = await settle(page, id);
  expect((await canvasPixels(page, id)).opaque).toBeGreaterThan(1000);
  expect(await glContextCount(page)).toBe(1);
  const idle = await idleWindow(page, id, frames, 2000); // the checks below run inside the window
  expect(await page.locator(frameOf(id)).innerText()).not.toMatch(/NaN|undefined|Infinity/);
  expect(await runAxe(page, { include: frameOf(id) })).toEqual([]);
  await idle();
  return page;
}

/** Elements inside the frame whose right edge passes the frame's right edge (more than 0.5 px). */
async function overflowingRight(page: Page, id: string): Promise<string[]> {
  return page.evaluate((sel) => {
    const frame = document.querySelector<HTMLElement>(sel)!;
    const right = frame.getBoundingClientRect().right;
    return Array.from(frame.querySelectorAll<HTMLElement>('*'))
      .filter((e) => e.getClientRects().length > 0 && e.getBoundingClientRect().right > right + 0.5)
      .map(
        (e) =>
          `${e.tagName.toLowerCase()}.${e.className} right=${e.getBoundingClientRect().right.toFixed(0)} > ${right.toFixed(0)}`,
      );
  }, frameOf(id));
}

/** Types into the textbox with this accessible name and presses Enter. */
async function typeInto(page: Page, name: string, value: string): Promise<void> {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(value);
  await field.press('Enter');
}

describeInBrowser('scene action', () => {
  const ID = 'action';
  it('reads out a turn of 2θ for the slider’s θ, at several values', async () => {
    const page = await embedAlone(ID);
    await saveScreenshot(page, frameOf(ID), 'scenes-action');
    for (const theta of [10, 45, 90, 135, 170]) {
      await typeInto(page, 'θ (half the turn) in degrees', String(theta));
      await settle(page, ID);
      const turn = Number(await page.getAttribute(frameOf(ID), 'data-turn-deg'));
      expect(turn).toBeCloseTo(2 * theta, 6);
      const text = await page.locator(`${frameOf(ID)} .action-turn`).innerText();
      expect(text).toContain(`θ = ${theta.toFixed(1)}°`);
      expect(text).toContain(`2θ = ${(2 * theta).toFixed(1)}°`);
      expect(await page.locator(`${frameOf(ID)} [data-label="turn"]`).innerText()).toBe(
        `2θ = ${(2 * theta).toFixed(1)}°`,
      );
    }
    await saveScreenshot(page, frameOf(ID), 'scenes-action-170');
    // The keyboard moves the axis (the drag's alternative): the picture changes.
    await page.locator(`${frameOf(ID)} .scene-viewport`).focus();
    const before = await canvasPixels(page, ID);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowUp');
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).hash).not.toBe(before.hash);
    expect(app!.errors).toEqual([]);
  });

  it('stepping through a proof panel highlights the matching part of the picture', async () => {
    app = await openInstrumented('');
    const { page } = app;
    await showScene(page, ID);
    const next = (panel: string) =>
      page.locator(`[data-derivation="${panel}"] [data-action="next"]`).click();
    await next('action-on-v');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-highlight')).toBe('along');
    await next('action-on-w');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-highlight')).toBe('turn');
    await next('finding-a-basis');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-highlight')).toBe('axis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await expect.poll(() => page.getAttribute(frameOf(ID), 'data-highlight')).toBe('basis');
    await showScene(page, ID);
    await settle(page, ID);
    expect(await page.locator(`${frameOf(ID)} .action-caption`).innerText()).toMatch(
      /finding-a-basis, step 5\): the basis/,
    );
    await saveScreenshot(page, frameOf(ID), 'scenes-action-highlight-basis');
    expect(app.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    const page = await embedAlone(ID, 360);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      360,
    );
    await saveScreenshot(page, 'body', 'scenes-action-360');
    expect(app!.errors).toEqual([]);
  });

  it('at the start pose no two labels of the picture overlap, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      const page = await embedAlone(ID, width);
      const { count, pairs } = await overlappingPairs(
        page,
        `${frameOf(ID)} .part3-label:not([hidden])`,
      );
      expect(count).toBeGreaterThanOrEqual(6);
      expect(pairs, `at ${width} px`).toEqual([]);
      expect(app!.errors).toEqual([]);
    }
  });
});

describeInBrowser('scene q-and-minus-q', () => {
  const ID = 'q-and-minus-q';
  const viewportShot = (page: Page) => page.locator(`${frameOf(ID)} .scene-viewport`).screenshot();

  it('switching q to −q leaves the pixels identical, at t = 0 and mid-slerp', async () => {
    const page = await embedAlone(ID);
    const toggle = page.getByRole('button', { name: 'Use −q instead of q' });
    for (const presses of [0, 6]) {
      await page.locator(`${frameOf(ID)} .scene-viewport`).focus();
      for (let i = 0; i < presses; i++) await page.keyboard.press('ArrowRight');
      await toggle.focus(); // the same focus in both shots
      const frames = await settle(page, ID);
      const pixels = await canvasPixels(page, ID);
      const shot = await viewportShot(page);
      const sign = await page.getAttribute(frameOf(ID), 'data-sign');
      await toggle.click();
      await expect.poll(() => page.getAttribute(frameOf(ID), 'data-sign')).not.toBe(sign);
      expect(await settle(page, ID)).toBeGreaterThan(frames); // it did draw again
      expect(await canvasPixels(page, ID)).toEqual(pixels);
      expect(Buffer.compare(await viewportShot(page), shot)).toBe(0);
    }
    expect(await page.locator(frameOf(ID)).innerText()).toMatch(/identical, entry for entry/);
    await saveScreenshot(page, frameOf(ID), 'scenes-q-and-minus-q');
    expect(app!.errors).toEqual([]);
  });

  it('slerp from q to −q turns the aeroplane a full 360°', async () => {
    const page = await embedAlone(ID);
    await page.getByRole('slider', { name: 'slerp t' }).fill('0.5');
    await expect
      .poll(async () => Number(await page.getAttribute(frameOf(ID), 'data-turn-deg')))
      .toBeCloseTo(180, 6);
    await settle(page, ID);
    await saveScreenshot(page, frameOf(ID), 'scenes-q-and-minus-q-half');
    await page.getByRole('slider', { name: 'slerp t' }).fill('1');
    await expect
      .poll(async () => Number(await page.getAttribute(frameOf(ID), 'data-turn-deg')))
      .toBeCloseTo(360, 6);
    expect(await page.locator(frameOf(ID)).innerText()).toMatch(/turned from q so far: 360\.0°/);
    expect(await page.locator(frameOf(ID)).innerText()).toMatch(/Erratum 4/);
    expect(app!.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    const page = await embedAlone(ID, 360);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      360,
    );
    await saveScreenshot(page, 'body', 'scenes-q-and-minus-q-360');
  });

  it('no control reaches past the frame’s right edge, at 1280 and 375 px, in the page and alone, also mid-slerp as −q', async () => {
    for (const [path, width] of [
      ['', 1280],
      ['', 375],
      [`?embed=${ID}`, 375],
    ] as const) {
      app = await openInstrumented(path, { viewport: { width, height: 900 } });
      const { page } = app;
      await showScene(page, ID);
      await settle(page, ID);
      expect(await overflowingRight(page, ID)).toEqual([]);
      // the controls column holds its content: nothing wider than the column
      expect(
        await page
          .locator(`${frameOf(ID)} .scene-controls`)
          .evaluate((e) => e.scrollWidth - e.clientWidth),
      ).toBeLessThanOrEqual(0);
      await page.getByRole('button', { name: 'Use −q instead of q' }).click();
      await page.getByRole('slider', { name: 'slerp t' }).fill('0.37');
      await settle(page, ID);
      expect(await overflowingRight(page, ID)).toEqual([]);
      await saveScreenshot(
        page,
        frameOf(ID),
        `scenes-q-and-minus-q-fit-${path ? 'alone' : 'page'}-${width}`,
      );
      expect(app!.errors).toEqual([]);
      await app!.close();
      app = undefined;
    }
  }, 180_000);
});

describeInBrowser('scene quaternion-matrix', () => {
  const ID = 'quaternion-matrix';

  /** The shown q (full precision) and every matrix entry as the page holds it. */
  async function readouts(page: Page) {
    const q = JSON.parse((await page.getAttribute(frameOf(ID), 'data-q'))!) as number[];
    const cells = await page.evaluate(
      (sel) =>
        Object.fromEntries(
          ['L', 'R', 'LR'].map((n) => [
            n,
            Array.from(
              document.querySelectorAll<HTMLElement>(`${sel} table[data-matrix="${n}"] td`),
            ).map((td) => Number(td.dataset.value)),
          ]),
        ),
      frameOf(ID),
    );
    return { q: Q.quat(q[0]!, q[1]!, q[2]!, q[3]!), cells };
  }
  async function expectMatchesMath(page: Page) {
    const { q, cells } = await readouts(page);
    expect(cells.L).toEqual([...leftMatrix(q)]);
    expect(cells.R).toEqual([...rightInverseMatrix(q)]);
    expect(cells.LR).toEqual([...M4.multiply(leftMatrix(q), rightInverseMatrix(q))]);
    return q;
  }

  it('its matrix readouts match the math module, before and after a drag; entries show their formula', async () => {
    const page = await embedAlone(ID);
    const q0 = await expectMatchesMath(page);
    const box = (await page.locator(`${frameOf(ID)} .scene-viewport`).boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 30, { steps: 5 });
    await page.mouse.up();
    await settle(page, ID);
    const q1 = await expectMatchesMath(page);
    expect(Q.equals(q0, q1)).toBe(false);
    // The robust recovery shown equals src/math's for the matrix shown.
    const { cells } = await readouts(page);
    const m = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => cells.LR![i]!) as unknown as Parameters<
      typeof fromRotationMatrix
    >[0];
    const r = fromRotationMatrix(m);
    expect(await page.locator(`${frameOf(ID)} [data-method="robust"]`).innerText()).toContain(
      [r.w, r.x, r.y, r.z].map((c) => (c < 0 ? '−' : '') + Math.abs(c).toFixed(6)).join(', '),
    );
    await page
      .locator(`${frameOf(ID)} table[data-matrix="LR"] td`)
      .nth(1)
      .hover();
    await expect
      .poll(() => page.locator(`${frameOf(ID)} .qm-formula`).innerText())
      .toMatch(/row 1, column 2: 2\(xy − wz\) = /);
    await page
      .locator(`${frameOf(ID)} table[data-matrix="L"] td`)
      .nth(3)
      .focus();
    await expect
      .poll(() => page.locator(`${frameOf(ID)} .qm-formula`).innerText())
      .toMatch(/L\(q\), row 1, column 4: x = /);
    await saveScreenshot(page, frameOf(ID), 'scenes-quaternion-matrix');
    expect(app!.errors).toEqual([]);
  });

  it('toward 180° the trace formula refuses with a message (never NaN); the robust method still recovers q', async () => {
    const page = await embedAlone(ID);
    const slider = page.getByRole('slider', { name: 'Toward 180°' });
    await page
      .locator(`${frameOf(ID)} table[data-matrix="L"] td`)
      .first()
      .focus();
    await expect
      .poll(() => page.locator(`${frameOf(ID)} .qm-formula`).innerText())
      .toMatch(/L\(q\), row 1, column 1: w = /);
    await slider.fill('4');
    // the formula line follows the state: w = 10⁻⁴ now, as the entry shows
    await expect
      .poll(() => page.locator(`${frameOf(ID)} .qm-formula`).innerText())
      .toMatch(/row 1, column 1: w = 0\.000100$/);
    expect(await page.locator(frameOf(ID)).innerText()).toMatch(
      /rotation angle 179\.99° \(w = 1e−4\)/,
    );
    await settle(page, ID);
    expect(await page.locator(`${frameOf(ID)} [data-method="trace"]`).innerText()).toMatch(
      /error vs q/,
    );
    await slider.fill('8');
    await settle(page, ID);
    await expectMatchesMath(page);
    expect(await page.locator(`${frameOf(ID)} [data-method="trace"]`).innerText()).toMatch(
      /refused: w < 10⁻⁶/,
    );
    expect(await page.locator(`${frameOf(ID)} [data-method="robust"]`).innerText()).toMatch(
      /error vs q \(up to sign\): \d/,
    );
    const d = await page.locator(`${frameOf(ID)} .qm-plot path.trace`).getAttribute('d');
    expect(d).toMatch(/^M/);
    expect(d).not.toMatch(/NaN/);
    expect(await page.locator(frameOf(ID)).innerText()).not.toMatch(/NaN|undefined|Infinity/);
    await saveScreenshot(page, frameOf(ID), 'scenes-quaternion-matrix-near-180');
    expect(app!.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    const page = await embedAlone(ID, 360);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      360,
    );
    await saveScreenshot(page, 'body', 'scenes-quaternion-matrix-360');
    expect(
      (await readFile('test-results/screenshots/scenes-quaternion-matrix-360.png')).length,
    ).toBeGreaterThan(1000);
  });
});
