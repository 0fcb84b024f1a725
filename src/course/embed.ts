// embed.js: what a course page loads with one tag to embed a part of this explainer:
//   <script src="https://example.org/quaternions/embed.js" async></script>
//   <quaternion-scene id="arcball"></quaternion-scene>
//   <quaternion-derivation id="polar-multiplication"></quaternion-derivation>
//   <quaternion-section id="uniqueness"></quaternion-section>
// Each element makes the iframe of index.html?embed=<id> beside this script, sizes it from the
// embedded page's height messages (src/ui/embed.ts), and passes its `state` attribute ("calc-q1=0,1,0,0")
// into the embedded page's query, where a scene reads its URL state. It runs on the course page, on
// another origin: it imports nothing (the build writes it alone, as dist/embed.js), and it trusts only
// messages from the explainer's own origin. Load it as a classic script: it finds the explainer from
// its own address.

/** The embedded page's height message type (src/ui/embed.ts HEIGHT_MESSAGE_TYPE; a test keeps them equal). */
export const HEIGHT_MESSAGE = 'quaternions:height';

/** The element names this script defines: one per kind of embed id, all alike. */
export const ELEMENT_NAMES = [
  'quaternion-scene',
  'quaternion-derivation',
  'quaternion-section',
] as const;

/** The embedded page's address for `id`, with the `state` query (never its own `embed`) added. */
export function embedUrl(app: URL, id: string, state: string | null): URL {
  const url = new URL(app.href);
  for (const [key, value] of new URLSearchParams(state ?? ''))
    if (key !== 'embed') url.searchParams.set(key, value);
  url.searchParams.set('embed', id);
  return url;
}

/** Defines the elements on `win`, for the explainer at `app` (its index.html). */
export function defineEmbeds(win: Window & typeof globalThis, app: URL): void {
  class QuaternionEmbed extends win.HTMLElement {
    static observedAttributes = ['id', 'state', 'title'];
    frame: HTMLIFrameElement | null = null;

    connectedCallback(): void {
      this.render();
    }

    attributeChangedCallback(): void {
      if (this.frame) this.render();
    }

    render(): void {
      const id = this.getAttribute('id') ?? '';
      const frame = this.frame ?? win.document.createElement('iframe');
      const src = embedUrl(app, id, this.getAttribute('state')).href;
      if (frame.src !== src) frame.src = src;
      frame.title = this.getAttribute('title') ?? `Quaternions, interactively: ${id}`;
      frame.loading = 'lazy';
      frame.style.cssText = `display:block;width:100%;border:0;height:${frame.style.height || '480px'}`;
      if (!this.frame) {
        this.frame = frame;
        this.append(frame);
      }
    }
  }
  for (const name of ELEMENT_NAMES)
    if (!win.customElements.get(name))
      win.customElements.define(name, class extends QuaternionEmbed {});

  win.addEventListener('message', (e: MessageEvent) => {
    if (e.origin !== app.origin) return;
    const m = e.data as { type?: unknown; height?: unknown } | null;
    if (!m || m.type !== HEIGHT_MESSAGE || typeof m.height !== 'number' || !(m.height >= 0)) return;
    for (const frame of win.document.querySelectorAll<HTMLIFrameElement>(
      ELEMENT_NAMES.map((n) => `${n} > iframe`).join(', '),
    )) {
      if (frame.contentWindow === e.source) frame.style.height = `${Math.ceil(m.height)}px`;
    }
  });
}

// As loaded by a course page: the explainer is the index.html beside this script.
const script =
  typeof document === 'undefined' ? null : (document.currentScript as HTMLScriptElement | null);
if (script?.src) defineEmbeds(window, new URL('index.html', script.src));
