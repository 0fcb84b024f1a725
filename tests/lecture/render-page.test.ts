// The build-time page renderer: every registry entry gets its section, frame, panels and links.
import { sceneFrames } from '../../src/scenes/index';
import { describe, expect, it } from 'vitest';
import { renderDerivation, stepDomId } from '../../src/lecture/render-derivation';
import { renderPage } from '../../src/lecture/render-page';
import { embedSnippet } from '../../src/lecture/render-embed';
import { derivations } from '../../src/derivations';
import { errata } from '../../src/lecture/errata';
import { proseToText, slideTitleText, texToText } from '../../src/lecture/html';
import { parts, sections } from '../../src/lecture/sections';
import { renderTex } from '../../src/ui/tex';
import { SLIDE_TITLES } from '../fixtures/slide-titles';
import { fixtureDerivation, fixtureErrata, fixtureParts, fixtureSections } from './fixtures';

/** A fake TeX renderer that makes the output easy to read in assertions. */
const fakeTex = (tex: string, display: boolean): string =>
  `<${display ? 'D' : 'I'}>${tex}</${display ? 'D' : 'I'}>`;

const page = renderPage({
  parts: fixtureParts,
  sections: fixtureSections,
  derivations: [fixtureDerivation],
  errata: fixtureErrata,
  tex: fakeTex,
});

describe('renderPage', () => {
  it('renders the three parts in the agenda order, each with its sections', () => {
    const order = fixtureParts.map((p) => page.indexOf(`id="part-${p.id}"`));
    expect(order.every((i) => i > 0)).toBe(true);
    expect([...order].sort((a, b) => a - b)).toEqual(order);
    for (const s of fixtureSections) {
      expect(page).toContain(`id="${s.id}" data-section="${s.id}"`);
      expect(page.indexOf(`data-section="${s.id}"`)).toBeGreaterThan(
        page.indexOf(`id="part-${s.part}"`),
      );
    }
  });

  it('lists every section in the table of contents, by deep link', () => {
    const toc = page.slice(page.indexOf('<nav class="toc"'), page.indexOf('</nav>'));
    for (const s of fixtureSections) expect(toc).toContain(`href="#${s.id}"`);
  });

  it('holds a link back to the contents, hidden until the page shows it', () => {
    const after = page.slice(page.indexOf('</nav>'));
    expect(after).toMatch(/^<\/nav><a class="to-contents" href="#contents" hidden>/);
    expect(page).toContain('<nav class="toc" id="contents"');
  });

  it('typesets prose inline, escapes its text and keeps *emphasis*', () => {
    expect(page).toContain(
      'Three turns about <I>x</I>, <I>y</I> and <I>z</I> in <em>some</em> order.',
    );
    expect(page).toContain('Costs &lt; 1 &amp; &quot;more&quot;.');
  });

  it('typesets the slide formulas in display mode, and shows the section errata', () => {
    expect(page).toContain('<div class="formula"><D>R = R_z R_y R_x</D></div>');
    expect(page).toContain('<div class="formula key-formula"><D>R_y(90^\\circ)</D></div>');
    expect(page).toContain(
      '<strong>Erratum 2.</strong> The slide has <I>pq = -qp</I>; correct is <I>pq \\ne qp</I> in general.',
    );
    // An erratum is noted once, in the first section that holds its slide; #9's slide is not here.
    expect(page.match(/<aside class="erratum" aria-label="Erratum 2">/g)?.length).toBe(1);
    expect(page).not.toContain('<strong>Erratum 9.</strong> The slide has');
  });

  it('gives each scene a labelled frame that says what the scene is about', () => {
    // data-title: what Save picture writes at the top of the picture, and into the file.
    expect(page).toContain(
      '<figure class="scene-frame" id="scene-gimbal-lock" data-scene="gimbal-lock" data-title="Euler angles and gimbal lock"',
    );
    expect(page).toContain('<figcaption>Scene: Euler angles and gimbal lock</figcaption>');
    // The description waits in the picture's box, which is laid out before the scene loads.
    expect(page).toMatch(
      /<div class="scene-viewport"><p class="scene-placeholder scene-about">Three angles turn an aeroplane; at 90° two of them do the same\.<\/p><\/div>/,
    );
  });

  it('lays each frame out from its scene’s declaration (frame.ts) before the scene loads', () => {
    const tags = [...page.matchAll(/<figure class="scene-frame"[^>]*data-scene="([^"]+)"[^>]*>/g)];
    expect(tags.length).toBeGreaterThan(0);
    for (const [tag, id] of tags) {
      const spec = sceneFrames[id as keyof typeof sceneFrames];
      expect(tag, id).toContain(
        `data-scene-kind="${spec.kind}" data-scene-layout="${spec.layout}"`,
      );
      const { wide, narrow } = spec.reserve;
      expect(tag, id).toContain(
        `--controls-wide:${wide.controls}px;--controls-narrow:${narrow.controls}px`,
      );
    }
  });

  it('writes each section’s slide for presenter mode: its lead, its key formula marked, its scene’s start', () => {
    const euler = page.slice(page.indexOf('data-section="euler-angles"'));
    expect(page).toContain(
      'data-section="euler-angles" data-scene-start="[{&quot;pitch&quot;:1.5}]"',
    );
    expect(euler).toContain('<p class="slide-lead">At <I>90^\\circ</I> two angles turn alike.</p>');
    // The first formula is the key one unless the slide names another; one key per section.
    const complex = page.slice(page.indexOf('data-section="complex-operations"'));
    expect(complex).toContain('<p class="slide-lead">Multiply like polynomials.</p>');
    expect(page.match(/key-formula/g)?.length).toBe(1);
  });

  it('gives a repeated scene a second frame with its own DOM id', () => {
    const twice = renderPage({
      parts: fixtureParts,
      sections: [fixtureSections[0], { ...fixtureSections[2], scene: fixtureSections[0].scene }],
      derivations: [],
      errata: [],
      tex: fakeTex,
    });
    expect(twice).toContain('id="scene-gimbal-lock"');
    expect(twice).toContain('id="scene-gimbal-lock--uniqueness"');
  });

  it('places the section’s derivation panels, and refuses to build with an unknown one', () => {
    expect(page).toContain('data-derivation="complex-multiplication"');
    const unknown = {
      ...fixtureSections[1]!,
      derivations: ['complex-multiplication', 'not-yet-written'],
    };
    expect(() =>
      renderPage({
        parts: fixtureParts,
        sections: [unknown],
        derivations: [fixtureDerivation],
        errata: [],
        tex: fakeTex,
      }),
    ).toThrow('Section "complex-operations" names the unknown derivation "not-yet-written"');
    expect(page).not.toContain('not written yet');
  });

  it('has an Embed button per section with an iframe snippet', () => {
    for (const s of fixtureSections) expect(page).toContain(`data-embed-for="${s.id}"`);
    expect(page).toContain('index.html?embed=euler-angles');
  });
});

