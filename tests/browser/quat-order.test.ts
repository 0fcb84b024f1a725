// The page-wide quaternion order, as a reader uses it: one click in the contents turns every
// quaternion readout of every scene from (w, x, y, z) to (x, y, z, w), each component still named,
// and the address and a reload keep the choice.
import type { Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { sceneIds } from './embed-support';
import { describeInBrowser, expectCleanPages } from './harness';
import { frameOf, openInstrumented, settle, showScene } from './scenes-support';

/** A quaternion readout written w first, and one written w last: "(w 0.949, x …" and "(x …, w 0.949)". */
const W_FIRST = /\(w −?\d[^()]*, x −?\d[^()]*, y −?\d[^()]*, z −?\d[^()]*\)/g;
const W_LAST = /\(x −?\d[^()]*, y −?\d[^()]*, z −?\d[^()]*, w −?\d[^()]*\)/g;

/** Shows scene `id`, waits until it has drawn what it shows, and returns its frame's text. */
async function sceneText(page: Page, id: string): Promise<string> {
  await showScene(page, id);
  await settle(page, id);
  return page.locator(frameOf(id)).innerText();
}

describeInBrowser('the page-wide quaternion order', { timeout: 240_000 }, () => {
  expectCleanPages();

  it('turns every scene’s quaternion readouts to (x, y, z, w), and a reload keeps it', async () => {
    const { page } = await openInstrumented('');
    const before = new Map<string, number>();
    for (const id of sceneIds) {
      const count = (await sceneText(page, id)).match(W_FIRST)?.length ?? 0;
      if (count > 0) before.set(id, count);
    }
    // The scenes that show a quaternion from the start (a scene that stops showing one fails here).
    // The arcball, the belt trick and the ball of rotations keep theirs under "More controls".
    expect([...before.keys()].sort()).toEqual(
      [
        'action',
        'cardan-orders',
        'conventions',
        'gimbal-lock',
        'great-circle',
        'hypersphere',
        'interpolation',
        'keyframe-interpolation',
        'q-and-minus-q',
        'quaternion-calculator',
        'quaternion-matrix',
      ].sort(),
    );

    // The switch is in the contents, folded above the lecture below 1500 px: opened first.
    await page.locator('nav.toc summary').click();
    await page
      .locator('nav.toc')
      .getByRole('radio', { name: /\(x, y, z, w\)/ })
      .check();
    expect(new URL(page.url()).searchParams.get('q-order')).toBe('xyzw');
    for (const [id, count] of before) {
      const text = await sceneText(page, id);
      expect(text.match(W_FIRST) ?? [], id).toEqual([]);
      expect(text.match(W_LAST)?.length, id).toBe(count);
    }

    await page.reload({ waitUntil: 'load' });
    expect(await sceneText(page, 'gimbal-lock')).toMatch(W_LAST);
    await expect.poll(() => page.locator('nav.toc input[value="xyzw"]').isChecked()).toBe(true);
  });

  it('starts from storage when the address says nothing, and the address wins over storage', async () => {
    const { page } = await openInstrumented('');
    await page.evaluate(() => localStorage.setItem('quaternions:q-order', 'xyzw'));
    await page.reload({ waitUntil: 'load' });
    expect(await sceneText(page, 'gimbal-lock')).toMatch(W_LAST);
    await page.goto(new URL('?q-order=wxyz', page.url()).href, { waitUntil: 'load' });
    expect(await sceneText(page, 'gimbal-lock')).toMatch(W_FIRST);
  });
});
