// Keys go to one place in presenter mode: with a scene focused, its arrows, Space, Home and End are
// the scene's (it redraws, the slide stays), the bar says so and how to leave it; Tab leaves the
// picture, and PageDown, a clicker's key, still moves the deck. Every scene of the catalog.
import { expect, it } from 'vitest';
import { sections } from '../../src/lecture/sections';
import { sceneCatalog, sceneIds } from '../../src/scenes/index';
import { baseUrl, describeInBrowser, sharedApp } from './harness';
import { frameOf, sceneStats } from './scenes-support';

/** Scenes drawn by the host in WebGL: they redraw when their keys move them. */
const webgl = new Set<string>();

const SCENE_KEYS = ['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', ' ', 'Home', 'End'];

describeInBrowser('presenter keys', { timeout: 300_000 }, () => {
  const app = sharedApp('?present', { waitFor: 'html[data-ready="true"]' });

  it.each(sceneIds)(
    '%s keeps its keys while focused; the slide stays until PageDown',
    async (id) => {
      const { page } = app();
      const section = sections.find((s) => s.scene?.id === id)!;
      const module = await sceneCatalog[id]();
      if ((module.kind ?? 'webgl') === 'webgl') webgl.add(id);
      // A document of its own (the deck opens at the address's section).
      // The scene's slide (the address names its frame); the deck opens there, its scene in view.
      await page.goto(new URL(`?present&scene=${id}#scene-${id}`, baseUrl()).href);
      await page.waitForSelector('html[data-ready="true"]');
      const viewport = page.locator(`${frameOf(id)} .scene-viewport`);
      await page.waitForFunction(
        (sid) => window.__sceneStats?.scenes[sid]?.state === 'mounted',
        id,
      );
      const framesBefore = (await sceneStats(page)).scenes[id]!.frames;
      await viewport.focus();
      const hint = page.locator('.presenter-scene-hint');
      expect(await hint.isVisible()).toBe(true);
      for (const key of SCENE_KEYS) await page.keyboard.press(key);
      const presenting = () =>
        page.locator(`#${section.id}`).evaluate((el) => el.classList.contains('presenting'));
      expect(await presenting()).toBe(true);
      expect(new URL(page.url()).hash).toBe(`#${section.id}`);
      if (webgl.has(id))
        await expect
          .poll(async () => (await sceneStats(page)).scenes[id]!.frames, { message: id })
          .toBeGreaterThan(framesBefore);
      // Tab leaves the picture (the hint goes once focus leaves the scene); a clicker moves on.
      await page.keyboard.press('Tab');
      expect(await viewport.evaluate((v) => v === document.activeElement)).toBe(false);
      await page.locator('[data-present="next"]').focus();
      expect(await hint.isVisible()).toBe(false);
      const place = async () =>
        `${await page.locator('.presenter-position').innerText()} ${await page.evaluate(() => `${location.hash} ${document.querySelectorAll('[data-outcome="revealed"]').length}`)}`;
      const before = await place();
      await page.keyboard.press('PageDown'); // a step, the poll's reveal, or the next section
      await expect.poll(place).not.toBe(before);
    },
  );
});