describe('the Errata section', () => {
  const section = page.slice(
    page.indexOf('<section class="errata-section"'),
    page.indexOf('</main>'),
  );

  it('comes after the parts, in the contents, with its own Embed button', () => {
    expect(page).toContain('<section class="errata-section" id="errata" data-appendix="errata"');
    expect(page.indexOf('id="errata"')).toBeGreaterThan(page.indexOf('id="part-rotations"'));
    const toc = page.slice(page.indexOf('<nav class="toc"'), page.indexOf('</nav>'));
    expect(toc).toContain('<a href="#errata">Errata</a>');
    expect(section).toContain('data-embed-for="errata"');
    expect(section).toContain('index.html?embed=errata');
  });

  it('lists every erratum with its slide, what the slide has and what is correct', () => {
    const items = [...section.matchAll(/<li class="errata-item" id="erratum-(\d+)"/g)].map(
      (m) => m[1],
    );
    expect(items).toEqual(['2', '9']);
    expect(section).toContain(
      '<span class="errata-number">Erratum 2</span> <span class="errata-slide">Slide “Complex Operations”</span>',
    );
    expect(section).toContain('<dt>The slide has</dt><dd><I>pq = -qp</I></dd>');
    expect(section).toContain('<dt>Correct is</dt><dd><I>pq \\ne qp</I> in general.</dd>');
    // Its home section, where the note is.
    expect(section).toContain('On the page: <a href="#complex-operations">Complex operations</a>');
  });

  it('links each erratum to the derivation steps that show the slide’s version, by deep link', () => {
    const nine = section.slice(section.indexOf('id="erratum-9"'));
    expect(nine).toContain(
      '<li>Complex multiplication: <a href="#complex-multiplication-i-squared" data-erratum-step>step 3</a></li>',
    );
    // #2 has no step in the fixtures: no empty list.
    const two = section.slice(section.indexOf('id="erratum-2"'), section.indexOf('id="erratum-9"'));
    expect(two).not.toContain('data-erratum-step');
  });
});

