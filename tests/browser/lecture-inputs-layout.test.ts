// The lecture page in Chromium, after a student's report: bad input values are named and the checks
// keep the last good ones; normalizations are said; deep links land on their target at desktop and
// phone widths; wide formulas scroll with a tab stop; the presenter bar reserves its space, shows
// the step, and leaving lands back on the section at once.
import { expect, it } from 'vitest';
import { describeInBrowser, expectCleanPages, openApp, pageStill, type AppPage } from './harness';

const READY = 'html[data-ready="true"]';

/** Waits until the page's height has stopped changing (scenes and fonts settle). */
const settle = (app: AppPage): Promise<number> => pageStill(app.page);

describeInBrowser('lecture page: inputs, deep links, formulas, presenter', () => {
  expectCleanPages();

  it('typing 1e400 names the problem on the field and the checks keep the last good values', async () => {
    const app = await openApp('#polar-multiplication', { waitFor: READY });
    const page = app.page;
    const field = page.locator('[id="polar-multiplication--input-a2"]');
    const check = page.locator('[id="polar-multiplication"] li.step [data-check]').first();
    const before = await check.textContent();
    const boxes = () =>
      page.$$eval('[id="polar-multiplication"] .input-field input', (inputs) =>
        inputs.map((i) => {
          const r = i.getBoundingClientRect();
          return `${Math.round(r.left)},${Math.round(r.top)}`;
        }),
      );
    const placesBefore = await boxes();
    await field.fill('1e400');
    expect(await field.inputValue()).toBe('1e400');
    // The message wraps under its own box: at 1280 px every box stays where it was.
    expect(await boxes()).toEqual(placesBefore);
    expect(await field.getAttribute('aria-invalid')).toBe('true');
    const message = page.locator('[id="polar-multiplication--input-a2-message"]');
    expect(await message.textContent()).toBe(
      '1e400 is too large: keep it between −1,000,000 and 1,000,000',
    );
    expect(await message.isVisible()).toBe(true);
    const note = page.locator('[id="polar-multiplication"] .inputs-note');
    expect(await note.isVisible()).toBe(true);
    expect(await note.textContent()).toContain('last good values');
    expect(await check.textContent()).toBe(before);
    await field.fill('');
    expect(await message.textContent()).toBe('Type a number');
    await field.fill('0.5');
    expect(await field.getAttribute('aria-invalid')).toBeNull();
    expect(await message.textContent()).toBe('');
    expect(await note.isVisible()).toBe(false);
  });

  it('a hexadecimal value is refused with its name, and the range is written for people', async () => {
    const app = await openApp('#polar-multiplication', { waitFor: READY });
    const field = app.page.locator('[id="polar-multiplication--input-a1"]');
    const message = app.page.locator('[id="polar-multiplication--input-a1-message"]');
    await field.fill('0x10');
    expect(await field.getAttribute('aria-invalid')).toBe('true');
    expect(await message.textContent()).toBe(
      'Type a decimal number (“0x10” is written in hexadecimal)',
    );
    await field.fill('2e6');
    expect(await message.textContent()).toBe(
      '2e6 is too large: keep it between −1,000,000 and 1,000,000',
    );
    await field.fill('\u22121e-3');
    expect(await field.getAttribute('aria-invalid')).toBeNull();
    expect(await message.textContent()).toBe('');
  });

  it('lemma 1 says why the zero quaternion becomes another one', async () => {
    const app = await openApp('#lemma-1', { waitFor: READY });
    for (const c of ['w', 'x', 'y', 'z'])
      await app.page.locator(`[id="lemma-1--input-q${c}"]`).fill('0');
    await app.page.locator('[id="lemma-1--input-qz"]').press('Tab');
    const note = app.page.locator('[id="lemma-1"] .inputs-note');
    expect(await note.isVisible()).toBe(true);
    expect(await note.textContent()).toMatch(
      /a unit quaternion is needed: q = \(w, x, y, z\) = \(0, 0, 0, 0\) has no direction/i,
    );
    // The reader's zeros stay in the boxes; the note says what the checks use.
    expect(await app.page.locator('[id="lemma-1--input-qw"]').inputValue()).toBe('0');
  });

  it('the edge-case buttons read as what they set, and say every value they set', async () => {
    const app = await openApp('#polar-multiplication', { waitFor: READY });
    const group = app.page.locator('[id="polar-multiplication"] .edge-values');
    expect(await group.textContent()).toMatch(/^Edge cases:/);
    const buttons = group.locator('button');
    expect(await buttons.allTextContents()).toEqual([
      'p₁ = p₂ = 0',
      'p₁ = 0',
      'a₃ = 0',
      'a₁ = 0',
      'a₂ = 0',
      'a₁ < 0',
      'a₁, a₂ < 0',
      'both real',
      'θ₁, θ₂ near π',
    ]);
    const first = buttons.first();
    // Its accessible name starts with the text it shows, then lists the values.
    expect(await first.getAttribute('aria-label')).toMatch(
      /^p₁ = p₂ = 0 \(edge case 1: a1 = 0, b1 = 0, a2 = 0, b2 = 0\)$/,
    );
    expect(await first.getAttribute('title')).toBe(await first.getAttribute('aria-label'));
    // Pressed (a tap has no hover to show the title), the note under the inputs says what it set.
    await first.click();
    const note = app.page.locator('[id="polar-multiplication"] .inputs-note');
    expect(await note.isVisible()).toBe(true);
    expect(await note.textContent()).toBe(
      `${await first.getAttribute('title')}. The checks below use these values.`,
    );
  });

  it('at 390 px the named edge buttons wrap inside the panel, none wider than it or cut', async () => {
    const app = await openApp('#what-about-theta', {
      waitFor: READY,
      viewport: { width: 390, height: 844 },
    });
    const fit = await app.page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('.derivation')].map((panel) => {
        const box = panel.querySelector('.inputs')!.getBoundingClientRect();
        const out = [...panel.querySelectorAll<HTMLElement>('.edge-values button')].filter((b) => {
          const r = b.getBoundingClientRect();
          return (
            r.left < box.left - 0.5 || r.right > box.right + 0.5 || b.scrollWidth > b.clientWidth
          );
        });
        return out.map((b) => `${panel.id}: ${b.textContent}`);
      }),
    );
    expect(fit.flat()).toEqual([]);
    const names = await app.page
      .locator('[id="what-about-theta"] .edge-values button')
      .allTextContents();
    expect(names).not.toContain('1');
    expect(names.every((n) => /\S/.test(n) && !/^\d+$/.test(n))).toBe(true);
  });

  for (const viewport of [
    { width: 1280, height: 900 },
    { width: 390, height: 844 },
  ]) {
    it(`at ${viewport.width} px a long message wraps under its field: the row keeps its width and nothing leaves the panel`, async () => {
      const app = await openApp('#polar-multiplication', { waitFor: READY, viewport });
      const page = app.page;
      const measure = () =>
        page.evaluate(() => {
          const panel = document.getElementById('polar-multiplication')!;
          const row = panel.querySelector<HTMLElement>('.input-fields')!;
          const box = panel.getBoundingClientRect();
          const outside = [...panel.querySelectorAll<HTMLElement>('.inputs *')].filter((e) => {
            const r = e.getBoundingClientRect();
            return r.width > 0 && (r.left < box.left - 0.5 || r.right > box.right + 0.5);
          });
          return {
            row: row.getBoundingClientRect().width,
            rowScroll: row.scrollWidth - row.clientWidth,
            panelScroll: panel.scrollWidth - panel.clientWidth,
            outside: outside.map((e) => e.id || e.className),
          };
        });
      const before = await measure();
      // The longest message a box gives: what was typed is quoted in it, here one long word.
      const typed = '1234567890'.repeat(6) + 'x';
      await page.locator('[id="polar-multiplication--input-b2"]').fill(typed);
      const message = page.locator('[id="polar-multiplication--input-b2-message"]');
      expect(await message.textContent()).toBe(`Type a number (“${typed}” is not a number)`);
      const after = await measure();
      expect(after.row).toBe(before.row);
      expect(after).toMatchObject({ rowScroll: 0, panelScroll: 0, outside: [] });
      // It sits under its own box, no wider than the field.
      const places = await page.evaluate(() => {
        const box = document.getElementById('polar-multiplication--input-b2')!;
        const field = box.closest('.input-field')!.getBoundingClientRect();
        const m = document.getElementById('polar-multiplication--input-b2-message')!;
        const r = m.getBoundingClientRect();
        return {
          below: r.top >= box.getBoundingClientRect().bottom,
          within: r.right <= field.right + 0.5,
        };
      });
      expect(places).toEqual({ below: true, within: true });
    });
  }

  for (const viewport of [
    { width: 1280, height: 900 },
    { width: 375, height: 740 },
  ]) {
    for (const target of ['part-operations', 'part-rotations']) {
      it(`a deep link to #${target} lands on it at ${viewport.width} px`, async () => {
        const app = await openApp(`#${target}`, { waitFor: READY, viewport });
        await settle(app);
        const tops = await app.page.evaluate((id) => {
          const el = document.getElementById(id)!;
          return {
            section: el.getBoundingClientRect().top,
            heading: el.querySelector('h2')!.getBoundingClientRect().top,
          };
        }, target);
        expect(Math.abs(tops.section)).toBeLessThanOrEqual(4);
        expect(tops.heading).toBeGreaterThanOrEqual(-4);
        expect(tops.heading).toBeLessThanOrEqual(48);
      });
    }
  }

  it('on a phone a wide formula scrolls sideways, with a tab stop and a label', async () => {
    const app = await openApp('#polar-multiplication', {
      waitFor: READY,
      viewport: { width: 375, height: 740 },
    });
    await settle(app);
    const info = await app.page.evaluate(() => {
      const el = document.querySelector<HTMLElement>(
        '[id="polar-multiplication"] li.step .step-tex',
      )!;
      return {
        overflows: el.scrollWidth > el.clientWidth,
        overflowX: getComputedStyle(el).overflowX,
        tabindex: el.getAttribute('tabindex'),
        label: el.getAttribute('aria-label'),
      };
    });
    expect(info.overflowX).toBe('auto');
    if (info.overflows) {
      expect(info.tabindex).toBe('0');
      expect(info.label).toMatch(/scrolls sideways/);
    }
  });

  it('presenter: the bar is the slide’s last row, shows the step, and Esc lands back on that step at once', async () => {
    const app = await openApp('?present#polar-multiplication', { waitFor: READY });
    const page = app.page;
    const position = page.locator('.presenter-position');
    const start = await position.textContent();
    expect(start).toMatch(/^Slide \d+\/\d+ · step 1\/\d+$/);
    await page.keyboard.press('PageDown');
    expect(await position.textContent()).toMatch(/ · step 2\/\d+$/);
    // Nothing on the slide lies under the bar: it is below everything else the slide shows.
    const under = await page.evaluate(() => {
      const bar = document.querySelector<HTMLElement>('.presenter-bar')!;
      const top = bar.getBoundingClientRect().top;
      return [...document.querySelectorAll<HTMLElement>('.lecture-section.presenting > *')]
        .filter((e) => e !== bar && e.getClientRects().length)
        .filter((e) => e.getBoundingClientRect().bottom > top + 1)
        .map((e) => e.className);
    });
    expect(under).toEqual([]);
    const placeId = await page.evaluate(() => location.hash.slice(1));
    await page.keyboard.press('Escape');
    // At once: no smooth scroll travelling over the page (scenes above may mount and move it a
    // moment later; the presenter lands again then).
    await expect
      .poll(
        () =>
          page.evaluate(
            (id) => Math.abs(document.getElementById(id)!.getBoundingClientRect().top),
            placeId,
          ),
        {
          timeout: 2_000,
        },
      )
      .toBeLessThanOrEqual(48); // at the top, less the step's scroll margin
    expect(await page.evaluate(() => document.body.classList.contains('presenter'))).toBe(false);
  });
});
