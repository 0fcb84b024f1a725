/**
 * The table of contents: it marks the section the reader is in, and on narrow screens (below
 * 1500 px, where it sits above the lecture) it folds away and has a way back.
 */

/** Where the contents stop sitting beside the lecture (main.css's breakpoint). */
const NARROW = '(max-width: 1499px)';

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
  markCurrentSection(doc, nav);
  const narrow = win.matchMedia(NARROW);
  // Folded as written; beside the lecture it opens (that moves nothing), and above it only when
  // the address names a place (the jump there follows).
  if (!narrow.matches || hash) toc.open = true;
  toc.addEventListener('click', (event) => {
    if (narrow.matches && (event.target as Element).closest('a[href^="#"]')) toc.open = false;
  });
  const back = doc.querySelector<HTMLAnchorElement>('a.to-contents');
  if (!back) return;
  back.addEventListener('click', (event) => {
    toc.open = true;
    // The jump itself, at once: from deep in the page the browser's own (smooth) scroll to the
    // fragment ran long under load and could end far from the contents. The address follows, and
    // the page's hashchange handler (main.ts landOnHash) lands there and keeps landing while
    // scenes above move things.
    event.preventDefault();
    history.pushState(null, '', '#contents');
    nav.scrollIntoView({ block: 'start', behavior: 'instant' });
    win.dispatchEvent(new HashChangeEvent('hashchange'));
  });
  // Shown only while the contents are off screen (beside the lecture they never are: main.css
  // also hides the link there).
  new win.IntersectionObserver(([entry]) => {
    back.hidden = entry?.isIntersecting ?? true;
  }).observe(nav);
}

/** How far down the screen the reading line sits: the section across it is the one being read. */
const READING_LINE = 0.3;

/**
 * Marks the contents' link to the section that crosses the reading line (aria-current; main.css
 * sets it bold on a tint, so not by colour alone). Between two sections, in a part's heading, the
 * mark stays where it was; above the first section there is none. Beside the lecture, the
 * contents scroll to keep the mark in sight.
 */
function markCurrentSection(doc: Document, nav: HTMLElement): void {
  const win = doc.defaultView;
  if (!win) return;
  const links = new Map<string, HTMLAnchorElement>();
  for (const a of nav.querySelectorAll<HTMLAnchorElement>('a[href^="#"]'))
    links.set(decodeURIComponent(a.hash.slice(1)), a);
  const sections = Array.from(
    doc.querySelectorAll<HTMLElement>('[data-section], [data-appendix]'),
  ).filter((s) => links.has(s.id));
  let current: HTMLAnchorElement | undefined;
  const unmark = (): void => {
    current?.removeAttribute('aria-current');
    current = undefined;
  };
  const mark = (id: string): void => {
    const link = links.get(id);
    if (!link || link === current) return;
    unmark();
    link.setAttribute('aria-current', 'location');
    current = link;
    // Only the contents' own box scrolls (never the page), and only when it scrolls at all.
    if (nav.scrollHeight > nav.clientHeight) {
      const box = nav.getBoundingClientRect();
      const at = link.getBoundingClientRect();
      if (at.top < box.top || at.bottom > box.bottom)
        nav.scrollTop += at.top - box.top - box.height / 2;
    }
  };
  const band = `-${READING_LINE * 100}% 0px -${(1 - READING_LINE) * 100 - 1}% 0px`;
  const observer = new win.IntersectionObserver(
    (entries) => {
      const crossing = entries.filter((e) => e.isIntersecting);
      const last = crossing[crossing.length - 1];
      if (last) mark(last.target.id);
      // Above the first section (the page's opening) no section is being read yet.
      else if ((sections[0]?.getBoundingClientRect().top ?? 0) > win.innerHeight * READING_LINE)
        unmark();
    },
    { rootMargin: band },
  );
  for (const section of sections) observer.observe(section);
}
