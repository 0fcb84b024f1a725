// The scene host's ?debug tools in the real Chromium: mounting and disposing every scene 50 times
// leaves GPU memory and global listeners where they were, and the frame counts show on screen.
import { expect, it } from 'vitest';
import { describeInBrowser } from './harness';
import { openScene, sceneStats } from './scenes-support';

describeInBrowser('scene host with ?debug', { timeout: 180_000 }, () => {
  it('mounting and disposing every scene 50 times leaves GPU memory and global listeners where they were', async () => {
    const { app, page } = await openScene('gimbal-lock', '?debug');
    const ids = (await sceneStats(page)).catalog;
    expect(ids).toContain('gimbal-lock');
    for (const id of ids) {
      const result = await page.evaluate(async (sceneId) => {
        const listeners = (window as unknown as { __globalListeners: number }).__globalListeners;
        const r = await window.__sceneStats!.cycle!(sceneId, 50);
        return {
          ...r,
          listenersBefore: listeners,
          listenersAfter: (window as unknown as { __globalListeners: number }).__globalListeners,
        };
      }, id);
      expect(result.after, id).toEqual(result.before);
      // The check bites: while a scratch copy was mounted, its geometries were on the GPU.
      if (id === 'gimbal-lock')
        expect(result.during.geometries).toBeGreaterThan(result.before.geometries);
      expect(result.listenersAfter, id).toBe(result.listenersBefore);
    }
    expect(app.errors).toEqual([]);
  }, 900_000); // 13 scenes × 50 mounts: minutes on a loaded 2-core machine; a ceiling, not a timing

  it('?debug shows the frame counts on screen', async () => {
    const { page, frames } = await openScene('gimbal-lock', '?debug');
    const text = await page.locator('#scene-gimbal-lock .scene-debug').innerText();
    expect(text).toContain(`${frames} frames`);
    expect(await page.getAttribute('#scene-gimbal-lock', 'data-frames')).toBe(String(frames));
  });
});
