// "Save picture" on every scene, clicked as a lecturer would: the PNG it downloads is twice the
// picture's size on the page, is not blank, has the scene's title drawn at its top and written in
// as text, and shows the scene's state at the moment of the click.
import type { Download, Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { pictureFileName } from '../../src/host/picture/save-picture';
import { readText, pngSize } from '../../src/host/picture/png-text';
import { sceneIds } from './embed-support';
import { baseUrl, describeInBrowser, sharedApp } from './harness';
import { coloursIn, decodePng } from './png-pixels';
import { frameOf, showScene } from './scenes-support';

/** The saved file's bytes. */
async function bytesOf(download: Download): Promise<Uint8Array> {
  const chunks: Buffer[] = [];
  for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
  return new Uint8Array(Buffer.concat(chunks));
}

/** Clicks the scene's Save picture and returns the download, its bytes and the note it left. */
async function savePicture(page: Page, id: string) {
  const frame = page.locator(frameOf(id));
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    frame.getByRole('button', { name: /^Save picture of/ }).click(),
  ]);
  const bytes = await bytesOf(download);
  return {
    name: download.suggestedFilename(),
    bytes,
    note: await frame.locator('.scene-tool-status').textContent(),
  };
}

/** What the page shows of the scene: its title, the picture's CSS size, and its readouts. */
function shown(page: Page, id: string) {
  return page.locator(frameOf(id)).evaluate((frame: HTMLElement) => {
    const picture = frame.querySelector<HTMLElement>(
      frame.dataset.sceneKind === 'dom' ? '.scene-body' : '.scene-viewport',
    )!;
    const box = picture.getBoundingClientRect();
    return {
      title: frame.dataset.title ?? '',
      width: Math.round(box.width),
      height: Math.round(box.height),
      readouts: [...frame.querySelectorAll<HTMLElement>('.scene-readout')]
        .filter((el) => el.getClientRects().length > 0 && el.innerText.trim() !== '')
        .map((el) => el.innerText.trim()),
    };
  });
}

describeInBrowser('Save picture', { timeout: 240_000 }, () => {
  const app = sharedApp('?embed=none-such', { waitFor: 'html[data-ready="true"]' });

  it.each(sceneIds)('%s saves a PNG at 2× its size, titled, not blank', async (id) => {
    const { page } = app();
    await page.goto(new URL(`?embed=${id}`, baseUrl()).href);
    await showScene(page, id);
    const scene = await shown(page, id);
    const saved = await savePicture(page, id);
    expect(saved.name).toBe(pictureFileName(id));
    expect(saved.note).toBe(`Saved ${pictureFileName(id)}.`);

    const size = pngSize(saved.bytes);
    expect(size.width).toBe(2 * scene.width);
    expect(size.height).toBeGreaterThan(2 * scene.height); // the title above, the readouts below
    const text = readText(saved.bytes);
    expect(text.Title).toBe(scene.title);
    if (scene.readouts.length > 0) expect(text.Description).toContain(scene.readouts[0]);

    const pixels = decodePng(saved.bytes);
    // The title band (its first 2 × 38 px): the title's letters on the page's background.
    expect(coloursIn(pixels, 0, 76)).toBeGreaterThan(1);
    // The picture itself: shading, lines and labels, not one flat colour.
    expect(coloursIn(pixels, 76, pixels.height)).toBeGreaterThan(8);
  });

  it('saves the state the scene shows when it is clicked', async () => {
    const { page } = app();
    await page.goto(new URL('?embed=gimbal-lock', baseUrl()).href);
    await showScene(page, 'gimbal-lock');
    const yaw = page.locator(frameOf('gimbal-lock')).getByRole('textbox', { name: /yaw/i });
    await yaw.fill('72');
    await yaw.press('Enter');
    const saved = await savePicture(page, 'gimbal-lock');
    expect(readText(saved.bytes).Description).toMatch(/yaw 72\.0°/);
  });
});
