// The whole deck with a clicker alone, at 1920×1080 and 1024×768: PageDown from the first slide to the
// last, and at every press the slide fits its 16:9 stage with nothing scrolled or cut off, its scene
// is in full view once it has mounted, the room's type is at least 60% of the slide's prose, no
// field cuts off its value and no formula runs past its box. Then axe on a slide, a slide's scene
// start and Reset, and Esc back to the same place in the article.
import { mkdir, writeFile } from 'node:fs/promises';
import { expect, it } from 'vitest';
import { sections } from '../../src/lecture/sections';
import { describeInBrowser, openApp, runAxe, saveScreenshot } from './harness';
import { readPdf, squeezed } from './pdf-pages';

/** What a press shows, and everything on it that does not fit. */
async function slideReport(page: import('playwright-core').Page) {
  return page.evaluate(() => {
    const stage = document.querySelector<HTMLElement>('.lecture-section.presenting')!;
    const box = stage.getBoundingClientRect();
    const shown = (e: Element) =>
      e.getClientRects().length > 0 &&
      getComputedStyle(e).visibility !== 'hidden' &&
      // Not what the page clips by design: MathML for screen readers, the glyph paths inside a
      // KaTeX svg (their boxes are the svg's whole viewBox), a picture's labels (clipped to it),
      // a closed fold's body (laid out, never shown).
      !e.closest(
        '.katex-mathml, .visually-hidden, .katex svg > *, .scene-viewport > :not(.scene-canvas), details:not([open]) > :not(summary)',
      );
    const name = (e: Element) => `${e.tagName.toLowerCase()}.${[...e.classList].join('.')}`;
    const problems: string[] = [];
    if (stage.scrollHeight > stage.clientHeight + 2 || stage.scrollWidth > stage.clientWidth + 2)
      problems.push(`the stage scrolls: ${stage.scrollWidth}×${stage.scrollHeight}`);
    const all = [...stage.querySelectorAll('*')].filter(shown);
    for (const e of all) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) continue;
      if (
        r.bottom > box.bottom + 2 ||
        r.right > box.right + 2 ||
        r.left < box.left - 2 ||
        r.top < box.top - 2
      )
        problems.push(`off the slide: ${name(e)}`);
    }
    // Inside the window too (a letterboxed slide sits within it).
    if (box.bottom > innerHeight + 1 || box.right > innerWidth + 1)
      problems.push(`the slide is larger than the window`);
    for (const f of stage.querySelectorAll<HTMLElement>('.formula, .step-tex')) {
      const drawn = f.querySelector('.katex-html');
      if (!drawn || !shown(f)) continue;
      const range = document.createRange();
      range.selectNodeContents(drawn);
      if (range.getBoundingClientRect().width > f.getBoundingClientRect().width + 2)
        problems.push(`a formula runs past its box: ${f.closest('[id]')?.id}`);
    }
    for (const i of stage.querySelectorAll<HTMLInputElement>(
      'input:not([type="range"]):not([type="checkbox"]):not([type="radio"])',
    ))
      if (shown(i) && i.scrollWidth > i.clientWidth + 1)
        problems.push(`a field cuts off "${i.value}": ${i.id || i.name}`);
    const px = (e: Element) => parseFloat(getComputedStyle(e).fontSize);
    const prose = px(stage.querySelector(':scope > .slide-lead')!);
    const room =
      '.scene-readout, .picture-label, .scene-controls label, .scene-controls input, .scene-controls select, .scene-controls button, .input-field input, .edge-values button, .derivation-head h4, .step-head, .check, [data-predict] .choice label';
    for (const e of stage.querySelectorAll(room))
      if (shown(e) && px(e) < 0.6 * prose - 0.01)
        problems.push(`small type: ${name(e)} ${px(e).toFixed(1)} px against ${prose} px`);
    const frame = stage.querySelector<HTMLElement>(':scope > figure.scene-frame');
    const picture = frame && shown(frame) ? frame.querySelector('.scene-viewport') : null;
    let scene: string | undefined;
    if (picture) {
      const r = picture.getBoundingClientRect();
      scene = frame!.id.replace(/^scene-/, ''); // __sceneStats' key: a repeated scene's is 'action--<section>'
      if (r.top < box.top - 1 || r.bottom > box.bottom + 1 || r.height < 100)
        problems.push(
          `the scene is not in full view: ${Math.round(r.top)}–${Math.round(r.bottom)}`,
        );
    }
    return {
      place: `${document.querySelector('.presenter-position')?.textContent} ${location.hash}`,
      scene,
      problems,
    };
  });
}

/** Two frames, so a slide's fit after a scene mounted (a ResizeObserver's) has run. */
const settled = (page: import('playwright-core').Page) =>
  page.evaluate(
    () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
  );

