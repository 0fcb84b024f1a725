// The lecture page in Chromium: every registry entry on the page, deep links to steps, keyboard
// stepping and errata switches (presenter mode: lecture-presenter.test.ts).
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { drawInputs, seededRandom } from '../../src/derivations/random';
import type { Derivation, Inputs, Step } from '../../src/derivations/types';
import { checkStep } from '../../src/ui/checks';
import { SEED } from '../support/close';
import { sections } from '../../src/lecture/sections';
import { checkpoints, selfTests } from '../../src/lessons/index';
import { describeInBrowser, expectCleanPages, openApp, pageStill, sharedApp } from './harness';
import { openEveryStep, panelState } from './lecture-support';

const longest = [...derivations].sort((a, b) => b.steps.length - a.steps.length)[0];
const erratumSteps = derivations.flatMap((d) =>
  d.steps.filter((s) => s.erratum).map((step) => ({ d, step })),
);
const withErratum = erratumSteps.find((e) => !e.step.assumes) ?? erratumSteps[0];

/** Seeded inputs where the step's assumption holds and its slide version fails. */
function inputsWhereSlideFails(d: Derivation, step: Step): Inputs {
  for (let k = 0; k < 500; k++) {
    const v = drawInputs(d, seededRandom(SEED + k));
    if (checkStep(step, v).status === 'equal' && checkStep(step, v, true).status === 'differ')
      return v;
  }
  throw new Error(`no inputs found where the slide version of ${d.id}/${step.id} fails`);
}

/** A phone, held upright, with touch. */
const PHONE = {
  viewport: { width: 390, height: 844 },
  hasTouch: true,
  isMobile: true,
  waitFor: 'html[data-ready="true"]',
};

