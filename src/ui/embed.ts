// Embed mode: `index.html?embed=<id>` shows one scene, derivation panel or section alone, without
// the page's chrome, and tells the parent page its height so a course page can size the iframe.
//
// The message, posted to window.parent on load and whenever the content's height changes:
//   { type: 'quaternions:height', id: '<embed id>', height: <CSS pixels, integer> }
import { embedIds, readPageIndex, resolveEmbed } from './page-index';

/** The `type` of the height message. */
export const HEIGHT_MESSAGE_TYPE = 'quaternions:height';

/** The message an embedded page posts to its parent. */
export interface HeightMessage {
  readonly type: typeof HEIGHT_MESSAGE_TYPE;
  readonly id: string;
  readonly height: number;
}

/** The embed id in a query string (`?embed=x`), or null when the page is not embedded. */
export function embedIdFrom(search: string): string | null {
  return new URLSearchParams(search).get('embed');
}

function escape(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

function unknownIdMessage(id: string, doc: Document): string {
  const ids = embedIds(readPageIndex(doc));
  const list = (title: string, values: string[]): string =>
    values.length
      ? `<h2>${title}</h2><ul class="id-list">${values.map((v) => `<li><code>${escape(v)}</code></li>`).join('')}</ul>`
      : '';
  return (
    `<div class="embed-error" role="alert"><h1>Nothing to embed with the id “${escape(id)}”</h1>` +
    `<p>Use <code>index.html?embed=&lt;id&gt;</code> with one of these ids:</p>` +
    list('Scenes', ids.scenes) +
    list('Derivations', ids.derivations) +
    list('Sections', ids.sections) +
    list('Checkpoints', ids.checkpoints) +
    list('Self-tests', ids.quizzes) +
    `</div>`
  );
}

/**
 * Replaces the page with the embedded element alone (or with a message listing the valid ids)
 * and starts posting its height. Returns the element shown.
 */
export function enterEmbed(doc: Document, id: string): HTMLElement {
  const target = resolveEmbed(id, readPageIndex(doc));
  const root = doc.createElement('main');
  root.className = 'embed-root';
  root.id = 'app';
  if (target) {
    const selector =
      target.kind === 'scene'
        ? `[data-scene="${CSS.escape(target.id)}"]`
        : target.kind === 'derivation'
          ? `[data-derivation="${CSS.escape(target.id)}"]`
          : target.kind === 'predict'
            ? `[data-predict="${CSS.escape(target.id)}"]`
            : target.kind === 'quiz'
              ? `[data-quiz="${CSS.escape(target.id)}"]`
              : `[data-section="${CSS.escape(target.id)}"], [data-appendix="${CSS.escape(target.id)}"]`;
    const element = doc.querySelector<HTMLElement>(selector);
    if (element) root.append(element);
    root.dataset.embedKind = target.kind;
  } else {
    root.innerHTML = unknownIdMessage(id, doc);
  }
  for (const child of Array.from(doc.body.children)) if (child.tagName !== 'SCRIPT') child.remove();
  doc.body.prepend(root);
  doc.documentElement.classList.add('embed');
  doc.documentElement.classList.remove('embed-pending');
  postHeights(root, target ? id : `unknown:${id}`);
  return root;
}

/** Posts the content height to the parent now and after every change in size. */
function postHeights(root: HTMLElement, id: string): void {
  let last = -1;
  const post = (): void => {
    const height = Math.ceil(root.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    const message: HeightMessage = { type: HEIGHT_MESSAGE_TYPE, id, height };
    if (window.parent !== window) window.parent.postMessage(message, '*');
    root.dataset.postedHeight = String(height);
  };
  new ResizeObserver(post).observe(root);
  post();
}
