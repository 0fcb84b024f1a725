// The deck on paper: one 16:9 page per slide (presenter.css's `deck` page, 16 × 9 in), each a copy
// of its slide as the deck shows it, with the scene's picture as its slide drew it in place of the
// live canvas, and a derivation's every step. Built into a container that only print shows; each
// page is fitted to the paper as a slide is to a screen (presenter-fit.ts).
import { fitStage } from './presenter-fit';
import type { Slide } from './presenter-state';

/** A printed page in CSS pixels: 16 × 9 inches at 96 px per inch. */
export const DECK_PAGE = { width: 1536, height: 864 } as const;

/** Each scene's picture as its slide last drew it, by frame (presenter.ts keeps them). */
export type Pictures = ReadonlyMap<HTMLElement, HTMLCanvasElement>;

/** A copy of `canvas`'s pixels, kept when its frame leaves the slide. */
export function copyPicture(canvas: HTMLCanvasElement): HTMLCanvasElement {
  const copy = canvas.ownerDocument.createElement('canvas');
  copy.width = canvas.width;
  copy.height = canvas.height;
  copy.getContext('2d')?.drawImage(canvas, 0, 0);
  return copy;
}

/** True once `canvas` holds a picture: a few colours, not one blank fill (sampled small). */
export function drawnOn(canvas: HTMLCanvasElement): boolean {
  const sample = canvas.ownerDocument.createElement('canvas');
  [sample.width, sample.height] = [64, 48];
  const ctx = sample.getContext('2d', { willReadFrequently: true });
  if (!ctx || canvas.width < 2) return false;
  ctx.drawImage(canvas, 0, 0, 64, 48);
  const data = ctx.getImageData(0, 0, 64, 48).data;
  const colours = new Set<number>();
  for (let i = 0; i < data.length; i += 4)
    colours.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
  return colours.size >= 4;
}

/**
 * Resolves with `frame`'s picture once its scene has drawn at its slide's size (mounted, its canvas
 * at that size, and a picture on it), or undefined after 4 s (a scene that cannot draw prints its words).
 */
export function pictureOnSlide(frame: HTMLElement): Promise<HTMLCanvasElement | undefined> {
  const began = performance.now();
  return new Promise((done) => {
    const look = (): void => {
      const canvas = frame.querySelector('canvas');
      const viewport = frame.querySelector<HTMLElement>('.scene-viewport');
      const sized =
        frame.classList.contains('scene-mounted') &&
        canvas !== null &&
        viewport !== null &&
        viewport.clientWidth > 1 &&
        canvas.width >= viewport.clientWidth;
      if (sized && drawnOn(canvas)) done(copyPicture(canvas));
      else if (frame.classList.contains('scene-fault') || performance.now() - began > 4000)
        done(undefined);
      else frame.ownerDocument.defaultView?.requestAnimationFrame(look);
    };
    look();
  });
}

/** A copy of `section` as slide `slide` shows it, without ids (the page keeps its own). */
function pageOf(section: HTMLElement, slide: Slide, pictures: Pictures): HTMLElement {
  const page = section.cloneNode(true) as HTMLElement;
  page.classList.add('deck-page', 'presenting');
  page.dataset.slide = slide.kind;
  page.removeAttribute('style');
  page.querySelector('.presenter-bar')?.remove();
  for (const panel of page.querySelectorAll<HTMLElement>('[data-derivation]'))
    panel.classList.toggle(
      'slide-current',
      slide.kind === 'derivation' && panel.dataset.derivation === slide.derivation,
    );
  // The scene's picture as drawn on its slide (a canvas off its slide holds none), copied in, since
  // a canvas copied is blank.
  const frame = section.querySelector<HTMLElement>(':scope > figure.scene-frame');
  const picture = frame ? pictures.get(frame) : undefined;
  const copy = page.querySelector<HTMLCanvasElement>(':scope > figure.scene-frame canvas');
  if (picture && copy) {
    copy.width = picture.width;
    copy.height = picture.height;
    copy.getContext('2d')?.drawImage(picture, 0, 0);
  }
  // A derivation's slide prints every step.
  for (const step of page.querySelectorAll<HTMLElement>('.slide-current .step')) {
    step.hidden = false;
    step.classList.add('current');
  }
  for (const el of [page, ...page.querySelectorAll('[id]')]) el.removeAttribute('id');
  for (const el of page.querySelectorAll('[aria-labelledby], [aria-describedby], [for]'))
    for (const name of ['aria-labelledby', 'aria-describedby', 'for']) el.removeAttribute(name);
  return page;
}

/**
 * Fills `container` with one page per slide and fits each to the paper; `needs(page)` says what on
 * a page needs more room (the deck's own measure).
 */
export function buildPrintedDeck(
  container: HTMLElement,
  slides: readonly Slide[],
  sectionOf: (slide: Slide) => HTMLElement,
  needs: (page: HTMLElement) => number[],
  pictures: Pictures,
): void {
  container.replaceChildren(...slides.map((slide) => pageOf(sectionOf(slide), slide, pictures)));
  // Laid out (unseen) so that each page can be measured and fitted to the paper.
  container.classList.add('deck-print-measuring');
  for (const page of container.children)
    fitStage(page as HTMLElement, () => needs(page as HTMLElement), DECK_PAGE, 0.3);
  container.classList.remove('deck-print-measuring');
}
