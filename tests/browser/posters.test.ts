// Posters (issue 16 §2): before a scene mounts, and with scripting off, its frame shows a still of
// the scene's starting state (taken at build time by src/lecture/posters.ts from the scene's own
// drawing) with the sentence that says what it is; never a blank box or "will live here".
import { expect, it } from 'vitest';
import { sceneIds } from './embed-support';
import { describeInBrowser, expectCleanPages, openApp } from './harness';
import { frameOf } from './scenes-support';

describeInBrowser('scene posters', () => {
  expectCleanPages();

  it('with scripting off, every scene frame shows its poster, drawn, and its sentence', async () => {
    const { page } = await openApp('', {
      viewport: { width: 1280, height: 800 },
      javaScriptEnabled: false,
    });
    for (const id of sceneIds) {
      const frame = page.locator(frameOf(id));
      await frame.scrollIntoViewIfNeeded();
      const poster = frame.locator('.scene-viewport > img.scene-poster');
      // Loaded (it is lazy) and not a broken image: the build wrote it.
      await expect
        .poll(() => poster.evaluate((img: HTMLImageElement) => img.complete && img.naturalWidth))
        .toBeGreaterThan(100);
      const shown = await poster.evaluate((img) => {
        const box = img.getBoundingClientRect();
        const picture = img.parentElement!.getBoundingClientRect();
        return { share: (box.width * box.height) / (picture.width * picture.height) };
      });
      expect(shown.share, id).toBeGreaterThan(0.95);
      const sentence = (await frame.locator('.scene-about').innerText()).trim();
      expect(sentence.length, id).toBeGreaterThan(20);
      expect(await frame.innerText()).not.toMatch(/will live/i);
    }
  });
});
