// Small HTML helpers for the build-time page renderer: escaping, and prose with $inline TeX$.
import type { TexRenderer } from '../ui/tex';

/** Escapes text for HTML element content and double-quoted attribute values. */
export function escapeHtml(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

/** Splits prose into text and TeX pieces: `$…$` is inline TeX, `\$` a literal dollar sign. */
export function splitInlineTex(text: string): { kind: 'text' | 'tex'; value: string }[] {
  const pieces: { kind: 'text' | 'tex'; value: string }[] = [];
  let current = '';
  let inTex = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '\\' && text[i + 1] === '$') {
      current += inTex ? '\\$' : '$';
      i++;
    } else if (c === '$') {
      if (current !== '' || inTex) pieces.push({ kind: inTex ? 'tex' : 'text', value: current });
      current = '';
      inTex = !inTex;
    } else {
      current += c;
    }
  }
  if (inTex) throw new Error(`Unclosed $…$ in prose: "${text}"`);
  if (current !== '') pieces.push({ kind: 'text', value: current });
  return pieces;
}

/** Renders prose: text is escaped, `*emphasis*` becomes <em>, and `$…$` is typeset inline. */
export function renderInline(text: string, tex: TexRenderer): string {
  return splitInlineTex(text)
    .map((piece) =>
      piece.kind === 'tex'
        ? tex(piece.value, false)
        : escapeHtml(piece.value).replace(/\*([^*\s][^*]*)\*/g, '<em>$1</em>'),
    )
    .join('');
}

/** Renders display TeX inside a `.formula` block (made keyboard-scrollable at run time when it overflows). */
export function renderDisplay(texSource: string, tex: TexRenderer, className = 'formula'): string {
  return `<div class="${className}">${tex(texSource, true)}</div>`;
}

/** TeX commands that have a plain-text form (for slide titles and aria labels, which KaTeX cannot reach). */
const TEX_SYMBOLS: Readonly<Record<string, string>> = {
  theta: 'θ',
  pi: 'π',
  cdot: '·',
  times: '×',
  ldots: '…',
  cdots: '⋯',
  pm: '±',
  neq: '≠',
  ne: '≠',
  leq: '≤',
  le: '≤',
  geq: '≥',
  ge: '≥',
  sqrt: '√',
  quad: ' ',
  qquad: ' ',
  ',': ' ',
  ' ': ' ',
  // Commands that only style or size what follows: their argument stays, they go.
  operatorname: '',
  text: '',
  mathrm: '',
  mathbf: '',
  hl: '',
  left: '',
  right: '',
  bigl: '',
  bigr: '',
};
const SUBSCRIPT: Readonly<Record<string, string>> = {
  '0': '₀',
  '1': '₁',
  '2': '₂',
  '3': '₃',
  '4': '₄',
  n: 'ₙ',
};
const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '1': '¹',
  '2': '²',
  '3': '³',
  '*': '*',
  n: 'ⁿ',
  t: 'ᵗ',
};

/** A script (`_1`, `^{-1}`) in Unicode where every character has a form, else as `_(…)` / `^(…)`. */
function script(body: string, table: Readonly<Record<string, string>>, mark: string): string {
  const chars = [...body];
  return chars.every((c) => c in table) ? chars.map((c) => table[c]).join('') : `${mark}(${body})`;
}

/**
 * TeX as readable plain text: `\vec{v}` → v⃗, `\theta_3` → θ₃, `q^{-1}` → q⁻¹, `\cdot` → ·, `30^\circ` → 30°; any other
 * command loses its backslash (`\operatorname{atan2}` → atan2). Never leaves a backslash.
 */
export function texToText(tex: string): string {
  return tex
    .replace(/\^\{?\\circ\}?/g, '°')
    .replace(/\\sqrt\s*\{([^{}]*)\}/g, '√($1)')
    .replace(/([A-Za-z0-9}])\\(sin|cos|tan)\b\s*/g, '$1 $2 ')
    .replace(/\\(sin|cos|tan)\b\s*/g, '$1 ')
    .replace(/\\[td]?frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}|\\tfrac(\d)(\d)/g, (_m, a, b, c, d) =>
      c ? `${c}/${d}` : `(${a})/(${b})`,
    )
    .replace(
      /\\vec\s*\{([^{}]*)\}|\\vec\s+([A-Za-z])/g,
      (_m, a: string | undefined, b: string | undefined) => `${a ?? b}\u20D7`,
    )
    .replace(/\\([A-Za-z]+|[, ])/g, (_m, name: string) => TEX_SYMBOLS[name] ?? name)
    .replace(/_\{([^{}]*)\}|_(.)/g, (_m, a: string | undefined, b: string | undefined) =>
      script(a ?? b ?? '', SUBSCRIPT, '_'),
    )
    .replace(/\^\{([^{}]*)\}|\^(.)/g, (_m, a: string | undefined, b: string | undefined) =>
      script(a ?? b ?? '', SUPERSCRIPT, '^'),
    )
    .replace(/[{}]/g, '')
    .replace(/\\/g, '')
    .replace(/-/g, '−');
}

/** A slide title as plain text: its TeX commands read (`Action on \\vec{v}` → "Action on v⃗"), its hyphens kept. */
export function slideTitleText(title: string): string {
  return title.replace(/\\[A-Za-z]+\s*(\{[^{}]*\}|[A-Za-z])?/g, (command) => texToText(command));
}

/** Prose with $inline TeX$ as plain text (aria labels): the TeX pieces through texToText. */
export function proseToText(text: string): string {
  return splitInlineTex(text)
    .map((piece) =>
      piece.kind === 'tex'
        ? texToText(piece.value)
        : piece.value.replace(/\*([^*\s][^*]*)\*/g, '$1'),
    )
    .join('');
}

/**
 * Content kept out of the DOM until it is needed (a later derivation step, a lesson's feedback): a
 * `<noscript>` with scripting on is one text node (parsing it costs almost nothing, and it is never
 * styled or laid out); src/ui/deferred.ts parses that text when the content is first shown. With
 * scripting off, the browser parses it as the page, so everything still reads in order. The
 * element around it carries `data-deferred`.
 */
export function deferred(html: string): string {
  if (/<\/noscript/i.test(html)) throw new Error('Deferred content cannot contain </noscript>.');
  return `<noscript>${html}</noscript>`;
}
