// The action scene in the real Chromium: the readout's turn is 2θ for the slider's θ; stepping a
// proof panel highlights the matching part of the picture, and the picture pinned beside the panels
// shows it in view while the reader steps (at 1280×800 and 390×844); labels do not overlap; it
// renders alone in embed mode (also at 360 px), draws no frame while idle, shows no NaN, logs no errors.
import type { Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { partForStep } from '../../src/scenes/action/logic';
import { describeInBrowser, openApp, saveScreenshot } from './harness';
import * as scenes from './scenes-support';
import { typeInto, embedAlone, aloneAt360 } from './scene-checks';

/** What the reader sees of the action scene just after stepping `panel`: the frame whose picture is in the window. */
function pictureInView(page: Page, panel: string) {
  return page.evaluate((panel) => {
    const inWindow = (r: DOMRect) =>
      r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth;
    const within = (r: DOMRect, box: DOMRect) =>
      r.top >= box.top && r.bottom <= box.bottom && r.left >= box.left && r.right <= box.right;
    const frame = [
      ...document.querySelectorAll<HTMLElement>('figure.scene-frame[data-scene="action"]'),
    ].find((f) => inWindow(f.querySelector('.scene-viewport')!.getBoundingClientRect()));
    if (!frame) return { frame: 'none in view' };
    const picture = frame.querySelector('.scene-viewport')!.getBoundingClientRect();
    // The lit part's labels, drawn in the picture, in the window and not covered by anything else.
    const lit = [...frame.querySelectorAll<HTMLElement>('.picture-label.is-highlighted')].filter(
      (label) => {
        const r = label.getBoundingClientRect();
        if (label.hidden || getComputedStyle(label).visibility !== 'visible') return false;
        if (!inWindow(r) || !within(r, picture)) return false;
        // Labels let the pointer through: what is hit there must be the picture, not a cover on it.
        const hit = document.elementFromPoint((r.left + r.right) / 2, (r.top + r.bottom) / 2);
        return hit !== null && frame.querySelector('.scene-viewport')!.contains(hit);
      },
    );
    // And the step just taken, at least partly visible below the pinned picture.
    const step = document
      .querySelector(`[data-derivation="${panel}"] .step.current`)!
      .getBoundingClientRect();
    const below = frame.getBoundingClientRect().bottom;
    return {
      frame: frame.id,
      state: frame.dataset.sceneState,
      highlight: frame.dataset.highlight,
      lit: lit.length > 0,
      stepSeen: step.bottom > below + 20 && step.top < innerHeight,
    };
  }, panel);
}

describeInBrowser('scene action', () => {
  const ID = 'action';
  it('reads out a turn of 2θ for the slider’s θ, at several values', async () => {
    const app = await embedAlone(ID);
    const { page } = app;
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action');
    for (const theta of [10, 45, 90, 135, 170]) {
      await typeInto(page, 'θ (half the turn) in degrees', String(theta));
      await scenes.settle(page, ID);
      const turn = Number(await page.getAttribute(scenes.frameOf(ID), 'data-turn-deg'));
      expect(turn).toBeCloseTo(2 * theta, 6);
      const text = await page.locator(`${scenes.frameOf(ID)} .action-turn`).innerText();
      expect(text).toContain(`θ = ${theta.toFixed(1)}°`);
      expect(text).toContain(`2θ = ${(2 * theta).toFixed(1)}°`);
      expect(await page.locator(`${scenes.frameOf(ID)} [data-label="turn"]`).innerText()).toBe(
        `2θ = ${(2 * theta).toFixed(1)}°`,
      );
    }
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action-170');
    // The keyboard moves the axis (the drag's alternative): the picture changes.
    await page.locator(`${scenes.frameOf(ID)} .scene-viewport`).focus();
    const before = await scenes.canvasPixels(page, ID);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowUp');
    await scenes.settle(page, ID);
    expect((await scenes.canvasPixels(page, ID)).hash).not.toBe(before.hash);
    expect(app.errors).toEqual([]);
  });

  it('stepping through a proof panel highlights the matching part of the picture', async () => {
    const { app, page } = await scenes.openScene(ID);
    const next = (panel: string) =>
      page.locator(`[data-derivation="${panel}"] [data-action="next"]`).click();
    // The panels sit screens below the scene, which is released meanwhile: back at the picture,
    // the highlight is that of the last step taken.
    const highlightBack = async () => {
      await scenes.showScene(page, ID);
      return page.getAttribute(scenes.frameOf(ID), 'data-highlight');
    };
    await next('action-on-v');
    await expect.poll(highlightBack).toBe('along');
    await next('action-on-w');
    await expect.poll(highlightBack).toBe('turn');
    await next('finding-a-basis');
    await expect.poll(highlightBack).toBe('axis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await next('finding-a-basis');
    await expect.poll(highlightBack).toBe('basis');
    await scenes.showScene(page, ID);
    await scenes.settle(page, ID);
    expect(await page.locator(`${scenes.frameOf(ID)} .action-caption`).innerText()).toMatch(
      /finding-a-basis, step 5\): the basis/,
    );
    await scenes.saveScreenshot(page, scenes.frameOf(ID), 'scenes-action-highlight-basis');
    expect(app.errors).toEqual([]);
  });

  // Each proof panel the scene follows, the presses taken there, and the section whose pinned picture lights up.
  const STEPS: readonly [panel: string, presses: number, section: string][] = [
    ['lemma-1', 1, 'lemmas-and-theorem'],
    ['lemma-2', 1, 'lemmas-and-theorem'],
    ['lemma-3', 1, 'lemmas-and-theorem'],
    ['theorem', 1, 'lemmas-and-theorem'],
    ['finding-a-basis', 1, 'proof-in-a-basis'],
    ['action-on-v', 1, 'proof-in-a-basis'],
    ['action-on-w', 3, 'proof-in-a-basis'],
    ['action-on-w', 1, 'proof-in-a-basis'],
    ['interpretation', 1, 'proof-in-a-basis'],
  ];
  for (const viewport of [
    { width: 1280, height: 800 },
    { width: 390, height: 844 },
  ])
    it(`while the reader steps a proof, the picture beside it is in view and lights the step's part, at ${viewport.width}×${viewport.height}`, async () => {
      const phone = viewport.width < 500;
      const app = await openApp('', { viewport, isMobile: phone, hasTouch: phone });
      const page = app.page;
      const taken = new Map<string, number>();
      for (const [panel, presses, section] of STEPS) {
        const next = page.locator(`[data-derivation="${panel}"] [data-action="next"]`);
        for (let i = 0; i < presses; i++) await next.click();
        const at = (taken.get(panel) ?? 0) + presses;
        taken.set(panel, at);
        const stepId = derivations.find((d) => d.id === panel)!.steps[at]!.id;
        await expect
          .poll(() => pictureInView(page, panel), {
            message: `${panel}, step ${at + 1}`,
            timeout: 60_000,
          })
          .toEqual({
            frame: `scene-action--${section}`,
            state: 'mounted',
            highlight: partForStep(panel, stepId),
            lit: true,
            stepSeen: true,
          });
        if (panel === 'action-on-w')
          await saveScreenshot(page, `scenes-action-beside-proof-${viewport.width}-${stepId}`);
      }
      // The caption beside the picture names the step and the part.
      const caption = page.locator('#scene-action--proof-in-a-basis .action-caption');
      await expect
        .poll(() => caption.innerText(), { timeout: 30_000 })
        .toContain('interpretation, step 2): w, the part of p across the axis');
      expect(app.errors).toEqual([]);
    });

  it('renders alone at 360 px without overflowing', async () => {
    const app = await aloneAt360(ID, 'scenes-action-360');
    expect(app.errors).toEqual([]);
  });

  it('at the start pose no two labels of the picture overlap, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      const app = await embedAlone(ID, width);
      const { page } = app;
      const { count, pairs } = await scenes.overlappingPairs(
        page,
        `${scenes.frameOf(ID)} .picture-label:not([hidden])`,
      );
      expect(count).toBeGreaterThanOrEqual(6);
      expect(pairs, `at ${width} px`).toEqual([]);
      expect(app.errors).toEqual([]);
    }
  });
});
