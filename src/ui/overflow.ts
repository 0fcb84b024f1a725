// Wide formulas scroll sideways on small screens; a scrolling formula gets a tab stop so keyboard
// users can scroll it too (and loses it when it fits again). Each formula is observed on its own,
// so formulas laid out late (content-visibility) are handled when they appear.

const SCROLLERS = '.formula, .step-tex';
const LABEL = 'Formula (scrolls sideways)';

function apply(el: Element, overflows: boolean): void {
  const marked = el.getAttribute('aria-label') === LABEL;
  if (overflows && !marked && !el.hasAttribute('tabindex')) {
    el.setAttribute('tabindex', '0');
    el.setAttribute('role', 'group');
    el.setAttribute('aria-label', LABEL);
  } else if (!overflows && marked) {
    el.removeAttribute('tabindex');
    el.removeAttribute('role');
    el.removeAttribute('aria-label');
  }
}

/** What watches the formulas: `watch` adds the formulas of content that enters the page later. */
export interface OverflowWatcher {
  watch(root: ParentNode): void;
}

/** Keeps the formulas' tab stops in step with their overflow, now and whenever their size changes. */
export function watchOverflow(root: ParentNode): OverflowWatcher {
  const observer = new ResizeObserver((entries) => {
    // Read every size first, then write, so the page is laid out once.
    const results = entries.map(
      (e) => [e.target, e.target.scrollWidth > e.target.clientWidth + 1] as const,
    );
    for (const [el, overflows] of results) apply(el, overflows);
  });
  const watch = (within: ParentNode): void => {
    for (const el of within.querySelectorAll(SCROLLERS)) observer.observe(el);
  };
  watch(root);
  return { watch };
}
