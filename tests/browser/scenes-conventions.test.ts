// The conventions scene, used as a student would: paste what each tool prints and see which tool it
// was and which rotation; decide between the two readings of bare numbers; be told where a bad
// paste stopped, with the text kept; agree before a long quaternion is normalised; copy the rotation
// for every tool and paste each line back; and the picture, the page-wide order and axe.
import type { Page } from 'playwright-core';
import { expect, it } from 'vitest';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { parsePaste } from '../../src/scenes/conventions/paste';
import { tool } from '../../src/scenes/conventions/tools';
import { BAD_PASTES, BARE_FIXTURES, FIXTURES, turn } from '../scenes/conventions/fixtures';
import { describeInBrowser, expectCleanPages, runAxe } from './harness';
import { BAD_TEXT } from './scene-checks';
import { canvasPixels, frameOf, openInstrumented, settle, showScene } from './scenes-support';

const ID = 'conventions';
const frame = (page: Page) => page.locator(frameOf(ID));

/** The rotation the picture shows, as the scene reports it (data-shown-q, w first). */
async function shownQ(page: Page): Promise<Quat> {
  const [w, x, y, z] = JSON.parse(
    (await frame(page).getAttribute('data-shown-q')) ?? '[]',
  ) as number[];
  return Q.quat(w!, x!, y!, z!);
}

/** Types `text` into the paste box as a paste does (one input event). */
async function paste(page: Page, text: string): Promise<void> {
  await frame(page)
    .getByRole('textbox', { name: /Paste a rotation/ })
    .fill(text);
}

/** Opens the "More controls" fold the way a reader does: the tool's axes, copying, the panels. */
const openMore = (page: Page) => frame(page).getByText('More controls', { exact: true }).click();

const resultText = (page: Page) => frame(page).locator('.conventions-result').innerText();

/** Polls until the picture shows q (up to sign, within eps). */
const expectShown = (page: Page, q: Quat, eps: number, what: string) =>
  expect
    .poll(async () => Q.sameRotation(await shownQ(page), q, eps), {
      message: what,
      timeout: 10_000,
    })
    .toBe(true);

