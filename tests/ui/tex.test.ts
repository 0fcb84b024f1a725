// The KaTeX wrapper: throws on bad TeX, knows \hl, trusts only \htmlClass.
import { describe, expect, it } from 'vitest';
import { renderTex } from '../../src/ui/tex';
import { renderInline, splitInlineTex } from '../../src/lecture/html';

describe('renderTex', () => {
  it('renders display and inline math', () => {
    expect(renderTex('x^2', true)).toContain('katex-display');
    expect(renderTex('x^2', false)).not.toContain('katex-display');
  });

  it('throws on invalid TeX instead of printing it red', () => {
    expect(() => renderTex('\\frac{1}{', true)).toThrow();
    expect(() => renderTex('\\notAMacro', false)).toThrow();
  });

  it('turns \\hl{…} into a span with class hl, and refuses other HTML extensions', () => {
    expect(renderTex('a + \\hl{b}', false)).toMatch(/class="[^"]*\bhl\b/);
    expect(renderTex('\\href{https://x.org}{x}', false)).not.toContain('href="https://x.org"');
  });
});

describe('splitInlineTex', () => {
  it('splits $…$ pieces and keeps \\$ literal', () => {
    expect(splitInlineTex('a $x$ b \\$5')).toEqual([
      { kind: 'text', value: 'a ' },
      { kind: 'tex', value: 'x' },
      { kind: 'text', value: ' b $5' },
    ]);
    expect(() => splitInlineTex('open $x')).toThrow(/Unclosed/);
    expect(renderInline('$a$', (t) => `[${t}]`)).toBe('[a]');
  });
});