describe('renderDerivation', () => {
  const html = renderDerivation(fixtureDerivation, fakeTex);

  it('renders every step with its deep-link id, number, reason and TeX', () => {
    fixtureDerivation.steps.forEach((step, i) => {
      expect(html).toContain(
        `id="${stepDomId(fixtureDerivation.id, step.id)}" data-step="${step.id}" data-index="${i}"`,
      );
      expect(html).toContain(`Step ${i + 1}</span>`);
      expect(html).toContain(`<D>${step.tex}</D>`);
    });
    expect(html).toContain('<span class="why"><I>i^2 = -1</I></span>');
  });

  it('puts the first step in the page and keeps each later one whole in its <noscript>', () => {
    const steps = html.split('<li class="step" ').slice(1);
    expect(steps.length).toBe(fixtureDerivation.steps.length);
    expect(steps[0]).not.toContain('data-deferred');
    expect(steps[0]).not.toContain('<noscript>');
    expect(steps[0]).toContain('Step 1</span>');
    steps.slice(1).forEach((li, k) => {
      // With scripting off the browser reads the <noscript> as the page: the whole step is inside it.
      expect(li).toMatch(/ data-deferred><noscript><div class="step-head">/);
      expect(li).toContain(`Step ${k + 2}</span>`);
      expect(li).toMatch(/<p class="check" data-check><\/p><\/noscript><\/li>/);
    });
  });

  it('refuses a formula that would end a deferred step early', () => {
    const closing: typeof fakeTex = (tex, display) =>
      tex === fixtureDerivation.steps[1]!.tex ? '</noscript>' : fakeTex(tex, display);
    expect(() => renderDerivation(fixtureDerivation, closing)).toThrow(/noscript/);
  });

  it('pre-renders the slide version of an erratum step, hidden, with its note and switch', () => {
    expect(html).toContain('data-version="slide" hidden><D>= (a_1^2 + b_1^2) + 2a_1b_1 i</D>');
    expect(html).toContain(
      '<strong>Erratum 9.</strong> the slide has <I>+b_1^2</I>; correct is <I>-b_1^2</I>.',
    );
    expect(html).toContain('data-action="slide-version" aria-pressed="false"');
  });

  it('gives the slide version its own caption when the slide reasons differently, switched with it', () => {
    const withWhy = {
      ...fixtureDerivation,
      steps: fixtureDerivation.steps.map((st) =>
        st.erratum ? { ...st, erratum: { ...st.erratum, why: 'the slide adds' } } : st,
      ),
    };
    const out = renderDerivation(withWhy, fakeTex);
    expect(out).toContain('<span class="why" data-version="correct"><I>i^2 = -1</I></span>');
    expect(out).toContain('<span class="why" data-version="slide" hidden>the slide adds</span>');
  });

  it('pre-renders assumptions, labelled inputs, edge buttons and the controls', () => {
    expect(html).toContain('<span class="assumption-tex" hidden><I>a_1 \\neq 0</I></span>');
    expect(html).toMatch(/<label for="complex-multiplication--input-a1"><I>a_1<\/I>/);
    expect(html).toMatch(
      /data-action="edge" data-edge="0" aria-label="a₁ = 0 \(edge case 1: a1 = 0, b1 = 1\)" title="[^"]+">a₁ = 0<\/button>/,
    );
    expect(html).toContain('>Edge cases:</span>');
    expect(html).toMatch(
      /<input type="text" id="complex-multiplication--input-a1"[^>]*inputmode="decimal"[^>]*aria-describedby="complex-multiplication--input-a1-message">/,
    );
    for (const action of ['prev', 'next', 'all', 'reset', 'new-values'])
      expect(html).toContain(`data-action="${action}"`);
  });

  it('renders with real KaTeX, the highlight macro becoming the class "hl"', () => {
    const real = renderDerivation(fixtureDerivation, renderTex);
    expect(real).toContain('class="enclosing hl"');
    expect(real).toContain('class="katex-display"');
  });
});

describe('embedSnippet', () => {
  it('is an iframe with a title plus a listener for the documented height message', () => {
    const s = embedSnippet('https://example.org/?embed=x', 'x', 'Say "hi"');
    expect(s).toContain('<iframe src="https://example.org/?embed=x" title="Say &quot;hi&quot;"');
    expect(s).toContain("m.type!=='quaternions:height'");
  });
});

