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
    // The first section's checkpoint is a poll: the room answers, the next press reveals.
    const poll = page.locator(`#${sections[0].id} [data-predict]`);
    expect(await poll.getAttribute('data-outcome')).toBeNull();
    await page.keyboard.press('PageDown');
    expect(await shown()).toEqual([sections[0].id]);
    expect(await poll.getAttribute('data-outcome')).toBe('revealed');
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

  it('a focused scene keeps its arrow keys (the slide stays), PageDown still moves on, and B blanks the screen', async () => {
    const app = await openApp('?present', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    const section = sections.find((s) => s.scene?.id === 'gimbal-lock')!;
    const frame = `#scene-gimbal-lock`;
    // The slide is taller than the screen (issue 17): scroll to its scene, as the lecturer does today.
    await page.locator(frame).scrollIntoViewIfNeeded();
    await page.waitForSelector(`${frame} .scene-angle input[type=range]`);
    const yaw = () =>
      page
        .locator(`${frame} .scene-angle`, { hasText: 'Yaw' })
        .locator('input[type=range]')
        .inputValue();
    const before = await yaw();
    await page.locator(`${frame} .scene-viewport`).focus();
    for (const key of [
      'ArrowRight',
      'ArrowRight',
      'ArrowDown',
      'ArrowLeft',
      'ArrowUp',
      'ArrowRight',
    ])
      await page.keyboard.press(key);
    await expect.poll(yaw).not.toBe(before);
    expect(page.url()).toContain(`#${section.id}`);
    expect(
      await page.locator(`#${section.id}`).evaluate((el) => el.classList.contains('presenting')),
    ).toBe(true);
    await page.keyboard.press('b');
    expect(
      await page.evaluate(() => getComputedStyle(document.body, '::after').backgroundColor),
    ).toBe('rgb(0, 0, 0)');
    await page.keyboard.press('b');
    expect(await page.evaluate(() => document.body.classList.contains('presenter-blank'))).toBe(
      false,
    );
    await page.keyboard.press('PageDown'); // the poll
    await page.keyboard.press('PageDown');
    expect(page.url()).not.toContain(`#${section.id}`);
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
