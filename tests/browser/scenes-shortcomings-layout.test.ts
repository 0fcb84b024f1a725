// The shortcomings scenes side by side at 1280 and 375 px: no readout is cut off, nothing pokes past
// its frame, and the keyframe scene's two captions do not overlap on a phone.
import { expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { describeInBrowser } from './harness';
import { frameOf, openInstrumented, saveScreenshot, settle, showScene } from './scenes-support';

vi.setConfig({ testTimeout: 150_000 }); // the shared 2-core machine is slow; nothing here is timed

describeInBrowser('part-1 scene layout', () => {
  /** Readouts that scroll sideways, and elements that stick out past the frame's right edge. */
  const overflows = (page: Page, id: string) =>
    page.evaluate((sel) => {
      const frame = document.querySelector(sel)!;
      const right = frame.getBoundingClientRect().right;
      const clipped = [...frame.querySelectorAll<HTMLElement>('.scene-readout')]
        .filter((e) => e.scrollWidth > e.clientWidth + 1)
        .map((e) => e.textContent!.slice(0, 40));
      const past = [...frame.querySelectorAll('*')]
        .filter((e) => e.getBoundingClientRect().right > right + 0.5)
        .map((e) => `${e.tagName}.${e.className}`);
      return { clipped, past };
    }, frameOf(id));

  for (const width of [1280, 375]) {
    it(`at ${width} px no readout is cut off and nothing pokes past the frame`, async () => {
      const app = await openInstrumented('', { viewport: { width, height: 800 } });
      for (const id of ['cardan-orders', 'great-circle', 'keyframe-interpolation']) {
        await showScene(app.page, id);
        await settle(app.page, id);
        expect(await overflows(app.page, id), id).toEqual({ clipped: [], past: [] });
        await saveScreenshot(app.page, frameOf(id), `layout-${id}-${width}`);
      }
      if (width === 375) {
        const [a, b] = await app.page
          .locator(`${frameOf('keyframe-interpolation')} .scene-caption`)
          .evaluateAll((els) => els.map((e) => e.getBoundingClientRect().toJSON() as DOMRect));
        const apart =
          a!.right <= b!.left || b!.right <= a!.left || a!.bottom <= b!.top || b!.bottom <= a!.top;
        expect(apart).toBe(true);
        // Each caption and the timeline's "t = 0.50" keep to one line (two would cover the spheres).
        const lines = await app.page
          .locator(
            `${frameOf('keyframe-interpolation')} :is(.scene-caption, .scene-timeline output)`,
          )
          .evaluateAll((els) =>
            els.map(
              (e) => e.getBoundingClientRect().height / parseFloat(getComputedStyle(e).fontSize),
            ),
          );
        expect(lines).toHaveLength(3);
        for (const ems of lines) expect(ems).toBeLessThan(1.9);
      }
    });
  }
});
