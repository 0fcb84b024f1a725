// TeX rendered as the page renders it (KaTeX with the page's macros), but stricter: any KaTeX warning
// fails too. For the registry's tests (sections.test.ts, slide-leads.test.ts).
import katex from 'katex';
import { TEX_MACROS } from '../../src/ui/tex';

/** Renders `tex` strictly; throws on any error or warning. */
export function renderStrict(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    macros: { ...TEX_MACROS },
    trust: (context) => context.command === '\\htmlClass',
    strict: (code: string) => (code === 'htmlExtension' ? 'ignore' : 'error'),
  });
}