describeInBrowser('lecture page', () => {
  expectCleanPages();

  it('on a phone the contents start folded, and fold again when a link in them is tapped', async () => {
    const app = await openApp('', PHONE);
    const page = app.page;
    const details = page.locator('.toc-details');
    expect(await details.evaluate((d: HTMLDetailsElement) => d.open)).toBe(false);
    await page.locator('.toc summary').tap();
    expect(await details.evaluate((d: HTMLDetailsElement) => d.open)).toBe(true);
    const target = sections[1]!;
    await page.locator(`.toc a[href="#${target.id}"]`).tap();
    expect(await details.evaluate((d: HTMLDetailsElement) => d.open)).toBe(false);
    expect(new URL(page.url()).hash).toBe(`#${target.id}`);
    // The section it names is on screen, its heading near the top.
    const top = await pageStill(page, `[id="${target.id}"]`);
    expect(top).toBeGreaterThanOrEqual(-2);
    expect(top).toBeLessThan(100);
  });

  it('on a phone, deep in the page, a “Contents” link in the corner leads back to the contents, open', async () => {
    const app = await openApp(`#${sections[sections.length - 1]!.id}`, PHONE);
    const page = app.page;
    const back = page.locator('a.to-contents');
    await expect.poll(() => back.isVisible()).toBe(true);
    // Out of the way while the reader types in a box (on a phone the keyboard lifts it over them).
    const field = page.locator('[data-derivation] input').last();
    await field.focus();
    expect(await back.isVisible()).toBe(false);
    await field.blur();
    expect(await back.isVisible()).toBe(true);
    // In the corner, inside the screen, big enough to tap.
    const box = (await back.boundingBox())!;
    expect(box.x + box.width).toBeLessThanOrEqual(390);
    expect(box.y + box.height).toBeLessThanOrEqual(844);
    expect(box.height).toBeGreaterThanOrEqual(44);
    await back.tap();
    expect(new URL(page.url()).hash).toBe('#contents');
    // It lands on the contents. Under load the browser's own smooth scroll to the fragment used to
    // end 26 to 1,581 px away (reproduced with the CPU slowed 6×); the link now jumps at once
    // (contents.ts), and the page lands again while its height changes (main.ts landOnHash).
    await expect
      .poll(async () => Math.abs(await pageStill(page, '#contents')), { timeout: 20_000 })
      .toBeLessThanOrEqual(2);
    expect(await page.locator('.toc-details').evaluate((d: HTMLDetailsElement) => d.open)).toBe(
      true,
    );
    await expect.poll(() => back.isVisible()).toBe(false); // the contents are on screen
    // A link in them takes the reader on, and the corner link comes back.
    await page.locator(`.toc a[href="#${sections[2]!.id}"]`).tap();
    await pageStill(page, `[id="${sections[2]!.id}"]`);
    await expect.poll(() => back.isVisible()).toBe(true);
  });

  it('#arcball (a scene id, as ?embed= takes it) lands on its frame; on a wide screen there is no corner link', async () => {
    // Wide: 1500 px and up, where the contents sit beside the lecture (main.css).
    const app = await openApp('#arcball', {
      waitFor: 'html[data-ready="true"]',
      viewport: { width: 1600, height: 900 },
    });
    const top = await pageStill(app.page, '#scene-arcball');
    expect(Math.abs(top)).toBeLessThanOrEqual(4);
    // The contents sit beside the lecture, so the link back to them never shows.
    expect(await app.page.locator('a.to-contents').isVisible()).toBe(false);
    expect(await app.page.locator('nav.toc').isVisible()).toBe(true);
    // The contents mark the section being read, one at a time, and follow the reader.
    const marked = () =>
      app.page.evaluate(() =>
        Array.from(document.querySelectorAll('.toc [aria-current="location"]'), (a) =>
          a.getAttribute('href'),
        ),
      );
    const arcballSection = sections.find((s) => s.scene?.id === 'arcball')!;
    await expect.poll(marked).toEqual([`#${arcballSection.id}`]);
    // Three screens up (a wheel, as a reader scrolls: it also ends the landing on #arcball).
    await app.page.mouse.move(640, 450);
    await app.page.mouse.wheel(0, -2700);
    await pageStill(app.page);
    const crossing = await app.page.evaluate(() => {
      const line = innerHeight * 0.3;
      const hit = Array.from(document.querySelectorAll<HTMLElement>('[data-section]')).find((s) => {
        const r = s.getBoundingClientRect();
        return r.top <= line && r.bottom > line;
      });
      return hit?.id ?? '';
    });
    expect(crossing).not.toBe(arcballSection.id);
    await expect.poll(marked).toEqual([`#${crossing}`]);
  });

  it('writes the slide title “Extending to 3-D” with its hyphen: no “3−D” in the text, the labels or the content kept for later', async () => {
    const app = await openApp('', { waitFor: 'html[data-ready="true"]' });
    const { minus, hyphen } = await app.page.evaluate(() => {
      const minus: string[] = [];
      let hyphen = 0;
      const walk = (n: Node) => {
        // Text nodes include <noscript> content kept out of the DOM until it is shown (deferred).
        if (n instanceof Text) {
          if (n.data.includes('3\u2212D')) minus.push(n.data.trim().slice(0, 80));
          if (n.data.includes('Extending to 3-D')) hyphen++;
        }
        if (n instanceof Element)
          for (const a of n.attributes)
            if (a.value.includes('3\u2212D')) minus.push(`${a.name}="${a.value.slice(0, 80)}"`);
        for (const c of n.childNodes) walk(c);
      };
      walk(document.documentElement);
      return { minus, hyphen };
    });
    expect(minus).toEqual([]);
    expect(hyphen).toBeGreaterThan(0);
    expect(await app.page.locator('body').innerText()).toContain('“Extending to 3-D”');
    expect(app.errors).toEqual([]);
  });

  it('a deep link to a step opens its derivation at that step', async () => {
    const step = longest.steps[2];
    const app = await openApp(`#${longest.id}-${step.id}`, { waitFor: 'html[data-ready="true"]' });
    expect(await panelState(app, longest.id)).toEqual({
      current: 2,
      shown: 3,
      hash: `#${longest.id}-${step.id}`,
    });
    const box = await app.page.locator(`[id="${longest.id}-${step.id}"]`).boundingBox();
    expect(box && box.y >= -1 && box.y < 900).toBe(true);
  });

  it('steps with → ← and space, the URL following', async () => {
    const app = await openApp(`#${longest.id}`, { waitFor: 'html[data-ready="true"]' });
    await app.page.focus(`[id="${longest.id}"] ol.steps`);
    await app.page.keyboard.press('ArrowRight');
    await app.page.keyboard.press('ArrowRight');
    expect(await panelState(app, longest.id)).toEqual({
      current: 2,
      shown: 3,
      hash: `#${longest.id}-${longest.steps[2].id}`,
    });
    await app.page.keyboard.press('ArrowLeft');
    expect((await panelState(app, longest.id)).current).toBe(1);
    await app.page.keyboard.press(' ');
    expect((await panelState(app, longest.id)).current).toBe(2);
    const all = app.page.locator(`[id="${longest.id}"] [data-action="all"]`);
    expect(await all.innerText()).toBe('Show all');
    await all.click();
    expect((await panelState(app, longest.id)).shown).toBe(longest.steps.length);
    // At the end the button says why it is off, instead of only greying out.
    expect(await all.innerText()).toBe('All shown');
    expect(await all.getAttribute('aria-disabled')).toBe('true');
    await app.page.click(`[id="${longest.id}"] [data-action="reset"]`);
    expect(await panelState(app, longest.id)).toMatchObject({ current: 0, shown: 1 });
    expect(await all.innerText()).toBe('Show all');
  });

  it('Reset after Show all keeps the reader’s place: the pressed button stays where it was on screen', async () => {
    const app = await openApp('#matrix-to-quaternion', { waitFor: 'html[data-ready="true"]' });
    const panel = app.page.locator('[id="matrix-to-quaternion"]');
    await panel.locator('[data-action="all"]').click();
    const reset = panel.locator('[data-action="reset"]');
    await reset.scrollIntoViewIfNeeded();
    const top = () => reset.evaluate((b) => b.getBoundingClientRect().top);
    const before = await top();
    await reset.click();
    expect(await panelState(app, 'matrix-to-quaternion')).toMatchObject({ current: 0, shown: 1 });
    // Without the correction the button went 1,962 px up, off the screen.
    expect(Math.abs((await top()) - before)).toBeLessThanOrEqual(2);
  });

  it('shows live checks passing, and the slide version of an erratum failing', async () => {
    expect(withErratum).toBeDefined();
    const { d, step } = withErratum!;
    const app = await openApp(`#${d.id}-${step.id}`, { waitFor: 'html[data-ready="true"]' });
    const values = inputsWhereSlideFails(d, step);
    for (const [name, x] of Object.entries(values)) {
      const field = app.page.locator(`[id="${d.id}"] input[name="${name}"]`);
      if ((await field.count()) > 0) await field.fill(String(x));
    }
    await app.page.locator(`[id="${d.id}"] input`).last().dispatchEvent('change');
    const li = app.page.locator(`[id="${d.id}-${step.id}"]`);
    expect(await li.locator('.check').getAttribute('class')).toContain('check-equal');
    expect(await li.locator('.erratum').innerText()).toContain(`Erratum ${step.erratum!.number}`);
    await li.locator('[data-action="slide-version"]').click();
    expect(await li.locator('.check').getAttribute('class')).toContain('check-differ');
    expect(await li.locator('.check').innerText()).toContain('fails its check');
    expect(await li.locator('.step-tex[data-version="slide"]').isVisible()).toBe(true);
    expect(await li.locator('.step-tex[data-version="correct"]').isVisible()).toBe(false);
    const [lhs, rhs] = await li.locator('.check output').allInnerTexts();
    expect(lhs).not.toBe(rhs);
  });

  it('"What about Theta?": atan2 is the correct version, and the checks agree with the mathematics', async () => {
    const app = await openApp('#what-about-theta', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    const panel = page.locator('[id="what-about-theta"]');
    await panel.locator('[data-action="all"]').click();
    const statusOf = async (step: string) =>
      (
        (await page
          .locator(`[id="what-about-theta-${step}"] [data-check]`)
          .getAttribute('class')) ?? ''
      ).replace('check ', '');
    const toggle = (step: string) =>
      page.locator(`[id="what-about-theta-${step}"] [data-action="slide-version"]`).click();
    // The first values have a1 < 0 and a3 < 0: every correct step passes (none is skipped for a3 > 0).
    expect(
      Number(await page.locator('[id="what-about-theta--input-a1"]').inputValue()),
    ).toBeLessThan(0);
    const ids = derivations.find((d) => d.id === 'what-about-theta')!.steps.map((st) => st.id);
    for (const id of ids) expect(await statusOf(id), id).toBe('check-equal');
    expect(
      await page
        .locator('[id="what-about-theta-start"] .step-tex[data-version="correct"]')
        .innerText(),
    ).toContain('atan2');
    // The slide's arctan fails at the first line and at the last, where it loses π.
    await toggle('start');
    await toggle('sum');
    expect(await statusOf('start')).toBe('check-differ');
    expect(await statusOf('sum')).toBe('check-differ');
    expect(
      await page.locator('[id="what-about-theta-sum"] .why:not([hidden])').innerText(),
    ).toContain('arctan');
    const [lhs, rhs] = (
      await page.locator('[id="what-about-theta-sum"] .check output').allInnerTexts()
    ).map((t) => Number(t.replace('−', '-')));
    expect(Math.abs(Math.abs(lhs! - rhs!) - Math.PI)).toBeLessThan(1e-3);
    // Where every a > 0, the slide is right, and its version passes.
    for (const [name, x] of Object.entries({ a1: 1, b1: 0.5, a2: 1, b2: 0.25 }))
      await page.locator(`[id="what-about-theta--input-${name}"]`).fill(String(x));
    expect(await statusOf('start')).toBe('check-equal');
    expect(await statusOf('sum')).toBe('check-equal');
  });

  it('matrix to quaternion: each caption matches its own version, and every formula fits at 1280 px', async () => {
    const app = await openApp('#matrix-to-quaternion', { waitFor: 'html[data-ready="true"]' });
    const page = app.page;
    const caption = (id: string) =>
      page.locator(`[id="matrix-to-quaternion-${id}"] .why:not([hidden])`).innerText();
    await page.locator('[id="matrix-to-quaternion"] [data-action="all"]').click();
    expect(await caption('x')).toContain('4w');
    for (const id of ['x', 'y', 'z']) {
      await page.locator(`[id="matrix-to-quaternion-${id}"] [data-action="slide-version"]`).click();
      const text = await caption(id);
      expect(text, id).toContain('2w');
      expect(text, id).not.toContain('4w');
      expect(
        await page
          .locator(`[id="matrix-to-quaternion-${id}"] [data-version="slide"].step-tex`)
          .innerText(),
      ).toContain('2w');
    }
    await page.locator('[id="matrix-to-quaternion-x"] [data-action="slide-version"]').click();
    expect(await caption('x')).toContain('4w');
    // Every formula on the page, every step and both versions shown: it fits, or shows the scroll cue.
    await page.evaluate(() => {
      document.querySelectorAll<HTMLButtonElement>('[data-action="all"]').forEach((b) => b.click());
      document
        .querySelectorAll('.step-tex[data-version]')
        .forEach((e) => e.removeAttribute('hidden'));
    });
    await pageStill(page); // laid out, and the overflow watcher has marked what scrolls
    const wide = await page.evaluate(() =>
      Array.from(document.querySelectorAll<HTMLElement>('.formula, .step-tex'))
        .filter((e) => e.scrollWidth > e.clientWidth + 1)
        .map((e) => ({
          id: e.closest('[id]')?.id ?? '',
          cue: /scrolls sideways/.test(e.getAttribute('aria-label') ?? ''),
        })),
    );
    for (const w of wide) expect(w.cue, w.id).toBe(true);
    expect(wide.map((w) => w.id)).not.toContain('matrix-to-quaternion-robust');
  });

  it('a check of two matrices prints each as a matrix; a failing slide version says where its sides differ', async () => {
    const app = await openApp('#matrix-to-quaternion-matrix', {
      waitFor: 'html[data-ready="true"]',
    });
    const page = app.page;
    /** Types the values into panel d's fields, as a reader would, and applies them. */
    const enter = async (d: Derivation, v: Inputs): Promise<void> => {
      for (const [name, x] of Object.entries(v))
        await page.locator(`[id="${d.id}"] input[name="${name}"]`).fill(String(x));
      await page.locator(`[id="${d.id}"] input`).last().dispatchEvent('change');
    };
    const m2q = derivations.find((d) => d.id === 'matrix-to-quaternion')!;
    const v = drawInputs(m2q, seededRandom(SEED));
    await enter(m2q, v);
    const expected = checkStep(m2q.steps[0]!, v, false, m2q.components);
    if (expected.status !== 'equal' || !expected.matrix) throw new Error('R = R should pass');
    const cells = await page
      .locator('[id="matrix-to-quaternion-matrix"] .check-matrix')
      .evaluateAll((ms) => ms.map((m) => Array.from(m.children, (c) => c.firstChild?.textContent)));
    expect(cells).toEqual([expected.matrix.lhs, expected.matrix.rhs]); // 4×4 a side, by rows
    expect(cells[0]).toHaveLength(16);
    // The slide's sign slip in the vector product: the line names the component that comes out wrong.
    const { d, step } = erratumSteps.find(
      (e) => e.d.id === 'vector-multiplication' && e.step.id === 'simplify',
    )!;
    const w = inputsWhereSlideFails(d, step);
    await enter(d, w);
    await page.locator(`[id="${d.id}"] [data-action="all"]`).click();
    const li = page.locator(`[id="${d.id}-${step.id}"]`);
    await li.locator('[data-action="slide-version"]').click();
    const slide = checkStep(step, w, true, d.components);
    if (slide.status !== 'differ') throw new Error('the slide version should fail');
    expect(slide.where).toMatch(/^ in [wxyz]/);
    expect(await li.locator('.check').innerText()).toContain(`fails its check${slide.where}`);
  });

  describe('the page as loaded (one page; the last test shows every step)', () => {
    const loaded = sharedApp('', { waitFor: 'html[data-ready="true"]' });

    it('has a section for every registry entry, with its scene frame and derivation panels', async () => {
      const app = loaded();
      const present = await app.page.evaluate(() => ({
        sections: Array.from(
          document.querySelectorAll<HTMLElement>('[data-section]'),
          (e) => e.dataset.section,
        ),
        scenes: Array.from(
          document.querySelectorAll<HTMLElement>('[data-scene]'),
          (e) => e.dataset.scene,
        ),
        panels: Array.from(
          document.querySelectorAll<HTMLElement>('[data-derivation].enhanced'),
          (e) => e.dataset.derivation,
        ),
        toc: Array.from(document.querySelectorAll<HTMLAnchorElement>('.toc a'), (a) =>
          a.getAttribute('href'),
        ),
      }));
      expect(present.sections).toEqual(sections.map((s) => s.id));
      for (const s of sections) {
        expect(present.toc).toContain(`#${s.id}`);
        if (s.scene) expect(present.scenes).toContain(s.scene.id);
        for (const d of s.derivations)
          if (derivations.some((x) => x.id === d)) expect(present.panels).toContain(d);
      }
      // As built (before the scenes mount): each frame names its scene and says what the scene is about.
      const built = await app.page.evaluate(async () => {
        const doc = new DOMParser().parseFromString(
          await (await fetch(location.href)).text(),
          'text/html',
        );
        return Array.from(doc.querySelectorAll('figure.scene-frame'), (f) => ({
          caption: f.querySelector('figcaption')?.textContent ?? '',
          placeholder: f.querySelector('.scene-placeholder')?.textContent ?? '',
        }));
      });
      const framed = sections.flatMap((s) => (s.scene ? [s.scene] : []));
      expect(built.length).toBe(framed.length);
      built.forEach((frame, k) => {
        expect(frame.caption).toMatch(/^Scene: \S/);
        expect(frame.placeholder).toBe(framed[k]!.about);
        expect(frame.placeholder).not.toMatch(/will live/);
      });
    });

    it('every passing check shows both sides equal', async () => {
      const app = loaded();
      await openEveryStep(app.page);
      const checks = await app.page.evaluate(() =>
        Array.from(document.querySelectorAll('.check-equal'), (c) =>
          Array.from(c.querySelectorAll('output'), (o) => o.textContent),
        ),
      );
      expect(checks.length).toBeGreaterThan(0);
      for (const [l, r] of checks) expect(l).toBe(r);
      expect(await app.page.locator('.check-differ').count()).toBe(0);
    });

    it('no page text or label holds a TeX command outside KaTeX output (slide titles read as text)', async () => {
      const app = loaded();
      await openEveryStep(app.page);
      const found = await app.page.evaluate(() => {
        const command = /\\[A-Za-z]+/;
        const hits: string[] = [];
        const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) {
          const parent = n.parentElement;
          // A <noscript> holds deferred markup (a lesson's feedback), parsed when first shown.
          if (!parent || parent.closest('.katex, script, style, noscript')) continue;
          if (command.test(n.textContent ?? '')) hits.push(`${parent.tagName}: ${n.textContent}`);
        }
        for (const el of document.querySelectorAll('[aria-label], [title]')) {
          if (el.closest('.katex')) continue;
          for (const name of ['aria-label', 'title']) {
            const value = el.getAttribute(name) ?? '';
            if (command.test(value)) hits.push(`${el.tagName}[${name}]: ${value}`);
          }
        }
        return {
          hits,
          slides: document.querySelector('#proof-in-a-basis .slides')?.textContent ?? '',
          from: document.querySelector('[id="action-on-v"] .from-slide')?.textContent ?? '',
        };
      });
      expect(found.hits).toEqual([]);
      expect(found.slides).toContain('“Action on v⃗”, “Action on w⃗”');
      expect(found.from).toBe('From the slide “Action on v⃗”');
    });

    it('on paper every step of every derivation shows, each with its correct formula', async () => {
      const page = loaded().page;
      expect(await openEveryStep(page)).toBe(0); // the tests above opened them, as printing does
      await page.emulateMedia({ media: 'print' });
      const printed = await page.evaluate(() =>
        Array.from(document.querySelectorAll<HTMLElement>('.derivation li.step'))
          .filter((li) => {
            const correct = li.querySelector('.step-tex[data-version="correct"]');
            return (correct?.getBoundingClientRect().height ?? 0) > 0;
          })
          .map((li) => li.id),
      );
      await page.emulateMedia({ media: 'screen' });
      const every = derivations.flatMap((d) => d.steps.map((s) => `${d.id}-${s.id}`));
      expect(printed.sort()).toEqual(every.sort());
    });

    it('opens the section of every scene with a checkpoint, and a self-test ending each part; #predict-<id> and #quiz-<part> land on them', async () => {
      const page = loaded().page;
      const found = await page.evaluate(() => ({
        predict: Array.from(
          document.querySelectorAll<HTMLElement>('[data-predict]'),
          (el) =>
            el.previousElementSibling?.matches('.section-head') &&
            el
              .closest('[data-section]')!
              .querySelector('figure.scene-frame')!
              .getAttribute('data-scene'),
        ),
        quiz: Array.from(document.querySelectorAll<HTMLElement>('[data-quiz]'), (el) => [
          el.dataset.quiz,
          el.parentElement?.id,
          el.nextElementSibling,
        ]),
      }));
      expect(found.predict).toEqual(checkpoints.map((c) => c.scene));
      expect(found.quiz).toEqual(selfTests.map((t) => [t.part, `part-${t.part}`, null]));
      for (const hash of ['#predict-arcball-double', '#quiz-operations']) {
        await page.evaluate((h) => (location.hash = h), hash);
        await page.waitForFunction((h) => {
          const top = document.getElementById(h.slice(1))!.getBoundingClientRect().top;
          return top > -2 && top < 40; // at the top, past its scroll margin
        }, hash);
      }
    });

    it('every 4-tuple a check prints names its order: (x, y, z, w) for L(q) and R(q⁻¹), (w, x, y, z) for the lemmas', async () => {
      const app = loaded();
      const page = app.page;
      // The text each check prints: the left side's name ("qp", "p′ = (sq)p(sq)⁻¹"), then the order.
      const seen = (selector: string) => page.locator(selector).first().textContent();
      expect(await seen('[id="left-multiplication-sums"] [data-check]')).toMatch(
        /passes: qp \(x, y, z, w\) =\s\(/,
      );
      expect(await seen('[id="full-action"] li.step [data-check]')).toMatch(
        /passes: qpq⁻¹ \(x, y, z, w\) =\s\(/,
      );
      expect(await seen('[id="lemma-2"] li.step [data-check]')).toMatch(
        /passes: p′ = \(sq\)p\(sq\)⁻¹ \(w, x, y, z\) =\s\(/,
      );
      await page.evaluate(() =>
        document
          .querySelectorAll<HTMLButtonElement>('[data-action="all"]')
          .forEach((b) => b.click()),
      );
      const unnamed = await page.evaluate(() =>
        Array.from(document.querySelectorAll<HTMLElement>('.check'))
          .filter((c) => {
            const out = c.querySelector('output.lhs')?.textContent ?? '';
            return /^\([^,()]+(, [^,()]+){3}\)$/.test(out) && !c.querySelector('.check-order');
          })
          .map((c) => c.closest('li.step')?.id ?? ''),
      );
      expect(unnamed).toEqual([]);
    });
  });
});
