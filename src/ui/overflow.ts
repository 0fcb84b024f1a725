// Wide formulas scroll sideways on small screens; a scrolling formula gets a tab stop so keyboard
// users can scroll it too (and loses it when it fits again).

const SCROLLERS = '.formula, .step-tex';

function update(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>(SCROLLERS)) {
    const overflows = el.scrollWidth > el.clientWidth + 1;
    if (overflows && !el.hasAttribute('tabindex')) {
      el.tabIndex = 0;
      el.setAttribute('role', 'group');
      el.setAttribute('aria-label', 'Formula (scrolls sideways)');
    } else if (!overflows && el.getAttribute('aria-label') === 'Formula (scrolls sideways)') {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
  }
}

/** Keeps the formulas' tab stops in step with their overflow, now and on every resize. */
export function watchOverflow(doc: Document): void {
  let pending = 0;
  const schedule = (): void => {
    cancelAnimationFrame(pending);
    pending = requestAnimationFrame(() => update(doc));
  };
  addEventListener('resize', schedule);
  new ResizeObserver(schedule).observe(doc.body);
  update(doc);
}
