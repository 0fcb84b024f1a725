// The part-2 scenes in Chromium: the complex plane (drag and keys, checked against src/math), the
// three-vs-four expansion and table, and the quaternion calculator (bad input, zero inverse, URL
// round trip). Each renders alone in embed mode, at 360 px, in both themes, with no console errors.
import { expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import * as C from '../../src/math/complex';
import * as Q from '../../src/math/quaternion';
import { cartesianText } from '../../src/scenes/complex-plane/logic';
import { formatQuatValue } from '../../src/scenes/quaternion-calculator/logic';
import { parseInput } from '../../src/widgets/numbers';
import { describeInBrowser, openApp, runAxe, type AppPage, type OpenOptions } from './harness';
import { overlappingPairs, saveScreenshot, SCENES } from './scenes-support';

const IDS = ['complex-plane', 'three-vs-four', 'quaternion-calculator'] as const;
const BAD_TEXT = /NaN|Infinity|undefined/;

/** Waits until scene `id` is mounted in its frame. */
async function mounted(page: Page, id: string): Promise<void> {
  await page.locator(`#scene-${id}`).scrollIntoViewIfNeeded();
  await page.waitForSelector(`#scene-${id}.scene-mounted`, { timeout: 30_000 });
}

/** The complex-plane point the frame reports (data-p1 / data-p2). */
async function pointOf(page: Page, name: 'p1' | 'p2'): Promise<C.Complex> {
  const text = await page.locator('#scene-complex-plane').getAttribute(`data-${name}`);
  const [re, im] = (text ?? '').split(',').map(Number);
  return C.complex(re ?? NaN, im ?? NaN);
}

/**
 * The page's visible text, without the fields' own error messages (which name what the reader
 * typed, e.g. "NaN is “not a number”"): what is left must never show NaN, Infinity or undefined.
 */
const shownText = (page: Page): Promise<string> =>
  page.evaluate(() => {
    let text = document.body.innerText;
    for (const e of document.querySelectorAll<HTMLElement>('.calc-error'))
      if (e.innerText) text = text.replace(e.innerText, '');
    return text;
  });

/** What the one parser (parseInput, the derivation panels' own) says about `text` ('' if nothing). */
const parserMessage = (text: string): string => {
  const parsed = parseInput(text);
  return parsed.ok ? '' : parsed.message;
};

const productReadout = (page: Page) => page.locator('#scene-complex-plane .cp-product').innerText();

describeInBrowser('part-2 scenes', () => {
  let app: AppPage | undefined;
  const open = async (path: string, options: OpenOptions = {}) => {
    await app?.close();
    app = await openApp(path, options);
    return app.page;
  };
  const done = async () => {
    const errors = app?.errors ?? [];
    await app?.close();
    app = undefined;
    expect(errors).toEqual([]);
  };

  it('complex plane: the θ₁, θ₂, θ₃ labels and the axis numbers do not overlap, at 1280 and 375 px', async () => {
    for (const width of [1280, 375]) {
      const page = await open('?embed=complex-plane', { viewport: { width, height: 900 } });
      await mounted(page, 'complex-plane');
      // Every pair among the θ labels and the axis numbers that involves a θ label.
      const { count, pairs } = await overlappingPairs(
        page,
        '#scene-complex-plane :is(.cp-arc-label, .cp-tick)',
      );
      expect(count).toBeGreaterThan(3);
      expect(
        pairs.filter((p) => p.includes('θ')),
        `at ${width} px`,
      ).toEqual([]);
      expect(await page.locator('#scene-complex-plane .cp-arc-label').allTextContents()).toEqual([
        'θ₁',
        'θ₂',
        'θ₃',
      ]);
      await done();
    }
  });

  it('while the page scrolls through any scene at 1280 px, its picture part never covers its controls', async () => {
    const page = await open('');
    const ids = await page.$$eval('figure.scene-frame', (fs) =>
      fs.map((f) => f.id.replace(/^scene-/, '')),
    );
    expect(ids.length).toBeGreaterThanOrEqual(13);
    for (const id of ids) {
      await mounted(page, id);
      // Layout reads after an instant scroll are synchronous: no frame is awaited, so a renderer
      // that is slow to paint (two test files share two cores) cannot stall the loop.
      const covered = await page.evaluate((frame) => {
        const f = document.querySelector<HTMLElement>(frame)!;
        const picture = f.querySelector<HTMLElement>('.scene-viewport')!;
        const parts = [...f.querySelectorAll<HTMLElement>('.scene-controls > *')];
        const hits: string[] = [];
        const top = f.getBoundingClientRect().top + window.scrollY;
        for (let y = top - 100; y < top + f.offsetHeight - 200; y += 150) {
          window.scrollTo({ top: y, behavior: 'instant' });
          const p = picture.getBoundingClientRect();
          for (const c of parts) {
            const r = c.getBoundingClientRect();
            if (
              r.height > 0 &&
              p.left < r.right &&
              r.left < p.right &&
              p.top < r.bottom &&
              r.top < p.bottom
            )
              hits.push(`${c.className || c.tagName} at scroll ${Math.round(y)}`);
          }
        }
        return hits;
      }, `#scene-${id}`);
      expect(covered, id).toEqual([]);
    }
    await done();
  });

  it('complex plane: dragging p1 updates the product readout, which matches src/math', async () => {
    const page = await open('?embed=complex-plane');
    await mounted(page, 'complex-plane');
    const before = await productReadout(page);
    const box = await page.locator('#scene-complex-plane .cp-handle-p1 .cp-knob').boundingBox();
    if (!box) throw new Error('no p1 handle');
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(x - 12 * i, y - 8 * i);
    await page.mouse.up();
    const p1 = await pointOf(page, 'p1');
    const p2 = await pointOf(page, 'p2');
    expect(p1.re).toBeLessThan(1.2 - 0.5); // moved left
    const after = await productReadout(page);
    expect(after).not.toBe(before);
    expect(after).toContain(`p₁p₂ = ${cartesianText(C.multiply(p1, p2))}`);
    expect(await page.locator('#scene-complex-plane .cp-p1').innerText()).toContain(
      cartesianText(p1),
    );
    await saveScreenshot(page, '#scene-complex-plane', 'ops-complex-plane-dragged');

    // Keyboard: focus p1, ArrowRight moves it 0.1; Shift+ArrowUp jumps to the next grid line.
    await page.locator('#scene-complex-plane .cp-handle-p1').focus();
    await page.keyboard.press('ArrowRight');
    const stepped = await pointOf(page, 'p1');
    expect(stepped.re).toBeCloseTo(Math.round((p1.re + 0.1) * 100) / 100, 9);
    await page.keyboard.press('Shift+ArrowUp');
    const snapped = await pointOf(page, 'p1');
    expect(Number.isInteger(snapped.im / 0.5)).toBe(true);
    expect(await productReadout(page)).toContain(cartesianText(C.multiply(snapped, p2)));
    await saveScreenshot(page, '#scene-complex-plane', 'ops-complex-plane-keyboard-focus');

    // Shift while dragging snaps to the grid; × i turns p1 by 90°; the conjugate shows p p* = r².
    await page.locator('#scene-complex-plane [data-action="p1-times-i"]').click();
    const turned = await pointOf(page, 'p1');
    expect(turned.re).toBeCloseTo(-snapped.im, 12);
    expect(turned.im).toBeCloseTo(snapped.re, 12);
    // Which constructions show is under "More controls": opened as a reader does.
    await page.locator('#scene-complex-plane').getByText('More controls', { exact: true }).click();
    await page.locator('#scene-complex-plane [data-toggle="conjugate"]').check();
    expect(await page.locator('#scene-complex-plane .cp-conj').innerText()).toMatch(
      /p₁p₁\* = [0-9.]+ \+ 0\.000i = r²/,
    );
    expect(await page.locator('#scene-complex-plane .cp-slide-note').innerText()).toMatch(/arctan/); // p1 is now left of the axis
    const handle = await page.locator('#scene-complex-plane .cp-handle-p2 .cp-knob').boundingBox();
    if (!handle) throw new Error('no p2 handle');
    await page.keyboard.down('Shift');
    await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await page.mouse.down();
    await page.mouse.move(handle.x + 23, handle.y + 17, { steps: 4 });
    await page.mouse.up();
    await page.keyboard.up('Shift');
    const p2Snapped = await pointOf(page, 'p2');
    expect(Number.isInteger(p2Snapped.re / 0.5) && Number.isInteger(p2Snapped.im / 0.5)).toBe(true);
    expect(await shownText(page)).not.toMatch(BAD_TEXT);
    await saveScreenshot(page, '#scene-complex-plane', 'ops-complex-plane-conjugate');
    // Inside the rim there is nothing to say; held on it, the scene says where and why.
    await page.locator('#scene-complex-plane .cp-handle-p1').focus();
    const limit = page.locator('#scene-complex-plane .cp-limit-note');
    expect(await limit.isVisible()).toBe(false);
    for (let i = 0; i < 30 && C.modulus(await pointOf(page, 'p1')) < 1.8 - 1e-9; i++)
      await page.keyboard.press('ArrowUp');
    expect(await limit.innerText()).toMatch(/^p₁ stops at modulus 1\.8, so that the product/);
    await done();
  });

  it('complex plane: a point dragged towards the grid’s edge stops at 1.8, and the picture says so beside it, at 1280 and 360 px', async () => {
    for (const width of [1280, 360]) {
      const page = await open('?embed=complex-plane', { viewport: { width, height: 900 } });
      await mounted(page, 'complex-plane');
      const frame = page.locator('#scene-complex-plane');
      // Under the picture, before anything stops: how far the points go, and why.
      expect(await frame.locator('.scene-hint').innerText()).toContain(
        'They go out to modulus 1.8 (the grid runs further), so that the product, up to 1.8² = 3.24 from 0, stays in the picture.',
      );
      const rimLabel = frame.locator('.cp-rim-label');
      expect(await rimLabel.isVisible()).toBe(false);
      // Drag p1 out along the real axis, past the grid's 3.
      const knob = (await frame.locator('.cp-handle-p1 .cp-knob').boundingBox())!;
      const three = (await frame.locator('.cp-tick', { hasText: /^3$/ }).boundingBox())!;
      const [x, y] = [knob.x + knob.width / 2, knob.y + knob.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(three.x + three.width / 2, y, { steps: 8 });
      const p1 = await pointOf(page, 'p1');
      expect(C.modulus(p1)).toBeCloseTo(1.8, 9);
      // On the picture, where the reader drags: the dotted rim and the words, inside the picture.
      expect(await frame.locator('.cp-rim').isVisible()).toBe(true);
      expect(await rimLabel.isVisible()).toBe(true);
      expect(await rimLabel.textContent()).toBe('p₁ stops at the dotted circle, |p₁| = 1.8');
      const svg = (await frame.locator('.cp-svg').boundingBox())!;
      const words = (await rimLabel.boundingBox())!;
      expect(words.x, `at ${width} px`).toBeGreaterThanOrEqual(svg.x);
      expect(words.x + words.width, `at ${width} px`).toBeLessThanOrEqual(svg.x + svg.width);
      expect(words.y + words.height).toBeLessThanOrEqual(svg.y + svg.height);
      expect(await frame.locator('.cp-limit-note').innerText()).toMatch(
        /^p₁ stops at modulus 1\.8/,
      );
      await saveScreenshot(page, '#scene-complex-plane', `ops-complex-plane-rim-${width}`);
      // Back inside the rim: the rim and its words go.
      await page.mouse.move(x, y, { steps: 8 });
      await page.mouse.up();
      expect(C.modulus(await pointOf(page, 'p1'))).toBeLessThan(1.8);
      expect(await rimLabel.isVisible()).toBe(false);
      expect(await frame.locator('.cp-rim').isVisible()).toBe(false);
      expect(await shownText(page)).not.toMatch(BAD_TEXT);
      await done();
    }
  });

  it('three vs four: the leftover −bc·ij − bc·ji, then cancelling, then the table and the cycle', async () => {
    const page = await open('?embed=three-vs-four');
    await mounted(page, 'three-vs-four');
    const frame = page.locator('#scene-three-vs-four');
    expect(await frame.locator('.tvf-result').innerText()).toBe('= a² + b² + c² − bc·ij − bc·ji');
    expect(await frame.locator('.tvf-leftover').count()).toBe(2);
    // Each square's note (its tooltip, and the text a screen reader reads) names its own unit:
    // −c²·j² is made positive by j² = −1, not i² = −1.
    const square = async (term: string) => {
      const cell = frame.locator(`[data-term="${term}"]`);
      const title = await cell.getAttribute('title');
      expect(await cell.textContent()).toContain(`(${title})`);
      return `${await cell.locator('.tvf-written').innerText()}: ${title}`;
    };
    expect(await square('11')).toBe('−b²·i²: a square: i² = −1 makes it positive');
    expect(await square('22')).toBe('−c²·j²: a square: j² = −1 makes it positive');
    await saveScreenshot(page, '#scene-three-vs-four', 'ops-three-vs-four-three');
    await frame.getByLabel('a + bi + cj, and ij = k = −ji').check();
    expect(await frame.locator('.tvf-result').innerText()).toBe('= a² + b² + c²');
    expect(await frame.locator('.tvf-cross.tvf-cancels').count()).toBe(2);
    await frame.getByLabel('a + bi + cj + dk (quaternions)').check();
    expect(await frame.locator('.tvf-result').innerText()).toBe('= a² + b² + c² + d²');
    expect(await frame.locator('.tvf-term').count()).toBe(16);
    expect(await square('22')).toBe('−c²·j²: a square: j² = −1 makes it positive');
    expect(await square('33')).toBe('−d²·k²: a square: k² = −1 makes it positive');
    await frame.getByText('More controls', { exact: true }).click(); // the table and the cycle
    await frame.locator('[data-cell="jk"]').click();
    expect(await frame.locator('[data-cell="jk"]').getAttribute('aria-pressed')).toBe('true');
    expect(await frame.locator('.tvf-why').innerText()).toMatch(/^j·k = i\. jk = j\(−ji\)/);
    await frame.locator('[data-cell="kj"]').click();
    expect(await frame.locator('.tvf-why').innerText()).toMatch(/^k·j = −i/);
    await frame.getByRole('button', { name: 'Turn 120° about the diagonal' }).click();
    await expect
      .poll(() => frame.locator('.tvf-turn-note').innerText(), { timeout: 10_000 })
      .toMatch(/\(0, 1, 0\) = y/);
    await saveScreenshot(page, '#scene-three-vs-four', 'ops-three-vs-four-four');
    await done();
  });

  it('calculator: bad input gets its message, the last good results stay, no NaN anywhere', async () => {
    const page = await open('?embed=quaternion-calculator');
    await mounted(page, 'quaternion-calculator');
    const frame = page.locator('#scene-quaternion-calculator');
    const q1 = frame.locator('[data-quat="q1"]');
    const product = () => frame.locator('[data-value="q1q2"]').getAttribute('aria-label');
    expect(await product()).toBe(`q₁q₂ = ${formatQuatValue(Q.K)}`);
    expect(await frame.locator('[data-value="q2q1"] .calc-differs').count()).toBe(1);
    // A good edit first: q1 = 1 + 2i + 3j + 4k.
    for (const [f, v] of [
      ['w', '1'],
      ['x', '2'],
      ['y', '3'],
      ['z', '4'],
    ] as const)
      await q1.locator(`[data-field="${f}"]`).fill(v);
    const good = Q.multiply(Q.quat(1, 2, 3, 4), Q.J);
    expect(await product()).toBe(`q₁q₂ = ${formatQuatValue(good)}`);
    const cases: [string, string, RegExp][] = [
      ['w', '', /^Type a number$/],
      ['x', 'abc', /“abc” is not a number/],
      ['y', '1e400', /^1e400 is too large: keep it between −1,000,000 and 1,000,000$/],
      ['z', 'NaN', /NaN/],
    ];
    const inputHeights = () =>
      q1
        .locator('.calc-field input')
        .evaluateAll((els) =>
          els.map((e) => Math.round(e.getBoundingClientRect().height)).filter((h) => h > 0),
        );
    const heightBefore = (await inputHeights())[0]!;
    for (const [f, text, message] of cases) {
      const field = q1.locator(`[data-field="${f}"]`);
      await field.fill(text); // typed, not yet committed: the message shows all the same
      expect(await field.getAttribute('aria-invalid')).toBe('true');
      const error = q1.locator(`#${await field.getAttribute('id')}-error`);
      expect(await error.innerText()).toMatch(message);
      expect(await product()).toBe(`q₁q₂ = ${formatQuatValue(good)}`); // the last good result stays
      // A message under one box leaves every box its height (the invalid one has a 2 px border).
      for (const h of await inputHeights())
        expect(Math.abs(h - heightBefore)).toBeLessThanOrEqual(2);
    }
    expect(await frame.locator('.calc-status').innerText()).toMatch(/last good values/);
    expect(await shownText(page)).not.toMatch(BAD_TEXT);
    await saveScreenshot(page, '#scene-quaternion-calculator', 'ops-calculator-bad-input');

    // Fixing the fields clears the messages; the zero quaternion's inverse says why it has none.
    for (const f of ['w', 'x', 'y', 'z']) {
      await q1.locator(`[data-field="${f}"]`).fill('0');
      await q1.locator(`[data-field="${f}"]`).press('Enter');
    }
    expect(await q1.locator('.calc-error:not(:empty)').count()).toBe(0);
    expect(await frame.locator('[data-result="single-q1"] .calc-reason').innerText()).toMatch(
      /no inverse: N\(0\) = 0/,
    );
    expect(await frame.locator('[data-value="inverse-q1"] .calc-value').innerText()).toBe('none');
    expect(await shownText(page)).not.toMatch(BAD_TEXT);

    // Large inputs: q₁⁻¹ is about 5e−7 (its own scale, not the products' rounding noise).
    const big = Q.quat(999999, 999999, 3, 4);
    for (const [f, v] of [
      ['w', '999999'],
      ['x', '999999'],
      ['y', '3'],
      ['z', '4'],
    ] as const)
      await q1.locator(`[data-field="${f}"]`).fill(v);
    expect(await frame.locator('[data-value="inverse-q1"] .calc-value').innerText()).toBe(
      formatQuatValue(Q.inverse(big)),
    );
    expect(formatQuatValue(Q.inverse(big))).toMatch(/^\(w 5e−7, x −5e−7, y −1\.5e−12, z −2e−12\)$/);

    // Presets and axis + angle.
    await q1.getByRole('button', { name: 'Set q₁ to k' }).click();
    expect(await product()).toBe(`q₁q₂ = ${formatQuatValue(Q.multiply(Q.K, Q.J))}`);
    // Switching q₂ = j to axis + angle shows j's own axis and angle (not the fields' old values).
    await frame.locator('[data-quat="q2"]').getByLabel('Axis + angle').check();
    expect(await frame.locator('[data-quat="q2"] .calc-axis-result').innerText()).toMatch(
      /= \(w 0, x 0, y 1, z 0\)$/,
    );
    const q2Axis = await Promise.all(
      ['ax', 'ay', 'az', 'angle'].map((f) =>
        frame.locator(`[data-quat="q2"] [data-field="${f}"]`).inputValue(),
      ),
    );
    expect(q2Axis).toEqual(['0', '1', '0', '180']);
    expect(await frame.locator('[data-quat="q2"] .calc-mode-note').textContent()).toBe('');
    // A zero axis: one message for the three axis fields, all three marked, and a status that
    // does not call the numbers unusable.
    const q2 = frame.locator('[data-quat="q2"]');
    for (const f of ['ax', 'ay', 'az']) await q2.locator(`[data-field="${f}"]`).fill('0');
    expect(await q2.locator('.calc-error:not(:empty)').allInnerTexts()).toEqual([
      'The axis (0, 0, 0) has no direction: give it a non-zero component.',
    ]);
    for (const f of ['ax', 'ay', 'az'])
      expect(await q2.locator(`[data-field="${f}"]`).getAttribute('aria-invalid')).toBe('true');
    expect(await q2.locator('[data-field="angle"]').getAttribute('aria-invalid')).toBeNull();
    expect(await frame.locator('.calc-status').innerText()).toMatch(
      /^Not every field can be used .* last good values\.$/,
    );
    // A full 720° turn about x: v₂ = (sin 360°, 0, 0) is rounding noise, and so is every product
    // of it with v₁ = (1, 0, 0): shown as 0, not as 2.449e−16.
    for (const [f, v] of [
      ['ax', '1'],
      ['angle', '720'],
    ] as const) {
      await q2.locator(`[data-field="${f}"]`).fill(v);
      await q2.locator(`[data-field="${f}"]`).press('Enter');
    }
    await q1.getByRole('button', { name: 'Set q₁ to i' }).click();
    expect(await frame.locator('[data-value="vector-product"] .calc-value').innerText()).toBe(
      '(w 0, x 0, y 0, z 0)',
    );
    expect(await frame.innerText()).not.toMatch(/\de−1[4-9]/);
    await saveScreenshot(page, '#scene-quaternion-calculator', 'ops-calculator-zero-and-axis');
    await done();
  });

  it('calculator on a phone, keyboard up or not: what a field changes is on screen while the reader types in it', async () => {
    for (const viewport of [
      { width: 390, height: 844 },
      { width: 390, height: 500 }, // the phone's keyboard up
    ]) {
      const page = await open('?embed=quaternion-calculator', {
        viewport,
        isMobile: true,
        hasTouch: true,
      });
      await mounted(page, 'quaternion-calculator');
      const frame = page.locator('#scene-quaternion-calculator');
      const box = (selector: string) =>
        page.locator(selector).evaluate((e) => {
          const r = e.getBoundingClientRect();
          return { top: Math.round(r.top), bottom: Math.round(r.bottom), screen: innerHeight };
        });
      const onScreen = async (selector: string) => {
        const b = await box(selector);
        return b.top >= 0 && b.bottom <= b.screen;
      };
      let q1 = Q.I;
      let q2 = Q.J;
      const edits = [
        ['q1', 'x', '2'], // q₁ = 2i
        ['q2', 'z', '3'], // q₂ = j + 3k
      ] as const;
      for (const [quat, f, text] of edits) {
        const field = `#scene-quaternion-calculator [data-quat="${quat}"] [data-field="${f}"]`;
        const row = `#scene-quaternion-calculator .calc-card-result[data-quat="${quat}"]`;
        // From below the screen where it can be (as when reading down to it), the reader taps the
        // field: the browser scrolls it into view.
        await page.evaluate((s) => {
          const r = document.querySelector(s)!.getBoundingClientRect();
          if (r.top < innerHeight) scrollBy({ top: r.top - innerHeight - 20, behavior: 'instant' });
        }, field);
        await page.locator(field).focus();
        await expect.poll(() => onScreen(field)).toBe(true);
        await page.keyboard.press('End');
        await page.keyboard.press('Backspace');
        await page.keyboard.type(text);
        if (quat === 'q1') q1 = Q.quat(0, 2, 0, 0);
        else q2 = Q.quat(0, 0, 1, 3);
        // Right under the fields: both products, the sum and this quaternion's inverse, as typed.
        const line = (key: string) =>
          frame.locator(`.calc-card-result[data-quat="${quat}"] [data-live="${key}"]`);
        await expect
          .poll(() => line('q1q2').innerText())
          .toBe(`q₁q₂ = ${formatQuatValue(Q.multiply(q1, q2))}`);
        expect(await line('q2q1').innerText()).toBe(
          `q₂q₁ = ${formatQuatValue(Q.multiply(q2, q1))}`,
        );
        expect(await line('sum').innerText()).toBe(`q₁ + q₂ = ${formatQuatValue(Q.add(q1, q2))}`);
        const mine = quat === 'q1' ? q1 : q2;
        expect(await line('inverse').innerText()).toContain(formatQuatValue(Q.inverse(mine)));
        // The field, still focused, and every line of what it changed are on screen together.
        expect(await page.locator(field).evaluate((e) => e === document.activeElement)).toBe(true);
        expect(await onScreen(field), `${quat}.${f} at ${viewport.height}`).toBe(true);
        expect(await onScreen(row), `${quat}'s results at ${viewport.height}`).toBe(true);
        // Typing in q₁, the results panel's products are below the screen: without the row the
        // reader would type blind.
        if (quat === 'q1') {
          const products = await box('#scene-quaternion-calculator [data-value="q1q2"]');
          expect(products.top).toBeGreaterThan(products.screen);
        }
      }
      // A bad value: its message under the field, the row says it holds the last good values,
      // and both stay on screen.
      const x1 = '#scene-quaternion-calculator [data-quat="q1"] [data-field="x"]';
      await page.locator(x1).focus();
      await expect.poll(() => onScreen(x1)).toBe(true);
      await page.keyboard.press('End');
      await page.keyboard.type('.');
      await page.keyboard.type('.');
      const error = `[id="${await page.locator(x1).getAttribute('id')}-error"]`;
      await expect.poll(() => page.locator(error).innerText()).toBe(parserMessage('2..'));
      const row1 = frame.locator('.calc-card-result[data-quat="q1"]');
      expect(await row1.innerText()).toMatch(/^For the last good values/);
      expect(await row1.locator('[data-live="q1q2"]').innerText()).toBe(
        `q₁q₂ = ${formatQuatValue(Q.multiply(q1, q2))}`,
      );
      expect(await frame.locator('.calc-card-result[data-quat="q2"]').innerText()).toMatch(
        /^For q₁’s last good value/,
      );
      expect(await onScreen(x1)).toBe(true);
      expect(await onScreen(error)).toBe(true);
      await expect
        .poll(() => onScreen('#scene-quaternion-calculator .calc-card-result[data-quat="q1"]'))
        .toBe(true);
      expect(await frame.locator('.calc-order').innerText()).toContain('(w, x, y, z)');
      expect(await shownText(page)).not.toMatch(BAD_TEXT);
      await page.screenshot({
        path: `test-results/screenshots/ops-calculator-phone-${viewport.width}x${viewport.height}.png`,
      });
      // A wide screen has the results right under the fields: no rows there.
      await page.setViewportSize({ width: 1280, height: 900 });
      expect(await row1.isVisible()).toBe(false);
    }
    await done();
  });

  it('calculator and derivation panels give the same bad text the same message, next to its field', async () => {
    const texts = ['1..2', 'abc', '', '1e999'];
    const messages = async (page: Page, field: string, message: string) => {
      const out: string[] = [];
      for (const text of texts) {
        await page.locator(field).fill(text);
        await expect.poll(() => page.locator(message).isVisible()).toBe(true);
        // Next to its field: right under it, overlapping it across.
        const [f, m] = await Promise.all(
          [field, message].map((s) =>
            page.locator(s).evaluate((e) => {
              const r = e.getBoundingClientRect();
              return { left: r.left, right: r.right, top: r.top, bottom: r.bottom };
            }),
          ),
        );
        expect(m!.top).toBeGreaterThanOrEqual(f!.bottom - 1);
        expect(m!.top - f!.bottom).toBeLessThan(24);
        expect(Math.min(m!.right, f!.right) - Math.max(m!.left, f!.left)).toBeGreaterThan(0);
        out.push(await page.locator(message).innerText());
      }
      return out;
    };
    let page = await open('?embed=polar-multiplication', { waitFor: 'html[data-ready="true"]' });
    const panel = await messages(
      page,
      '[id="polar-multiplication--input-a2"]',
      '[id="polar-multiplication--input-a2-message"]',
    );
    page = await open('?embed=quaternion-calculator');
    await mounted(page, 'quaternion-calculator');
    const x = page.locator('#scene-quaternion-calculator [data-quat="q1"] [data-field="x"]');
    const id = await x.getAttribute('id');
    const calculator = await messages(page, `[id="${id}"]`, `[id="${id}-error"]`);
    expect(calculator).toEqual(panel);
    expect(panel).toEqual(texts.map(parserMessage));
    expect(panel).toEqual([
      'Type a number (“1..2” is not a number)',
      'Type a number (“abc” is not a number)',
      'Type a number',
      '1e999 is too large: keep it between −1,000,000 and 1,000,000',
    ]);
    await done();
  });

  it('calculator: the state survives a round trip through the URL, and the page’s hash is kept', async () => {
    let page = await open('#quaternion-operations');
    await mounted(page, 'quaternion-calculator');
    const q1 = page.locator('#scene-quaternion-calculator [data-quat="q1"]');
    for (const [f, v] of [
      ['w', '0.5'],
      ['x', '−1'],
      ['y', '2'],
      ['z', '0'],
    ] as const) {
      await q1.locator(`[data-field="${f}"]`).fill(v);
      await q1.locator(`[data-field="${f}"]`).press('Enter');
    }
    const q2 = page.locator('#scene-quaternion-calculator [data-quat="q2"]');
    await q2.getByLabel('Axis + angle').check(); // q₂ = j: about (0, 1, 0) by 180°
    await q2.locator('[data-field="angle"]').fill('60');
    await q2.locator('[data-field="angle"]').press('Enter');
    const url = new URL(page.url());
    expect(url.hash).toBe('#quaternion-operations');
    expect(url.searchParams.get('calc-q1')).toBe('0.5,-1,2,0');
    expect(url.searchParams.get('calc-q2')).toBe('axis:0,1,0,60');
    const results = await page.locator('#scene-quaternion-calculator .calc-results').innerText();
    // The copied link carries the values and lands on the calculator, not at the top of the page.
    await page.locator(SCENES).getByRole('button', { name: 'Copy link to these values' }).click();
    const note = page.locator('#scene-quaternion-calculator .calc-copy-note');
    await expect
      .poll(() => note.innerText())
      .toMatch(/calc-q1=0\.5%2C-1%2C2%2C0|calc-q1=0\.5,-1,2,0/);
    expect(await note.innerText()).toMatch(/#scene-quaternion-calculator$/);

    page = await open(url.href.replace(url.origin + url.pathname, '').replace(/^\//, ''));
    await mounted(page, 'quaternion-calculator');
    const again = page.locator('#scene-quaternion-calculator');
    expect(await again.locator('[data-quat="q1"] [data-field="x"]').inputValue()).toBe('-1');
    expect(await again.getByLabel('q₂ turn (°)').inputValue()).toBe('60');
    expect(await again.locator('.calc-results').innerText()).toBe(results);
    expect(new URL(page.url()).hash).toBe('#quaternion-operations');
    await done();
  }, 180_000);

  for (const id of IDS) {
    it(`${id} renders alone in embed mode, at 360 px and in the dark theme`, async () => {
      const page = await open(`?embed=${id}`, {
        viewport: { width: 360, height: 800 },
        colorScheme: 'dark',
      });
      await mounted(page, id);
      expect(await page.locator('figure.scene-frame').count()).toBe(1);
      expect(await page.locator(`#scene-${id} .scene-placeholder`).isHidden()).toBe(true);
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      expect(await shownText(page)).not.toMatch(BAD_TEXT);
      await saveScreenshot(page, `#scene-${id}`, `ops-${id}-360-dark`);
      await done();
    });
  }

  it('axe finds no WCAG A/AA violations in the three scenes (light and dark)', async () => {
    for (const colorScheme of ['light', 'dark'] as const) {
      for (const id of IDS) {
        const page = await open(`?embed=${id}`, { colorScheme });
        await mounted(page, id);
        const violations = await runAxe(page, { include: `#scene-${id}` });
        expect(violations, `${id} (${colorScheme})`).toEqual([]);
      }
    }
    await done();
  }, 180_000);
});
