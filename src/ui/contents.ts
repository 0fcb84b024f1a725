/** The table of contents on narrow screens (below 1100 px, where it sits above the lecture). */

/** Where the contents stop sitting beside the lecture (main.css's breakpoint). */
const NARROW = '(max-width: 1099px)';

/**
 * On a narrow screen the contents start folded, so the lecture is the first thing on screen, unless
 * the address names a place; they fold again when a link in them is tapped (before the jump, so it
 * lands where the link points). Once they have scrolled away, a "Contents" link in the screen's
 * corner leads back to them, unfolded.
 */
export function setUpContents(doc: Document, hash: string): void {
  const win = doc.defaultView;
  const nav = doc.querySelector<HTMLElement>('nav.toc');
  const toc = nav?.querySelector<HTMLDetailsElement>('.toc-details');
  if (!win || !nav || !toc) return;
  const narrow = win.matchMedia(NARROW);
  if (narrow.matches && !hash) toc.open = false;
  toc.addEventListener('click', (event) => {
    if (narrow.matches && (event.target as Element).closest('a[href^="#"]')) toc.open = false;
  });
  const back = doc.querySelector<HTMLAnchorElement>('a.to-contents');
  if (!back) return;
  back.addEventListener('click', () => {
    toc.open = true;
  });
  // Shown only while the contents are off screen (beside the lecture they never are: main.css
  // also hides the link there).
  new win.IntersectionObserver(([entry]) => {
    back.hidden = entry?.isIntersecting ?? true;
  }).observe(nav);
}