describeInBrowser('the conventions scene', { timeout: 240_000 }, () => {
  expectCleanPages();

  it('names the tool of every recognised paste and turns the picture by its rotation', async () => {
    const { page } = await openInstrumented(`?embed=${ID}`);
    await showScene(page, ID);
    for (const f of FIXTURES) {
      await paste(page, f.text);
      await expectShown(page, f.q, Math.max(f.eps, 1e-9), f.name);
      const text = await resultText(page);
      expect(text, f.name).toMatch(/^Recognised: /);
      if (f.toolId !== null && f.toolId !== 'lecture')
        expect(text, f.name).toContain(tool(f.toolId).name);
      expect(text, f.name).not.toMatch(BAD_TEXT);
    }
  });

  it('reads four bare numbers both ways and waits for the reader to say which their tool prints', async () => {
    const { page } = await openInstrumented(`?embed=${ID}`);
    await showScene(page, ID);
    await openMore(page); // the tool's axes, read below, are in the fold
    for (const b of BARE_FIXTURES) {
      const before = await shownQ(page);
      await paste(page, b.text);
      const readings = frame(page).locator('.conventions-reading');
      // Both orders; and where the shape names a tool with other axes (Unity), its own reading too.
      const parsed = parsePaste(b.text);
      const toolReading = parsed.ok && parsed.kind === 'ambiguous' ? parsed.toolReading : undefined;
      await expect.poll(() => readings.count(), { message: b.name }).toBe(toolReading ? 3 : 2);
      // Nothing changes in the picture until the reader commits.
      expect(Q.equals(await shownQ(page), before), b.name).toBe(true);
      expect(await resultText(page), b.name).toMatch(/Which does your tool print\?/);
      await frame(page).getByRole('button', { name: 'My tool writes (x, y, z, w)' }).click();
      await expectShown(page, b.wLast, 1e-4, `${b.name}, w last`);
      await frame(page).getByRole('button', { name: 'My tool writes (w, x, y, z)' }).click();
      await expectShown(page, b.wFirst, 1e-4, `${b.name}, w first`);
      if (toolReading) {
        const name = tool(toolReading.toolId).name;
        await frame(page)
          .getByRole('button', { name: `It came from ${name}` })
          .click();
        await expectShown(page, toolReading.reading.q, 1e-12, `${b.name}, in ${name}’s axes`);
        expect(await frame(page).locator('.conventions-frame').innerText()).toMatch(
          new RegExp(`^${name}: .*-handed`),
        );
      }
    }
  });

  it('says where a bad paste stopped, keeps the text and the last rotation, and asks before normalising', async () => {
    const { page } = await openInstrumented(`?embed=${ID}`);
    await showScene(page, ID);
    const box = frame(page).getByRole('textbox', { name: /Paste a rotation/ });
    const start = await shownQ(page);
    for (const bad of BAD_PASTES.slice(0, 8)) {
      await paste(page, bad.text);
      const alert = frame(page).getByRole('alert');
      await expect.poll(() => alert.innerText(), { message: bad.text }).toMatch(bad.message);
      expect(await box.inputValue()).toBe(bad.text); // nothing the reader typed is lost
      expect(await box.getAttribute('aria-invalid')).toBe('true');
      expect(Q.equals(await shownQ(page), start), bad.text).toBe(true);
      expect(await frame(page).locator('.conventions-shown').innerText()).toMatch(
        /^The picture still shows the last rotation read: 45° about y/,
      );
    }
    // Typed key by key, the box reads every prefix without a NaN on screen.
    await box.fill('');
    await box.pressSequentially('new THREE.Quaternion(0, 0.7071068, 0, 0.7071068)');
    await expectShown(page, turn('y', 90), 1e-6, 'typed');
    expect(await frame(page).innerText()).not.toMatch(BAD_TEXT);

    await paste(page, 'new THREE.Quaternion(0, 0, 0, 2)');
    await expect.poll(() => resultText(page)).toMatch(/length \|q\| = 2, not 1/);
    expect(Q.sameRotation(await shownQ(page), turn('y', 90), 1e-6)).toBe(true);
    await frame(page)
      .getByRole('button', { name: /Normalise it/ })
      .click();
    await expectShown(page, Q.IDENTITY, 1e-12, 'normalised');
  });

  it('copies the rotation for every tool in one click, and each line pastes back to it', async () => {
    const { page } = await openInstrumented(`?embed=${ID}`);
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await showScene(page, ID);
    await paste(page, 'new Quaternion(0.1f, 0.2f, 0.3f, 0.927362f)'); // Unity: left-handed axes
    await expect.poll(() => resultText(page)).toMatch(/^Recognised: Unity/);
    const q = await shownQ(page);
    await openMore(page);
    await frame(page).getByRole('button', { name: 'Copy it for every tool' }).click();
    await expect
      .poll(() => frame(page).locator('.conventions-copy-note').innerText())
      .toMatch(/^Copied/);
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    const blocks = copied.split('\n\n').slice(1);
    expect(blocks.length).toBe(9);
    for (const block of blocks) {
      const [label, ...lines] = block.split('\n');
      const r = parsePaste(lines.join('\n'));
      expect(r.ok && r.kind === 'recognised', label).toBe(true);
      if (r.ok && r.kind === 'recognised') expect(Q.sameRotation(r.q, q, 1e-9), label).toBe(true);
    }
  });

  it('draws the picture as the biggest thing, follows the page-wide order, and passes axe', async () => {
    const { page } = await openInstrumented(`?embed=${ID}`);
    await showScene(page, ID);
    await settle(page, ID);
    const sizes = await frame(page).evaluate((f) => {
      const area = (e: Element | null) => {
        const r = e?.getBoundingClientRect();
        return r ? r.width * r.height : 0;
      };
      const parts = [...f.querySelectorAll('.scene-controls > *')].map(area);
      return {
        picture: area(f.querySelector('.scene-viewport')),
        largestControl: Math.max(...parts),
      };
    });
    expect(sizes.picture).toBeGreaterThan(sizes.largestControl);
    const drawn = await canvasPixels(page, ID);
    expect(drawn.opaque).toBeGreaterThan(0);
    // Another rotation turns the aeroplane: the picture is drawn again, differently.
    await paste(page, 'axis (1, 0, 0) angle 60°');
    await expectShown(page, turn('x', 60), 1e-12, 'axis-angle');
    await settle(page, ID);
    expect((await canvasPixels(page, ID)).hash).not.toBe(drawn.hash);
    await paste(
      page,
      'Quaternion {isQuaternion: true, _x: 0, _y: 0.3826834, _z: 0, _w: 0.9238795}',
    );

    const said = frame(page).locator('.conventions-rotation');
    expect(await said.innerText()).toMatch(/\(w 0\.9239, x 0\.0000, y 0\.3827, z 0\.0000\)/);
    await openMore(page);
    await frame(page).locator('summary', { hasText: 'w first or w last' }).click();
    await frame(page)
      .getByRole('radio', { name: /\(x, y, z, w\)/ })
      .check();
    await expect
      .poll(() => said.innerText())
      .toMatch(/\(x 0\.0000, y 0\.3827, z 0\.0000, w 0\.9239\)/);

    for (const d of await frame(page).locator('details.scene-more').all())
      await d.evaluate((e) => ((e as HTMLDetailsElement).open = true));
    expect(await runAxe(page, { include: frameOf(ID) })).toEqual([]);
  });
});
