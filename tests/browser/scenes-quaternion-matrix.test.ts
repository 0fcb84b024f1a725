// The quaternion-matrix scene in the real Chromium: its matrix readouts equal src/math's matrices,
// before and after a drag; toward 180° the trace formula refuses and the robust method recovers q;
// it renders alone in embed mode (also at 360 px).
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import * as M4 from '../../src/math/mat4';
import * as Q from '../../src/math/quaternion';
import { readFile } from 'node:fs/promises';
import { fromRotationMatrix, leftMatrix, rightInverseMatrix } from '../../src/math/rotation-matrix';
import { describeInBrowser } from './harness';
import { frameOf, saveScreenshot, settle, SCENES } from './scenes-support';
import { embedAlone, aloneAt360 } from './scene-checks';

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
    const app = await embedAlone(ID);
    const { page } = app;
    const q0 = await expectMatchesMath(page);
    await page.locator(frameOf(ID)).getByText('More controls', { exact: true }).click(); // the matrices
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
      (['w', 'x', 'y', 'z'] as const)
        .map((n) => `${n} ${r[n] < 0 ? '−' : ''}${Math.abs(r[n]).toFixed(6)}`)
        .join(', '),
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
    expect(app.errors).toEqual([]);
  });

  it('toward 180° the trace formula refuses with a message (never NaN); the robust method still recovers q', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    const slider = page.locator(SCENES).getByRole('slider', { name: 'Toward 180°' });
    await page.locator(frameOf(ID)).getByText('More controls', { exact: true }).click(); // the matrices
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
    expect(app.errors).toEqual([]);
  });

  it('renders alone at 360 px without overflowing', async () => {
    await aloneAt360(ID, 'scenes-quaternion-matrix-360');
    expect(
      (await readFile('test-results/screenshots/scenes-quaternion-matrix-360.png')).length,
    ).toBeGreaterThan(1000);
  });
});
