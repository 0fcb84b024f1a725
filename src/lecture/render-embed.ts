// Build-time HTML of a section's Embed button: two snippets that show the section alone, one line
// with embed.js (src/course/embed.ts) and a plain iframe with its height listener, and the ids of
// what inside it embeds alone too.
import { escapeHtml } from './html';

/** The iframe snippet for embed id `id` at `src`, with a listener that sizes the frame from its height messages. */
export function embedSnippet(src: string, id: string, title: string): string {
  return (
    `<iframe src="${src}" title="${title.replace(/"/g, '&quot;')}" data-quaternions-embed="${id}" ` +
    `style="width:100%;height:480px;border:0" loading="lazy"></iframe>\n` +
    `<script>addEventListener('message',(e)=>{const m=e.data;if(!m||m.type!=='quaternions:height')return;` +
    `for(const f of document.querySelectorAll('iframe[data-quaternions-embed]'))` +
    `if(f.contentWindow===e.source)f.style.height=m.height+'px';});</script>`
  );
}

/** The one-line snippet: embed.js at `script`, and the element `name` (quaternion-section, …) for `id`. */
export function elementSnippet(script: string, name: string, id: string): string {
  return `<script src="${script}" async></script>\n<${name} id="${id}"></${name}>`;
}

/** One snippet with its label and Copy button. */
function snippetBlock(label: string, title: string, code: string, rows: number): string {
  return (
    `<p>${label}</p>` +
    `<textarea readonly rows="${rows}" aria-label="${escapeHtml(`${label} ${title}`)}">${escapeHtml(code)}</textarea>` +
    `<button type="button" data-action="copy-embed">Copy</button>`
  );
}

/** The Embed details of the section `id` (titled `title`); `others` names what inside it embeds alone ("scene <code>x</code>"). */
export function renderEmbed(id: string, title: string, others: readonly string[] = []): string {
  return (
    `<details class="embed-snippet" data-embed-for="${escapeHtml(id)}"><summary>Embed</summary>` +
    snippetBlock(
      'One line in a course page, with embed.js:',
      title,
      elementSnippet('embed.js', 'quaternion-section', id),
      2,
    ) +
    snippetBlock(
      'Or an iframe, without loading our script:',
      title,
      embedSnippet(`index.html?embed=${id}`, id, title),
      6,
    ) +
    (others.length
      ? `<p>Also embeddable alone (as <code>&lt;quaternion-scene&gt;</code> or <code>&lt;quaternion-derivation&gt;</code>): ${others.join(', ')}.</p>`
      : '') +
    `</details>`
  );
}
