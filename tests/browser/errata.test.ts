// The Errata section in Chromium: all nine errata listed with their slides, each link landing on a
// derivation step whose slide version the reader can watch fail, and the section embeddable alone.
import { afterEach, expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { slideTitleText } from '../../src/lecture/html';
import { errata, stepsShowing } from '../../src/lecture/errata';
import { describeInBrowser, openApp, type AppPage } from './harness';

/** Every link of the Errata section: erratum number, derivation, step and its index in the panel. */
const links = errata.flatMap((e) =>
  stepsShowing(e.number, derivations).map(({ derivation, step, index }) => ({
    number: e.number,
    derivation,
    step,
    index,
  })),
);

describeInBrowser('Errata section', () => {
  let app: AppPage | undefined;
  afterEach(async () => {
    expect(app?.errors ?? []).toEqual([]);
    expect(app?.offOrigin ?? []).toEqual([]);
    await app?.close();
    app = undefined;
  });

  it('lists the nine errata with slide, what it has and what is correct, and no NaN or undefined', async () => {
    app = await openApp('#errata', { waitFor: 'html[data-ready="true"]' });
    const items = await app.page.evaluate(() =>
      Array.from(document.querySelectorAll<HTMLElement>('#errata .errata-item'), (li) => ({
        number: li.dataset.erratum,
        text: li.innerText,
        links: Array.from(li.querySelectorAll('a[data-erratum-step]'), (a) =>
          a.getAttribute('href'),
        ),
      })),
    );
    expect(items.map((i) => Number(i.number))).toEqual(errata.map((e) => e.number));
    expect(items.length).toBe(9);
    for (const [k, item] of items.entries()) {
      const e = errata[k]!;
      expect(item.text).toMatch(new RegExp(`^Erratum ${e.number}\\b`));
      for (const slide of e.slides)
        expect(item.text, `erratum ${e.number}`).toContain(slideTitleText(slide));
      expect(item.text).toMatch(/The slide has/i);
      expect(item.text).toMatch(/Correct is/i);
      expect(item.text, `erratum ${e.number}`).not.toMatch(/\bNaN\b|\bundefined\b/);
      expect(item.links, `erratum ${e.number}`).toEqual(
        links.filter((l) => l.number === e.number).map((l) => `#${l.derivation.id}-${l.step.id}`),
      );
    }
    // The contents link to it; the section is in view after its deep link.
    expect(await app.page.locator('.toc a[href="#errata"]').count()).toBe(1);
    expect(await app.page.locator('#errata').isVisible()).toBe(true);
  });

  it('each link opens its derivation at the step, where the slide’s version fails its check', async () => {
    app = await openApp('', { waitFor: 'html[data-ready="true"]' });
    const { page } = app;
    for (const { number, derivation, step, index } of links) {
      const where = `erratum ${number}: ${derivation.id}/${step.id}`;
      const stepId = `${derivation.id}-${step.id}`;
      await page.locator(`#errata a[href="#${stepId}"]`).click();
      await page.waitForFunction((id) => location.hash === `#${id}`, stepId);
      const li = page.locator(`[id="${stepId}"]`);
      await li.waitFor({ state: 'visible' });
      const current = await page.evaluate((pid) => {
        const steps = Array.from(document.getElementById(pid)!.querySelectorAll('li.step'));
        return steps.findIndex((s) => s.classList.contains('current'));
      }, derivation.id);
      expect(current, where).toBe(index);
      // Show the slide's version; where the slide is wrong only at edge values, try those.
      await li.locator('[data-action="slide-version"]').click();
      const check = li.locator('.check');
      const fails = async () =>
        ((await check.getAttribute('class')) ?? '').includes('check-differ');
      const panel = page.locator(`[id="${derivation.id}"]`);
      const tries =
        step.erratum!.failsAt === 'edges'
          ? derivation.edges.map((_, i) => panel.locator(`[data-action="edge"][data-edge="${i}"]`))
          : Array.from({ length: 8 }, () => panel.locator('[data-action="new-values"]'));
      for (const button of tries) {
        if (await fails()) break;
        await button.click();
      }
      await expect.poll(fails, { timeout: 5000 }).toBe(true);
      expect(await check.innerText(), where).toContain('fails its check');
      expect(await li.locator('.step-tex[data-version="slide"]').isVisible(), where).toBe(true);
    }
  });

  it('embeds alone with ?embed=errata, without the page around it', async () => {
    app = await openApp('?embed=errata', { waitFor: 'html[data-ready="true"]' });
    const shown = await app.page.evaluate(() => {
      const root = document.querySelector<HTMLElement>('.embed-root');
      return {
        kind: root?.dataset.embedKind,
        children: Array.from(root?.children ?? [], (c) => c.id),
        items: root?.querySelectorAll('.errata-item').length,
        chrome: document.querySelectorAll('.site-header, .toc, .site-footer, .lecture-section')
          .length,
        height: Number(root?.dataset.postedHeight ?? 0),
        text: root?.innerText ?? '',
      };
    });
    expect({ ...shown, height: shown.height > 0, text: undefined }).toEqual({
      kind: 'section',
      children: ['errata'],
      items: 9,
      chrome: 0,
      height: true,
      text: undefined,
    });
    expect(shown.text).not.toMatch(/\bNaN\b|\bundefined\b/);
  });
});
