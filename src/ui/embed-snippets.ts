// The Embed button of each section: fills its snippets with this page's absolute address (the
// iframe's index.html, the element's embed.js beside it), and copies each.

import { writeClipboard } from '../widgets/clipboard';

/** Points every section's snippets at this page and wires their Copy buttons. */
export function setUpEmbedSnippets(doc: Document): void {
  const page = `${doc.location.origin}${doc.location.pathname}`;
  const script = new URL('embed.js', page).href;
  for (const details of doc.querySelectorAll<HTMLDetailsElement>('details.embed-snippet')) {
    for (const area of details.querySelectorAll('textarea')) {
      area.value = area.value
        .replace(/src="index\.html\?/, `src="${page}?`)
        .replace(/src="embed\.js"/, `src="${script}"`);
      const copy = area.nextElementSibling;
      if (!(copy instanceof HTMLButtonElement) || copy.dataset.action !== 'copy-embed') continue;
      copy.addEventListener('click', async () => {
        area.select();
        copy.textContent = (await writeClipboard(doc, area.value))
          ? 'Copied'
          : 'Selected: press Ctrl+C to copy';
      });
    }
  }
}
