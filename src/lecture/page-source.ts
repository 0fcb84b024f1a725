// The page as the Vite plugin renders it (in Node, through Vite's module runner; never in the
// browser): the registry and the derivations, typeset with the KaTeX wrapper.
import { derivations } from '../derivations/index';
import { checkpoints, exerciseKinds, selfTests } from '../lessons/index';
import { renderTex } from '../ui/tex';
import { errata } from './errata';
import { renderPage } from './render-page';
import { parts, sections } from './sections';

/** The page body's HTML, from src/lecture/sections.ts, src/lecture/errata.ts and src/derivations/index.ts. */
export function renderLecture(): string {
  const lessons = { checkpoints, exercises: exerciseKinds, selfTests };
  return renderPage({ parts, sections, derivations, errata, tex: renderTex, lessons });
}
