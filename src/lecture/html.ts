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
