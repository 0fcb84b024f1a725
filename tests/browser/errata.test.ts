// The Errata section in Chromium: all nine errata listed with their slides, each link landing on a
// derivation step whose slide version the reader can watch fail, and the section embeddable alone.
import { expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { slideTitleText } from '../../src/lecture/html';
import { errata, stepsShowing } from '../../src/lecture/errata';
import { describeInBrowser, openApp, type AppPage, type OpenOptions } from './harness';

/** Every link of the Errata section: erratum number, derivation, step and its index in the panel. */
const links = errata.flatMap((e) =>
  stepsShowing(e.number, derivations).map(({ derivation, step, index }) => ({
    number: e.number,
    derivation,
    step,
    index,
  })),
);

/** Opens the app at `path`, runs `check`, then asserts the page logged no error and fetched nothing elsewhere. */
async function withApp(
  path: string,
  options: OpenOptions,
  check: (app: AppPage) => Promise<void>,
): Promise<void> {
  const app = await openApp(path, { waitFor: 'html[data-ready="true"]', ...options });
  try {
    await check(app);
    expect(app.errors).toEqual([]);
    expect(app.offOrigin).toEqual([]);
  } finally {
    await app.close();
  }
}

describeInBrowser('Errata section', () => {
  it('lists the nine errata with slide, what it has and what is correct, and no NaN or undefined', async () => {
    await withApp('#errata', {}, async (app) => {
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
  });

  it('each link opens its derivation at the step, where the slide’s version fails its check', async () => {
    // The scenes are not what is tested here: without WebGL they show their message and cost nothing
    // as the links scroll past them (the software renderer would draw every one on the way).
    const options: OpenOptions = {
      reducedMotion: 'reduce',
      chromiumArgs: ['--disable-webgl', '--disable-webgl2'],
    };
    await withApp('', options, async (app) => {
      // One round trip per link: click it, let the page open the step, show the slide's version and,
      // where the slide is wrong only at edge values, try those (else draw new values a few times).
      for (const { number, derivation, step, index } of links) {
        const where = `erratum ${number}: ${derivation.id}/${step.id}`;
        const seen = await app.page.evaluate(
          async ({ stepId, panelId, atEdges }) => {
            const link = document.querySelector<HTMLAnchorElement>(`#errata a[href="#${stepId}"]`);
            if (!link) return null;
            const opened = new Promise((done) =>
              addEventListener('hashchange', done, { once: true }),
            );
            link.click();
            await opened;
            const panel = document.getElementById(panelId)!;
            const li = document.getElementById(stepId)!;
            const top = li.getBoundingClientRect().top;
            const current = Array.from(panel.querySelectorAll('li.step')).findIndex((s) =>
              s.classList.contains('current'),
            );
            li.querySelector<HTMLButtonElement>('[data-action="slide-version"]')!.click();
            const check = li.querySelector<HTMLElement>('.check')!;
            const fails = () => check.classList.contains('check-differ');
            const tries = atEdges
              ? Array.from(panel.querySelectorAll<HTMLButtonElement>('[data-action="edge"]'))
              : Array.from({ length: 8 }, () =>
                  panel.querySelector<HTMLButtonElement>('[data-action="new-values"]')!,
                );
            for (const button of tries) {
              if (fails()) break;
              button.click();
            }
            return {
              hash: location.hash,
              current,
              inView: !li.hidden && top >= -2 && top < innerHeight,
              fails: fails(),
              check: check.innerText,
              slideShown: !li.querySelector<HTMLElement>('.step-tex[data-version="slide"]')!.hidden,
            };
          },
          {
            stepId: `${derivation.id}-${step.id}`,
            panelId: derivation.id,
            atEdges: step.erratum!.failsAt === 'edges',
          },
        );
        expect(seen, where).not.toBeNull();
        expect({ ...seen!, check: undefined }, where).toEqual({
          hash: `#${derivation.id}-${step.id}`,
          current: index,
          inView: true,
          fails: true,
          check: undefined,
          slideShown: true,
        });
        expect(seen!.check, where).toContain('fails its check');
        expect(seen!.check, where).not.toMatch(/\bundefined\b/);
      }
    });
  });

  it('embeds alone with ?embed=errata, without the page around it', async () => {
    await withApp('?embed=errata', {}, async (app) => {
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
});