describeInBrowser('presenter deck', { timeout: 300_000 }, () => {
  for (const viewport of [
    { width: 1920, height: 1080 },
    { width: 1024, height: 768 },
  ])
    it(`every press of the deck fits the screen at ${viewport.width}×${viewport.height}`, async () => {
      const app = await openApp(`?present#${sections[0].id}`, {
        viewport,
        waitFor: 'html[data-ready="true"]',
      });
      const page = app.page;
      const seen = new Set<string>();
      const problems: string[] = [];
      let place = '';
      for (let press = 0; press < 400; press++) {
        const report = await slideReport(page);
        if (report.scene) {
          // The scene's slide: once its scene has mounted, its picture must be in full view.
          await page.waitForFunction(
            (id) => window.__sceneStats?.scenes[id]?.state === 'mounted',
            report.scene,
          );
          await settled(page);
        }
        const now = await slideReport(page);
        problems.push(...now.problems.map((p) => `${now.place}: ${p}`));
        seen.add(now.place.split(' ')[1]!);
        if (now.place === place) break;
        place = now.place;
        await page.keyboard.press('PageDown');
      }
      expect(problems).toEqual([]);
      // It went all the way: to the last slide, through every section.
      expect(place).toMatch(/^Slide (\d+)\/\1\b/);
      for (const s of sections)
        expect(await page.locator(`#${s.id}[data-slide]`).count(), s.id).toBeLessThanOrEqual(1);
      expect(app.errors).toEqual([]);
    });

  it('a slide has no axe violations, its scene starts where the registry says and Reset returns there, and Esc lands on the same place in the article', async () => {
    const app = await openApp('?present#scene-gimbal-lock', {
      viewport: { width: 1920, height: 1080 },
      waitFor: 'html[data-ready="true"]',
    });
    const page = app.page;
    const pitch = page
      .locator('#scene-gimbal-lock .scene-angle', { hasText: 'Pitch' })
      .locator('input[type=range]');
    const degrees = async () => Number(await pitch.inputValue());
    // The registry starts this slide's gimbal at pitch 85°, one drag from the lock.
    await expect.poll(degrees).toBeCloseTo(85, 6);
    await saveScreenshot(page, 'presenter-slide-gimbal-1920');
    expect(await runAxe(page, { include: '.lecture-section.presenting' })).toEqual([]);
    await page.locator('#scene-gimbal-lock .scene-viewport').focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await expect.poll(degrees).not.toBeCloseTo(85, 6);
    await page.locator('[data-present="reset"]').click();
    await expect.poll(degrees).toBeCloseTo(85, 6);
    await page.keyboard.press('Escape');
    // The scene's frame, at the top of the window, in the article again.
    await expect
      .poll(() =>
        page.evaluate(() =>
          Math.round(document.getElementById('scene-gimbal-lock')!.getBoundingClientRect().top),
        ),
      )
      .toBeLessThanOrEqual(20);
    expect(new URL(page.url()).hash).toBe('#scene-gimbal-lock');
    expect(app.errors).toEqual([]);
  });

  it('every scene slide has Reset scene, back to its first state; a slide shown again keeps its scene as it was left', async () => {
    const app = await openApp('?present#scene-cardan-orders', {
      viewport: { width: 1280, height: 720 },
      waitFor: 'html[data-ready="true"]',
    });
    const page = app.page;
    const reset = page.locator('[data-present="reset"]');
    const readout = page.locator('#scene-cardan-orders .scene-readout').first();
    await page.waitForFunction(
      () => window.__sceneStats?.scenes['cardan-orders']?.state === 'mounted',
    );
    const first = await readout.innerText();
    expect(await reset.isVisible()).toBe(true);
    await page.locator('#scene-cardan-orders .scene-buttons button').nth(1).click();
    await expect.poll(() => readout.innerText()).not.toBe(first);
    const changed = await readout.innerText();
    // Away and back: as it was left.
    await page.keyboard.press('PageDown');
    await page.keyboard.press('PageUp');
    await expect.poll(() => page.evaluate(() => location.hash)).toBe('#cardan-angles');
    expect(await readout.innerText()).toBe(changed);
    await reset.click();
    await expect.poll(() => readout.innerText()).toBe(first);
    // A slide without a scene has no Reset: the poll before it (back onto it shows its answer).
    await page.keyboard.press('PageUp');
    expect(await page.locator('.lecture-section.presenting').getAttribute('data-slide')).toBe(
      'poll',
    );
    expect(await reset.isVisible()).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it('Print the deck gives one 16:9 page per slide, each with its title, and each scene slide with its picture', async () => {
    const app = await openApp('?present#scene-gimbal-lock', {
      viewport: { width: 1280, height: 720 },
      waitFor: 'html[data-ready="true"]',
    });
    const page = app.page;
    const slideCount = Number(
      (await page.locator('.presenter-position').innerText()).match(/\/(\d+)/)![1],
    );
    const webglScenes = await page.evaluate(
      () =>
        [...document.querySelectorAll('[data-section] > figure.scene-frame')].filter((f) =>
          [
            'gimbal-lock',
            'cardan-orders',
            'keyframe-interpolation',
            'great-circle',
            'action',
            'q-and-minus-q',
            'belt-trick',
            'rotation-ball',
            'quaternion-matrix',
            'conventions',
            'hypersphere',
            'interpolation',
            'arcball',
          ].includes((f as HTMLElement).dataset.scene ?? ''),
        ).length,
    );
    // The print dialog is the browser's: here page.pdf() prints, as the dialog would.
    await page.evaluate(() => {
      window.print = () => undefined;
    });
    await page.locator('[data-present="print"]').click();
    await page.waitForSelector('html[data-deck-print="ready"]', { timeout: 120_000 });
    const pdf = await page.pdf({ preferCSSPageSize: true });
    await mkdir('test-results', { recursive: true });
    await writeFile('test-results/deck.pdf', pdf);
    const pages = await readPdf(new Uint8Array(pdf), 200);
    expect(pages.length).toBe(slideCount);
    // Each section's title is printed; every webgl scene's slide holds its picture.
    for (const s of sections)
      expect(pages.some((p) => p.text.includes(squeezed(s.title.replace(/\$/g, ''))))).toBe(true);
    const pictured = pages.filter((p) => p.pictures.some((x) => x.colours > 8));
    expect(pictured.length).toBe(webglScenes);
    // The deck is back where it was, on screen.
    expect(new URL(page.url()).hash).toBe('#euler-angles');
    expect(app.errors).toEqual([]);
  });
});
