// The run-time half of deferred content (src/lecture/html.ts `deferred`): an element marked
// data-deferred holds its content as the text of a <noscript>, parsed the first time it is shown.

/** Makes `el`'s deferred content its DOM, once; false when it was not deferred (or is open already). */
export function openDeferred(el: Element): boolean {
  if (!el.hasAttribute('data-deferred')) return false;
  el.innerHTML = el.querySelector(':scope > noscript')?.textContent ?? '';
  el.removeAttribute('data-deferred');
  return true;
}
