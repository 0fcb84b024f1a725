// The page frees what it leaves: a scene two screens away is released (its graph, listeners and
// controls freed, its state kept) and mounts again, as the reader left it, when it comes back,
// without the page moving. After a full scroll at most 4 scenes are mounted and the renderer holds
// no more than the 4 largest scenes do. The JS heap and GPU counts are printed for the report.
import { expect, it } from 'vitest';
import type { GpuCounts } from '../../src/host/stats';
import { sceneIds } from './embed-support';
import { describeInBrowser, expectCleanPages } from './harness';
import { jsHeapMb, mountedIds, scrollThrough } from './page-metrics';
import { frameOf, openInstrumented, showScene } from './scenes-support';

const total = (c: GpuCounts) => c.geometries + c.textures;

describeInBrowser('released scenes', { timeout: 300_000 }, () => {
  expectCleanPages();

  it('after a full scroll: at most 4 mounted, GPU memory within the 4 largest scenes', async () => {
    const { page } = await openInstrumented('?debug', { viewport: { width: 1280, height: 800 } });
    // Each scene's own GPU objects, mounted alone in a scratch frame (the host's debug hook).
    const own: Record<string, number> = {};
    for (const id of sceneIds) {
      const c = await page.evaluate((sid) => window.__sceneStats!.cycle!(sid, 1), id);
      own[id] = total(c.during) - total(c.before);
    }
    const largest4 = Object.values(own)
      .sort((a, b) => b - a)
      .slice(0, 4)
      .reduce((a, b) => a + b, 0);
    const most = await scrollThrough(page);
    const after = {
      gpu: await page.evaluate(() => window.__sceneStats!.gpu()),
      heap: await jsHeapMb(page),
    };
    console.log(
      `after a full scroll at 1280×800: ${(await mountedIds(page)).length} mounted (at most ${most} at once), ` +
        `GPU ${JSON.stringify(after.gpu)}, the 4 largest scenes ${largest4} geometries and textures, ` +
        `JS heap ${after.heap === undefined ? 'not reported' : `${after.heap.toFixed(1)} MB`}`,
    );
    expect(most).toBeLessThanOrEqual(4);
    expect((await mountedIds(page)).length).toBeLessThanOrEqual(4);
    expect(total(after.gpu)).toBeLessThanOrEqual(largest4);
  });

  it('a released scene comes back as the reader left it, and its frame never changes height', async () => {
    const { page } = await openInstrumented('');
    const id = 'gimbal-lock';
    await showScene(page, id);
    const yaw = page.locator(frameOf(id)).getByRole('textbox', { name: 'Yaw in degrees' });
    await yaw.fill('72');
    await yaw.press('Enter');
    const height = () => page.locator(frameOf(id)).evaluate((f) => (f as HTMLElement).offsetHeight);
    const mountedHeight = await height();
    await page.locator('#arcball-controller').scrollIntoViewIfNeeded();
    await expect
      .poll(() => page.evaluate((sid) => window.__sceneStats!.scenes[sid]!.state, id))
      .toBe('released');
    expect(await height()).toBe(mountedHeight);
    await showScene(page, id);
    expect(await height()).toBe(mountedHeight);
    expect(await yaw.inputValue()).toBe('72.0');
    expect(await page.locator(frameOf(id)).innerText()).toContain('yaw 72.0°');
  });
});
