// The build-time page renderer: every registry entry gets its section, frame, panels and links.
import { describe, expect, it } from 'vitest';
import { renderDerivation, stepDomId } from '../../src/lecture/render-derivation';
import { embedSnippet, renderPage } from '../../src/lecture/render-page';
import { derivations } from '../../src/derivations';
import { proseToText, texToText } from '../../src/lecture/html';
import { parts, sections } from '../../src/lecture/sections';
import { renderTex } from '../../src/ui/tex';
import { fixtureDerivation, fixtureParts, fixtureSections } from './fixtures';

/** A fake TeX renderer that makes the output easy to read in assertions. */
const fakeTex = (tex: string, display: boolean): string =>
  `<${display ? 'D' : 'I'}>${tex}</${display ? 'D' : 'I'}>`;

const page = renderPage({
  parts: fixtureParts,
  sections: fixtureSections,
  derivations: [fixtureDerivation],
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

  it('typesets prose inline, escapes its text and keeps *emphasis*', () => {
    expect(page).toContain(
      'Three turns about <I>x</I>, <I>y</I> and <I>z</I> in <em>some</em> order.',
    );
    expect(page).toContain('Costs &lt; 1 &amp; &quot;more&quot;.');
  });

  it('typesets the slide formulas in display mode, and shows the section errata', () => {
    expect(page).toContain('<div class="formula"><D>R = R_z R_y R_x</D></div>');
    expect(page).toContain('<strong>Erratum 2.</strong> the slide says <I>pq = -qp</I>.');
  });

  it('gives each scene a labelled frame that names the scene to come', () => {
    expect(page).toContain(
      '<figure class="scene-frame" id="scene-gimbal-lock" data-scene="gimbal-lock">',
    );
    expect(page).toContain('<figcaption>Scene: Euler angles and gimbal lock</figcaption>');
    expect(page).toMatch(/scene-placeholder">The interactive scene “Euler angles and gimbal lock”/);
    expect(page).not.toContain('data-scene="undefined"');
  });

  it('gives a repeated scene a second frame with its own DOM id', () => {
    const twice = renderPage({
      parts: fixtureParts,
      sections: [fixtureSections[0], { ...fixtureSections[2], scene: fixtureSections[0].scene }],
      derivations: [],
      tex: fakeTex,
    });
    expect(twice).toContain('id="scene-gimbal-lock"');
    expect(twice).toContain('id="scene-gimbal-lock--uniqueness"');
  });

  it('places the section’s derivation panels, and says so when one is missing', () => {
    expect(page).toContain('data-derivation="complex-multiplication"');
    expect(page).toContain('The derivation “not-yet-written” is not written yet.');
  });

  it('has an Embed button per section with an iframe snippet', () => {
    for (const s of fixtureSections) expect(page).toContain(`data-embed-for="${s.id}"`);
    expect(page).toContain('index.html?embed=euler-angles');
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
      /data-action="edge" data-edge="0" aria-label="Edge case 1[^"]*" title="Edge case 1[^"]*">1<\/button>/,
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
  const html = renderPage({ parts, sections, derivations, tex: fakeTex });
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

  it('names errata one way on screen: "Erratum 4", never "ERRATA #4"', () => {
    expect(texts).not.toMatch(/errat\w*\s*#/i);
    // Inside TeX-free prose the same: every mention is "Erratum <n>".
    for (const m of texts.matchAll(/errat\w*\s*\S*/gi)) expect(m[0]).toMatch(/^Erratum \d/);
  });
});

describe('texToText', () => {
  it('reads TeX as plain text, with no backslash left', () => {
    expect(texToText('Action on \\vec{v}')).toBe('Action on v⃗');
    expect(texToText('(-\\vec v_1 \\cdot \\vec v_2, \\vec v_1 \\times \\vec v_2)')).toBe(
      '(−v⃗₁ · v⃗₂, v⃗₁ × v⃗₂)',
    );
    expect(texToText('q^{-1}')).toBe('q⁻¹');
    expect(texToText('\\operatorname{atan2}(b, a)')).toBe('atan2(b, a)');
    expect(proseToText('Angles add: $\\theta_3 = \\theta_1 + \\theta_2$')).toBe(
      'Angles add: θ₃ = θ₁ + θ₂',
    );
  });
});
