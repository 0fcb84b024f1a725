// Presenter mode in Chromium: P and the Present button start it, a clicker's PageDown walks through
// steps and sections, a reload keeps the place, End and Home jump, Esc leaves.
import { expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { sections } from '../../src/lecture/sections';
import { describeInBrowser, expectCleanPages, openApp } from './harness';
import { panelState } from './lecture-support';

const longest = [...derivations].sort((a, b) => b.steps.length - a.steps.length)[0];

describeInBrowser('presenter mode', () => {
  expectCleanPages();

  it('presenter mode: P, PageDown through steps and sections, reload keeps the place, Esc leaves', async () => {
    const app = await openApp('', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    await page.keyboard.press('p');
    const shown = (): Promise<string[]> =>
      page.evaluate(() =>
        Array.from(document.querySelectorAll<HTMLElement>('[data-section]'))
          .filter((s) => s.offsetParent !== null || getComputedStyle(s).display !== 'none')
          .map((s) => s.id),
      );
    expect(await page.evaluate(() => document.body.classList.contains('presenter'))).toBe(true);
    expect(await shown()).toEqual([sections[0].id]);
    expect(page.url()).toContain('?present');
    await page.keyboard.press('PageDown');
    expect(await shown()).toEqual([sections[1].id]);
    // Walk to the longest derivation's section and step through it with PageDown.
    const target = sections.findIndex((s) => s.derivations.includes(longest.id));
    while ((await shown())[0] !== sections[target].id) await page.keyboard.press('PageDown');
    const panelsBefore = sections[target].derivations.indexOf(longest.id);
    for (const id of sections[target].derivations.slice(0, panelsBefore)) {
      const d = derivations.find((x) => x.id === id);
      for (let k = 1; k < (d?.steps.length ?? 1); k++) await page.keyboard.press('PageDown');
    }
    await page.keyboard.press('PageDown');
    expect((await panelState(app, longest.id)).current).toBe(1);
    expect(page.url()).toContain(`#${longest.id}-${longest.steps[1].id}`);
    await page.keyboard.press('PageUp');
    expect((await panelState(app, longest.id)).current).toBe(0);
    await page.keyboard.press('ArrowRight');
    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector('html[data-ready="true"]');
    expect(await shown()).toEqual([sections[target].id]);
    expect((await panelState(app, longest.id)).current).toBe(1);
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.body.classList.contains('presenter'))).toBe(false);
    expect(page.url()).not.toContain('present');
    expect((await shown()).length).toBe(sections.length);
  });

  it('the Present button starts presenter mode too', async () => {
    const app = await openApp('', { waitFor: 'html[data-ready="true"]' });
    await app.page.click('[data-action="present"]');
    expect(await app.page.evaluate(() => document.body.classList.contains('presenter'))).toBe(true);
    await app.page.click('[data-present="leave"]');
    expect(await app.page.evaluate(() => document.body.classList.contains('presenter'))).toBe(
      false,
    );
  });

  it('presenter mode: End jumps to the last section, Home back to the first', async () => {
    const app = await openApp('', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    const presenting = () =>
      page.evaluate(() => document.querySelector<HTMLElement>('.lecture-section.presenting')?.id);
    await page.keyboard.press('p');
    expect(await presenting()).toBe(sections[0].id);
    await page.keyboard.press('End');
    expect(await presenting()).toBe(sections[sections.length - 1].id);
    expect(await page.locator('.presenter-position').innerText()).toContain(`${sections.length}`);
    await page.keyboard.press('Home');
    expect(await presenting()).toBe(sections[0].id);
    await page.keyboard.press('Escape');
  });
});
