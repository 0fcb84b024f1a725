// The one KaTeX wrapper. It runs at build time (the Vite plugin renders the page in Node), so the
// browser receives finished HTML and KaTeX never enters the first-load JavaScript.
import katex from 'katex';

/** The macros every formula may use: \hl{…} marks what changed since the previous derivation step. */
export const TEX_MACROS: Readonly<Record<string, string>> = { '\\hl': '\\htmlClass{hl}{#1}' };

/** Renders one TeX string to HTML (display or inline); throws on any TeX error, trusts only \htmlClass. */
export function renderTex(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    output: 'htmlAndMathml',
    macros: { ...TEX_MACROS },
    trust: (context) => context.command === '\\htmlClass',
    // \htmlClass is an HTML extension, allowed on purpose; everything else non-LaTeX only warns.
    strict: (errorCode: string) => (errorCode === 'htmlExtension' ? 'ignore' : 'warn'),
  });
}

/** A `tex → html` function, as the page renderer takes it (tests pass a fake one). */
export type TexRenderer = (tex: string, displayMode: boolean) => string;
