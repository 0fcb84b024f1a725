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
    // The section's own slide, with its scene; then the next section's.
    await page.keyboard.press('PageDown');
    expect(await shown()).toEqual([sections[0].id]);
    expect(await page.locator(`#${sections[0].id}`).getAttribute('data-slide')).toBe('scene');
    await page.keyboard.press('PageDown');
    expect(await shown()).toEqual([sections[1].id]);
    // Walk to the longest derivation's slide (it opens at its first step), then step it.
    for (let i = 0; i < 200 && new URL(page.url()).hash !== `#${longest.id}`; i++)
      await page.keyboard.press('PageDown');
    expect(await shown()).toEqual([sections.find((s) => s.derivations.includes(longest.id))!.id]);
    expect((await panelState(app, longest.id)).current).toBe(0);
    await page.keyboard.press('PageDown');
    expect((await panelState(app, longest.id)).current).toBe(1);
    expect(page.url()).toContain(`#${longest.id}-${longest.steps[1].id}`);
    await page.keyboard.press('PageUp');
    expect((await panelState(app, longest.id)).current).toBe(0);
    await page.keyboard.press('ArrowRight');
    await page.reload({ waitUntil: 'load' });
    await page.waitForSelector('html[data-ready="true"]');
    const target = sections.find((s) => s.derivations.includes(longest.id))!;
    expect(await shown()).toEqual([target.id]);
    expect((await panelState(app, longest.id)).current).toBe(1);
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.body.classList.contains('presenter'))).toBe(false);
    expect(page.url()).not.toContain('present');
    // Back in the article at the step the deck showed.
    expect(new URL(page.url()).hash).toBe(`#${longest.id}-${longest.steps[1].id}`);
    expect((await shown()).length).toBe(sections.length);
  });

  it('a focused scene keeps its arrow keys (the slide stays), PageDown still moves on, and B blanks the screen', async () => {
    const app = await openApp('?present#scene-gimbal-lock', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    const section = sections.find((s) => s.scene?.id === 'gimbal-lock')!;
    const frame = `#scene-gimbal-lock`;
    // The scene's slide, with nothing to scroll: its scene is in view at once.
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
    // While the screen is blank, a clicker's press brings the slide back and does not move on unseen.
    await page.keyboard.press('.');
    await page.keyboard.press('PageDown');
    expect(await page.evaluate(() => document.body.classList.contains('presenter-blank'))).toBe(
      false,
    );
    expect(page.url()).toContain(`#${section.id}`);
    // Tab leaves the picture for its first slider; a clicker's PageDown is still the deck's, not the
    // slider's: the next section's first slide, the yaw as it was.
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.tagName)).toBe('INPUT');
    const yawBefore = await yaw();
    await page.keyboard.press('PageDown');
    await expect.poll(() => page.url()).not.toContain(`#${section.id}`);
    expect(await yaw()).toBe(yawBefore);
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
    expect(await page.locator('.presenter-position').innerText()).toMatch(/^Slide (\d+)\/\1\b/);
    await page.keyboard.press('Home');
    expect(await presenting()).toBe(sections[0].id);
    await page.keyboard.press('Escape');
  });
});

/** Font sizes in the presenting section against its prose, and the fields that cut off their value. */
async function projectorType(page: import('playwright-core').Page) {
  return page.evaluate(() => {
    const section = document.querySelector<HTMLElement>('.lecture-section.presenting')!;
    const px = (el: Element) => parseFloat(getComputedStyle(el).fontSize);
    const prose = px(section.querySelector(':scope > .slide-lead')!);
    const smallest: Record<string, number> = {};
    const kinds = {
      readout: '.scene-readout',
      label: '.picture-label:not([hidden])',
      field:
        '.scene-controls input:not([type="range"]):not([type="checkbox"]):not([type="radio"]), .input-field input, .scene-controls select',
      button: '.scene-controls button, .edge-values button',
      title: '.derivation-head h4, .scene-frame figcaption',
    };
    for (const [kind, selector] of Object.entries(kinds)) {
      const shown = [...section.querySelectorAll(selector)].filter(
        (e) => e.getClientRects().length,
      );
      if (shown.length) smallest[kind] = Math.min(...shown.map(px)) / prose;
    }
    const cut = [
      ...section.querySelectorAll<HTMLInputElement>(
        'input:not([type="range"]):not([type="checkbox"]):not([type="radio"])',
      ),
    ]
      .filter((i) => i.getClientRects().length && i.scrollWidth > i.clientWidth + 1)
      .map((i) => `${i.id || i.name}: "${i.value}"`);
    return { prose, smallest, cut };
  });
}

