// The Embed button of each section: fills its snippet with this page's absolute address, and copies it.

/** Points every section's iframe snippet at this page and wires its Copy button. */
export function setUpEmbedSnippets(doc: Document): void {
  const page = `${doc.location.origin}${doc.location.pathname}`;
  for (const details of doc.querySelectorAll<HTMLDetailsElement>('details.embed-snippet')) {
    const area = details.querySelector('textarea');
    if (area) area.value = area.value.replace(/src="index\.html\?/, `src="${page}?`);
    const copy = details.querySelector<HTMLButtonElement>('[data-action="copy-embed"]');
    copy?.addEventListener('click', async () => {
      if (!area) return;
      area.select();
      try {
        await navigator.clipboard.writeText(area.value);
        copy.textContent = 'Copied';
      } catch {
        copy.textContent = 'Selected: press Ctrl+C to copy';
      }
    });
  }
}
