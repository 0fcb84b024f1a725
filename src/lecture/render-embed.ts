// Build-time HTML of a section's Embed button: the iframe snippet that shows the section alone
// (`index.html?embed=<id>`), and the ids of what inside it embeds alone too.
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

/** The Embed details of the section `id` (titled `title`); `others` names what inside it embeds alone ("scene <code>x</code>"). */
export function renderEmbed(id: string, title: string, others: readonly string[] = []): string {
  const snippet = escapeHtml(embedSnippet(`index.html?embed=${id}`, id, title));
  return (
    `<details class="embed-snippet" data-embed-for="${escapeHtml(id)}"><summary>Embed</summary>` +
    `<p>Copy this into a course page to show this section alone:</p>` +
    `<textarea readonly rows="6" aria-label="Embed code for ${escapeHtml(title)}">${snippet}</textarea>` +
    `<button type="button" data-action="copy-embed">Copy</button>` +
    (others.length ? `<p>Also embeddable alone: ${others.join(', ')}.</p>` : '') +
    `</details>`
  );
}
