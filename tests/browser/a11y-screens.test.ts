// Accessibility (axe-core, WCAG 2.1 A and AA) in light and dark, and screenshots for review at
// 375×800 and 1440×900 (saved in test-results/screenshots/, gitignored).
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterEach, expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import {
  describeInBrowser,
  openApp,
  runAxe,
  saveScreenshot,
  SCREENSHOT_DIR,
  type AppPage,
} from './harness';

mkdirSync(SCREENSHOT_DIR, { recursive: true });
const erratumDerivation = derivations.find((d) => d.steps.some((s) => s.erratum)) ?? derivations[0];

const viewports = [
  { name: '375x800', viewport: { width: 375, height: 800 } },
  { name: '1440x900', viewport: { width: 1440, height: 900 } },
] as const;

/** Waits two frames (size observers run) and until every animation has finished. */
async function settle(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const frame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
    await frame();
    await frame();
    await Promise.all(document.getAnimations().map((a) => a.finished));
  });
}

describeInBrowser('accessibility and screenshots', () => {
  let app: AppPage | undefined;
  afterEach(async () => {
    expect(app?.errors ?? []).toEqual([]);
    await app?.close();
    app = undefined;
  });

  for (const colorScheme of ['light', 'dark'] as const) {
    it(`has no WCAG 2.1 AA violations in ${colorScheme}, with every step and a slide version shown`, async () => {
      app = await openApp('', { colorScheme, waitFor: 'html[data-ready="true"]' });
      await app.page.evaluate(() => {
        for (const b of document.querySelectorAll<HTMLButtonElement>(
          '.stepper-controls [data-action="all"]',
        ))
          b.click();
        document.querySelector<HTMLButtonElement>('[data-action="slide-version"]')?.click();
        document.querySelector('details.embed-snippet')?.setAttribute('open', '');
      });
      await settle(app.page);
      // The whole page, KaTeX's glyph boxes included: excluding those 1,383 boxes made axe's run a
      // third longer (it tests every element against every excluded one).
      expect(await runAxe(app.page)).toEqual([]);
      // KaTeX's output takes the colour of the text around it (none of its own to check).
      const ownColour = await app.page.evaluate(
        () =>
          Array.from(document.querySelectorAll<HTMLElement>('.katex')).filter(
            (k) => getComputedStyle(k).color !== getComputedStyle(k.parentElement!).color,
          ).length,
      );
      expect(ownColour).toBe(0);
    }, 400_000);
  }

  for (const { name, viewport } of viewports) {
    it(`screenshots: page, derivation panel, slide version, presenter, embed (${name})`, async () => {
      for (const colorScheme of ['light', 'dark'] as const) {
        const top = await openApp('', {
          viewport,
          colorScheme,
          waitFor: 'html[data-ready="true"]',
        });
        await saveScreenshot(top.page, `page-top-${colorScheme}-${name}`);
        expect(top.errors).toEqual([]);
        await top.close();
      }
      const d = erratumDerivation;
      const step = d.steps.find((s) => s.erratum) ?? d.steps[d.steps.length - 1];
      app = await openApp(`#${d.id}-${step.id}`, { viewport, waitFor: 'html[data-ready="true"]' });
      await app.page.locator(`[id="${d.id}"]`).scrollIntoViewIfNeeded();
      await settle(app.page);
      await saveScreenshot(app.page, `derivation-${name}`);
      await app.page.locator(`[id="${d.id}-${step.id}"] [data-action="slide-version"]`).click();
      await app.page.locator(`[id="${d.id}-${step.id}"]`).scrollIntoViewIfNeeded();
      await saveScreenshot(app.page, `derivation-slide-version-${name}`);
      await app.page.keyboard.press('p');
      await settle(app.page);
      await saveScreenshot(app.page, `presenter-${name}`);
      await app.close();
      app = await openApp(`?embed=${d.id}`, {
        viewport,
        colorScheme: 'dark',
        waitFor: 'html[data-ready="true"]',
      });
      await settle(app.page);
      await saveScreenshot(app.page, `embed-dark-${name}`);
      expect(await runAxe(app.page)).toEqual([]);
    }, 300_000);
  }
});
