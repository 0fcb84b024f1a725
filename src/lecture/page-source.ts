// The page as the Vite plugin renders it (in Node, through Vite's module runner; never in the
// browser): the registry and the derivations, typeset with the KaTeX wrapper.
import type { Derivation } from '../derivations/types';
import { renderTex } from '../ui/tex';
import { provisionalParts, provisionalSections } from './provisional';
import { renderPage } from './render-page';
import type { Part, Section } from './types';

/** The registry module (src/lecture/sections.ts) as the page needs it. */
export interface RegistryModule {
  readonly parts: readonly Part[];
  readonly sections: readonly Section[];
}

/** The derivations module (src/derivations/index.ts). */
export interface DerivationsModule {
  readonly derivations: readonly Derivation[];
}

/** The page body's HTML; a missing registry (not written yet) falls back to one section per scene. */
export function renderLecture(registry: RegistryModule | null, derivations: DerivationsModule | null): string {
  return renderPage({
    parts: registry?.parts ?? provisionalParts,
    sections: registry?.sections ?? provisionalSections,
    derivations: derivations?.derivations ?? [],
    tex: renderTex,
  });
}
