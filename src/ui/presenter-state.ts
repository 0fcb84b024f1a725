// Presenter mode's deck, kept pure: the slides made from the page's sections, and where a press of
// the clicker goes. A section gives, in order: its checkpoint as a poll (the room predicts before it
// sees the scene), its slide (title, key formula, lead, and the scene when it has one), and one
// slide per derivation panel, stepped one step per press.

/** What a section holds, as the deck needs it. */
export interface SectionShape {
  readonly id: string;
  /** It opens with a predict-then-see checkpoint. */
  readonly poll: boolean;
  /** It has a scene frame. */
  readonly scene: boolean;
  /** Its derivation panels' ids, in order. */
  readonly derivations: readonly string[];
}

/** One slide of the deck. */
export type Slide =
  | { readonly section: string; readonly kind: 'poll' }
  | { readonly section: string; readonly kind: 'scene' | 'text' }
  | { readonly section: string; readonly kind: 'derivation'; readonly derivation: string };

/** The deck of the page's sections, in their order. */
export function planDeck(sections: readonly SectionShape[]): Slide[] {
  return sections.flatMap((s): Slide[] => [
    ...(s.poll ? [{ section: s.id, kind: 'poll' as const }] : []),
    { section: s.id, kind: s.scene ? 'scene' : 'text' },
    ...s.derivations.map((d) => ({ section: s.id, kind: 'derivation' as const, derivation: d })),
  ]);
}

/** How many presses a slide takes: a poll's question and its reveal; a derivation's steps; else one. */
export function pressesOf(slide: Slide, stepsOf: (derivation: string) => number): number {
  if (slide.kind === 'poll') return 2;
  if (slide.kind === 'derivation') return Math.max(1, stepsOf(slide.derivation));
  return 1;
}

/** Where a press goes: a press within the slide, another slide (entered at its first or last press), or nowhere. */
export type DeckMove =
  | { readonly kind: 'press'; readonly press: number }
  | { readonly kind: 'slide'; readonly slide: number; readonly at: 'first' | 'last' }
  | { readonly kind: 'stay' };

/**
 * The move from press `press` of `count` on slide `slide` of `slideCount`: forward takes the next
 * press, then the next slide from its start; backward mirrors it, entering the previous slide at
 * its last press (as the room last saw it).
 */
export function deckMove(
  slide: number,
  press: number,
  count: number,
  slideCount: number,
  dir: 1 | -1,
): DeckMove {
  const next = press + dir;
  if (next >= 0 && next < count) return { kind: 'press', press: next };
  const to = slide + dir;
  if (to < 0 || to >= slideCount) return { kind: 'stay' };
  return { kind: 'slide', slide: to, at: dir === 1 ? 'first' : 'last' };
}

/** The bar's label: "Slide 6/48", with "· step 3/9" on a derivation slide and "· poll" / "· answer" on a poll. */
export function presenterPositionText(
  slide: number,
  slideCount: number,
  kind: Slide['kind'],
  press: number,
  count: number,
): string {
  const head = `Slide ${slide + 1}/${slideCount}`;
  if (kind === 'derivation' && count > 1) return `${head} · step ${press + 1}/${count}`;
  if (kind === 'poll') return `${head} · ${press === 0 ? 'poll: the room answers' : 'answer'}`;
  return head;
}