describeInBrowser('presenter mode: projector type', () => {
  it('readouts, labels, fields, buttons and titles are at least 60% of the prose, and no field cuts off its value, at 1920×1080 and 1024×768', async () => {
    const app = await openApp('?present#scene-action', {
      waitFor: 'html[data-ready="true"]',
      viewport: { width: 1920, height: 1080 },
    });
    const page = app.page;
    const sizes = [
      { width: 1920, height: 1080 },
      { width: 1024, height: 768 },
    ];
    // A scene with labels over its picture (the sandwich), then a slide of a derivation panel.
    await page.waitForFunction(() => (window.__sceneStats?.scenes.action?.frames ?? 0) > 0);
    for (const size of sizes) {
      await page.setViewportSize(size);
      const m = await projectorType(page);
      expect(Object.keys(m.smallest).sort()).toEqual(['field', 'label', 'readout']);
      for (const [kind, ratio] of Object.entries(m.smallest))
        expect({ size, kind, atLeast60: ratio >= 0.6 }).toEqual({ size, kind, atLeast60: true });
      expect({ size, cut: m.cut }).toEqual({ size, cut: [] });
    }
    // Only the hash changes, so the page loads again to open the deck there.
    await page.goto(new URL('?present#lemmas-and-theorem', page.url()).href);
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    await page.keyboard.press('PageDown'); // the section's first derivation
    await expect
      .poll(() => page.evaluate(() => document.querySelector('.slide-current')?.id))
      .toBe(sections.find((s) => s.id === 'lemmas-and-theorem')!.derivations[0]);
    for (const size of sizes) {
      await page.setViewportSize(size);
      const m = await projectorType(page);
      for (const kind of ['field', 'button', 'title'])
        expect({ size, kind, atLeast60: (m.smallest[kind] ?? 0) >= 0.6 }).toEqual({
          size,
          kind,
          atLeast60: true,
        });
      expect({ size, cut: m.cut }).toEqual({ size, cut: [] });
    }
    expect(app.errors).toEqual([]);
  });
});

describeInBrowser('presenter mode: speaker notes', () => {
  it('the notes window (?present=notes) shows the section’s prose and the next title, follows the deck, and its keys move the deck', async () => {
    const app = await openApp(`?present#${sections[0].id}`, { waitFor: 'html[data-ready="true"]' });
    const deck = app.page;
    const notes = await deck.context().newPage();
    try {
      await notes.goto(new URL('?present=notes', deck.url()).href, { waitUntil: 'load' });
      const shownIn = (page: typeof deck) =>
        page.evaluate(() => document.querySelector('.lecture-section.presenting')?.id);
      const noted = () =>
        notes.evaluate(() => document.querySelector<HTMLElement>('.notes-view')?.dataset.section);
      // On opening, the notes ask the deck where it is.
      await expect.poll(noted).toBe(sections[0].id);
      const view = notes.locator('.notes-view');
      expect(await view.locator('.notes-title').innerText()).toBe(sections[0].title);
      // The deck's own place: its slide (here the first, a poll), and the section.
      expect(await view.locator('.notes-position').innerText()).toMatch(
        /^Slide 1\/\d+ · poll: the room answers · section 1\/\d+$/,
      );
      // The next slide: the first section's own, after its poll.
      expect(await view.locator('.notes-next').innerText()).toBe(`Next: ${sections[0].title}`);
      expect(await view.locator('.notes-prose p').count()).toBe(sections[0].prose.length);
      expect(
        await notes.evaluate(() => document.querySelector('.layout')?.getClientRects().length),
      ).toBe(0);
      // The deck moves (a poll's reveal, the section's scene, then the next section): the notes follow.
      await deck.keyboard.press('PageDown');
      await deck.keyboard.press('PageDown');
      await deck.keyboard.press('PageDown');
      await expect.poll(noted).toBe(sections[1].id);
      // A key pressed in the notes window moves the deck.
      await notes.keyboard.press('PageUp');
      await expect.poll(() => shownIn(deck)).toBe(sections[0].id);
      await expect.poll(noted).toBe(sections[0].id);
      await notes.locator('.notes-actions').getByRole('button', { name: 'Next' }).click();
      await expect.poll(() => shownIn(deck)).toBe(sections[1].id);
    } finally {
      await notes.close();
    }
    expect(app.errors).toEqual([]);
  });
});