describe('the real page, as text', () => {
  // Everything a fake TeX renderer wraps is TeX output; what is left is what the reader sees as text.
  const html = renderPage({ parts, sections, derivations, errata, tex: fakeTex });
  const outsideTex = html.replace(/<D>[\s\S]*?<\/D>|<I>[\s\S]*?<\/I>/g, ' ');
  const texts = outsideTex.replace(/<[^>]*>/g, ' ');
  const attributes = [
    ...outsideTex.matchAll(/\s(?:aria-label|title|alt|placeholder)="([^"]*)"/g),
  ].map((m) => m[1]!);

  it('has no TeX command outside TeX output, in text or in labels (e.g. a slide title "Action on \\vec{v}")', () => {
    expect(texts.match(/\\[A-Za-z]+/g) ?? []).toEqual([]);
    expect(attributes.filter((a) => /\\[A-Za-z]+/.test(a))).toEqual([]);
    expect(texts).toContain('“Action on v⃗”');
    expect(texts).toContain('From the slide “Action on w⃗”');
  });

  it('writes every hyphenated slide title with its hyphen: "Extending to 3-D", never "3−D"', () => {
    // texToText turns "-" into a minus, right for TeX; slide titles are words, read by slideTitleText.
    expect(slideTitleText('Extending to 3-D')).toBe('Extending to 3-D');
    expect(texts).not.toContain('3−D');
    expect(attributes.filter((a) => a.includes('3−D'))).toEqual([]);
    expect(texts).toContain('“Extending to 3-D”');
    for (const title of SLIDE_TITLES.filter((t) => t.includes('-'))) {
      expect(texts).not.toContain(title.replace(/-/g, '−'));
      expect(texts).toContain(`“${title}”`);
    }
  });

  it('names errata one way on screen: "Erratum 4", never "ERRATA #4"', () => {
    expect(texts).not.toMatch(/errat\w*\s*#/i);
    // Inside TeX-free prose the same: every mention is "Erratum <n>", or the name of the Errata section.
    // (The embed snippets' code, which names the id "errata", is not prose.)
    const prose = outsideTex
      .replace(/<textarea[^>]*>[^<]*<\/textarea>/g, ' ')
      .replace(/<[^>]*>/g, ' ');
    for (const m of prose.matchAll(/errat\w*\s*\S*/gi))
      expect(m[0]).toMatch(/^(Erratum \d|Errata\s)/);
  });

  it('has an Errata section listing all nine errata, each linking to a step that exists', () => {
    const items = [...html.matchAll(/<li class="errata-item" id="erratum-(\d+)"/g)].map((m) =>
      Number(m[1]),
    );
    expect(items).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    const steps = new Set(derivations.flatMap((d) => d.steps.map((s) => stepDomId(d.id, s.id))));
    for (const n of items) {
      const item = html
        .slice(html.indexOf(`id="erratum-${n}"`))
        .split('</li><li class="errata-item"')[0]!;
      const links = [...item.matchAll(/<a href="#([^"]+)" data-erratum-step>/g)].map((m) => m[1]!);
      expect(links.length, `erratum ${n}`).toBeGreaterThan(0);
      for (const id of links) expect(steps.has(id), `erratum ${n}: #${id}`).toBe(true);
    }
  });
});

describe('texToText', () => {
  it('reads TeX as plain text, with no backslash left', () => {
    expect(texToText('Action on \\vec{v}')).toBe('Action on v⃗');
    // A slide title keeps its hyphens: "Right-Multiplication", not "Right−Multiplication".
    expect(slideTitleText('Action on \\vec{v}')).toBe('Action on v⃗');
    expect(slideTitleText('Right-Multiplication')).toBe('Right-Multiplication');
    expect(texToText('(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)')).toBe(
      '(−v⃗₁ · v⃗₂, v⃗₁ × v⃗₂)',
    );
    expect(texToText('q^{-1}')).toBe('q⁻¹');
    expect(texToText('(\\cos 45^\\circ, \\vec n\\sin 45^\\circ)')).toBe('(cos 45°, n⃗ sin 45°)');
    expect(texToText('\\sqrt{2}, \\tfrac12, \\frac{a}{b}')).toBe('√(2), 1/2, (a)/(b)');
    expect(texToText('\\operatorname{atan2}(b, a)')).toBe('atan2(b, a)');
    expect(proseToText('Angles add: $\\theta_3 = \\theta_1 + \\theta_2$')).toBe(
      'Angles add: θ₃ = θ₁ + θ₂',
    );
  });
});
