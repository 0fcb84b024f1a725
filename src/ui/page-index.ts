// What the page holds, by id: sections, derivation panels with their step ids, scene frames. Read
// from the DOM once; the pure resolvers below turn a hash or an embed id into a target. Sections are
// the lecture's (data-section, one per registry entry; presenter mode steps through them) and the
// page's appendix, the Errata (data-appendix): both deep-link and embed the same way.

/** The ids on the page, in page order. */
export interface PageIndex {
  readonly sections: readonly string[];
  readonly derivations: ReadonlyMap<string, readonly string[]>;
  readonly scenes: readonly string[];
  /** Checkpoint ids (data-predict): deep link and embed `predict-<id>`. */
  readonly checkpoints: readonly string[];
  /** Self-test parts (data-quiz): deep link and embed `quiz-<part>`. */
  readonly quizzes: readonly string[];
}

/** A checkpoint or self-test id behind its `predict-` or `quiz-` prefix, when the page has it. */
function lessonTarget(
  id: string,
  index: PageIndex,
): { kind: 'predict' | 'quiz'; id: string } | null {
  if (id.startsWith('predict-') && index.checkpoints.includes(id.slice(8)))
    return { kind: 'predict', id: id.slice(8) };
  if (id.startsWith('quiz-') && index.quizzes.includes(id.slice(5)))
    return { kind: 'quiz', id: id.slice(5) };
  return null;
}

/** Where a deep link points. */
export type LinkTarget =
  | {
      readonly kind: 'section' | 'derivation' | 'scene' | 'part' | 'predict' | 'quiz';
      readonly id: string;
    }
  | {
      readonly kind: 'step';
      readonly derivation: string;
      readonly step: string;
      readonly index: number;
    };

/**
 * Resolves `#id` (with or without '#'): section, derivation, `<derivation>-<step>`, `scene-<id>` or
 * a scene id, `part-<id>`, a checkpoint `predict-<id>` or a self-test `quiz-<part>`.
 */
export function resolveHash(hash: string, index: PageIndex): LinkTarget | null {
  let id = hash.startsWith('#') ? hash.slice(1) : hash;
  try {
    id = decodeURIComponent(id);
  } catch {
    return null;
  }
  if (id === '') return null;
  if (index.sections.includes(id)) return { kind: 'section', id };
  if (index.derivations.has(id)) return { kind: 'derivation', id };
  for (const [derivation, steps] of index.derivations) {
    if (!id.startsWith(`${derivation}-`)) continue;
    const step = id.slice(derivation.length + 1);
    const i = steps.indexOf(step);
    if (i >= 0) return { kind: 'step', derivation, step, index: i };
  }
  if (id.startsWith('scene-') && index.scenes.includes(id.slice(6)))
    return { kind: 'scene', id: id.slice(6) };
  // A bare scene id, as ?embed= takes it (#arcball lands on the arcball's frame).
  if (index.scenes.includes(id)) return { kind: 'scene', id };
  if (id.startsWith('part-')) return { kind: 'part', id: id.slice(5) };
  return lessonTarget(id, index);
}

/** What `?embed=<id>` shows: a scene, a derivation panel or a section (in that order when ids clash), a checkpoint or a self-test. */
export function resolveEmbed(
  id: string,
  index: PageIndex,
): {
  readonly kind: 'scene' | 'derivation' | 'section' | 'predict' | 'quiz';
  readonly id: string;
} | null {
  if (index.scenes.includes(id)) return { kind: 'scene', id };
  if (id.startsWith('scene-') && index.scenes.includes(id.slice(6)))
    return { kind: 'scene', id: id.slice(6) };
  if (index.derivations.has(id)) return { kind: 'derivation', id };
  if (index.sections.includes(id)) return { kind: 'section', id };
  return lessonTarget(id, index);
}

/** Every valid embed id, grouped, for the "unknown id" message and the README. */
export function embedIds(index: PageIndex): {
  sections: string[];
  derivations: string[];
  scenes: string[];
  checkpoints: string[];
  quizzes: string[];
} {
  return {
    sections: [...index.sections],
    derivations: [...index.derivations.keys()],
    scenes: [...new Set(index.scenes)],
    checkpoints: index.checkpoints.map((id) => `predict-${id}`),
    quizzes: index.quizzes.map((part) => `quiz-${part}`),
  };
}

/** Reads the ids from the rendered page. */
export function readPageIndex(root: ParentNode): PageIndex {
  const ids = (selector: string, key: string): string[] =>
    Array.from(root.querySelectorAll<HTMLElement>(selector), (el) => el.dataset[key] ?? '');
  const derivations = new Map<string, string[]>();
  for (const panel of root.querySelectorAll<HTMLElement>('[data-derivation]')) {
    const steps = Array.from(
      panel.querySelectorAll<HTMLElement>('li.step'),
      (li) => li.dataset.step ?? '',
    );
    derivations.set(panel.dataset.derivation ?? '', steps);
  }
  return {
    sections: [...ids('[data-section]', 'section'), ...ids('[data-appendix]', 'appendix')],
    derivations,
    scenes: [...new Set(ids('[data-scene]', 'scene'))],
    checkpoints: ids('[data-predict]', 'predict'),
    quizzes: ids('[data-quiz]', 'quiz'),
  };
}
