// Plot text in the real Chromium: the keyframe, interpolation, drift and matrix-error plots draw their
// text at 12 px or more, at 1280 and 375 px.
import { expect, it } from 'vitest';
import { describeInBrowser } from './harness';
import { openInstrumented, showScene, smallestPlotText } from './scenes-support';
import { PLOT_TEXT_PX } from './scene-checks';

describeInBrowser('plot text', () => {
  it('the keyframe, interpolation, drift and matrix-error plots draw their text at 12 px or more, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      const app = await openInstrumented('', { viewport: { width, height: 900 } });
      for (const id of [
        'keyframe-interpolation',
        'interpolation',
        'why-quaternions',
        'quaternion-matrix',
      ]) {
        await showScene(app.page, id);
        // A plot folded under "More controls" is measured as a reader sees it: opened.
        for (const fold of await app.page
          .locator(`#scene-${id} details.scene-more:not([open]) > summary`)
          .all())
          await fold.click();
        expect(await smallestPlotText(app.page, id), `${id} at ${width} px`).toBeGreaterThanOrEqual(
          PLOT_TEXT_PX,
        );
      }
      expect(app.errors).toEqual([]);
      await app.close();
    }
  });
});
