// A slide on any screen: the slide is laid out on a 1920 × 1080 stage (16:9) and zoomed to the
// window, letterboxed, so it looks the same at 1920×1080, 1280×720 and 1024×768. A slide whose
// content needs more room than the stage (a tall derivation step, a scene with many controls) is laid
// out on a larger stage of the same shape and zoomed down as a whole: everything on it keeps its
// size relative to the rest, so nothing is cut off or scrolled, and no text shrinks alone.

/** The stage's size in CSS pixels before zooming: a 16:9 slide. */
export const STAGE = { width: 1920, height: 1080 } as const;

/** A slide is never zoomed below this part of the window's fit (its content would be unreadable). */
const SMALLEST_FIT = 0.45;

/** How much more room `content` needs than `room` gives it, the larger way (1 when it fits; a pixel or two is nothing). */
export function roomNeeded(content: HTMLElement, room: HTMLElement): number {
  const tall = content === room ? content.scrollHeight : content.offsetHeight;
  const wide = content === room ? content.scrollWidth : content.offsetWidth;
  const ratio = (need: number, has: number) => (has > 0 && need > has + 2 ? need / has : 1);
  return Math.max(ratio(tall, room.clientHeight), ratio(wide, room.clientWidth));
}

/** How much wider a typeset formula is than its box (1 when it fits): the width of what KaTeX drew, not of its block. */
export function formulaWidthNeeded(formula: HTMLElement): number {
  const drawn = formula.querySelector('.katex-html');
  if (!drawn) return 1;
  const range = formula.ownerDocument.createRange();
  range.selectNodeContents(drawn);
  const need = range.getBoundingClientRect().width;
  const has = formula.getBoundingClientRect().width;
  return has > 0 && need > has + 2 ? need / has : 1;
}

/**
 * Sizes and zooms `stage` to the window (or to `screen`: a printed page) and, when `needs()` says a
 * part of it needs more room (any value over 1), finds (by halving, six layouts at most) about the
 * largest zoom at which all fit, down to `smallest` of the plain fit.
 */
export function fitStage(
  stage: HTMLElement,
  needs: () => readonly number[],
  screen?: { readonly width: number; readonly height: number },
  smallest = SMALLEST_FIT,
): void {
  const win = stage.ownerDocument.defaultView;
  const into = screen ?? {
    width: win?.innerWidth ?? STAGE.width,
    height: win?.innerHeight ?? STAGE.height,
  };
  const toWindow = Math.min(into.width / STAGE.width, into.height / STAGE.height);
  const fitsAt = (content: number): boolean => {
    stage.style.setProperty('--stage-width', `${Math.round(STAGE.width / content)}px`);
    stage.style.setProperty('--stage-height', `${Math.round(STAGE.height / content)}px`);
    stage.style.setProperty('--stage-zoom', (toWindow * content).toFixed(4));
    return Math.max(roomNeeded(stage, stage), ...needs()) <= 1;
  };
  let content = 1;
  if (!fitsAt(1)) {
    let [fits, tooBig] = [smallest, 1];
    for (let round = 0; round < 5; round++) {
      const mid = (fits + tooBig) / 2;
      if (fitsAt(mid)) fits = mid;
      else tooBig = mid;
    }
    content = fits;
    fitsAt(content);
  }
  stage.dataset.fit = content.toFixed(3);
}

/** Removes what fitStage set. */
export function unfitStage(stage: HTMLElement): void {
  for (const name of ['--stage-width', '--stage-height', '--stage-zoom'])
    stage.style.removeProperty(name);
  delete stage.dataset.fit;
}
