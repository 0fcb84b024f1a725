// Paints a scene's viewport into a 2D canvas, as the page shows it: the WebGL picture, and over it
// the labels, captions, SVG overlays and cards the scene puts in the viewport. A browser cannot
// export an element as an image (an SVG with the HTML inside taints the canvas), so this paints
// what a scene's viewport uses: boxes with solid backgrounds and borders, text, form fields,
// canvases and SVG. It leaves out shadows, gradients and ::before/::after content.

/** What to draw instead of an element: the scene's canvas re-rendered at the picture's scale. */
export type Substitutes = ReadonlyMap<Element, CanvasImageSource>;

/** Where the picture's pixels are: CSS pixels of the page, measured from the painted root. */
interface Frame {
  readonly ctx: CanvasRenderingContext2D;
  readonly left: number;
  readonly top: number;
  readonly scale: number;
}

/** True when a computed colour paints nothing. */
export const paintsNothing = (colour: string): boolean =>
  colour === '' || colour === 'transparent' || /rgba\(.*,\s*0\)$/.test(colour);

/** The canvas font for an element's computed style. */
const fontOf = (s: CSSStyleDeclaration, scale: number): string =>
  `${s.fontStyle} ${s.fontWeight} ${parseFloat(s.fontSize) * scale}px ${s.fontFamily}`;

/** Paints `root` and everything visible in it into `ctx` (sized root's CSS size × scale). */
export async function paintDom(
  ctx: CanvasRenderingContext2D,
  root: HTMLElement,
  scale: number,
  substitutes: Substitutes = new Map(),
): Promise<void> {
  const box = root.getBoundingClientRect();
  const f: Frame = { ctx, left: box.left, top: box.top, scale };
  ctx.save();
  ctx.beginPath();
  ctx.rect(0, 0, box.width * scale, box.height * scale);
  ctx.clip();
  await paintNode(f, root, substitutes);
  ctx.restore();
}

async function paintNode(f: Frame, node: Node, substitutes: Substitutes): Promise<void> {
  if (node.nodeType === Node.TEXT_NODE) return paintText(f, node as Text);
  if (!(node instanceof Element)) return;
  const s = getComputedStyle(node);
  if (s.display === 'none' || s.visibility === 'hidden' || s.opacity === '0') return;
  const rect = node.getBoundingClientRect();
  if (forScreenReadersOnly(s, rect)) return;
  const substitute = substitutes.get(node);
  if (substitute || node instanceof HTMLCanvasElement) {
    if (rect.width > 0 && rect.height > 0)
      drawAt(f, substitute ?? (node as HTMLCanvasElement), rect);
    return;
  }
  if (node instanceof SVGSVGElement) return drawSvg(f, node, rect);
  paintBox(f, s, rect);
  if (node instanceof HTMLInputElement || node instanceof HTMLSelectElement) {
    return paintField(f, node, s, rect);
  }
  for (const child of node.childNodes) await paintNode(f, child, substitutes);
}

/** True for text kept for screen readers only (the page's .visually-hidden: clipped to 1 px). */
function forScreenReadersOnly(s: CSSStyleDeclaration, rect: DOMRect): boolean {
  return (
    (s.clip !== 'auto' && s.clip !== '') ||
    (rect.width <= 1 && rect.height <= 1 && s.overflow === 'hidden')
  );
}

/** Draws an image source over `rect` (page CSS pixels). */
function drawAt(f: Frame, source: CanvasImageSource, rect: DOMRect): void {
  const { ctx, scale } = f;
  ctx.drawImage(
    source,
    (rect.left - f.left) * scale,
    (rect.top - f.top) * scale,
    rect.width * scale,
    rect.height * scale,
  );
}

/** An element's background and its solid borders, side by side (a left rule, a full frame). */
function paintBox(f: Frame, s: CSSStyleDeclaration, rect: DOMRect): void {
  const { ctx, scale } = f;
  const x = (rect.left - f.left) * scale;
  const y = (rect.top - f.top) * scale;
  const w = rect.width * scale;
  const h = rect.height * scale;
  if (w <= 0 || h <= 0) return;
  if (!paintsNothing(s.backgroundColor)) {
    ctx.fillStyle = s.backgroundColor;
    ctx.beginPath();
    ctx.roundRect(x, y, w, h, parseFloat(s.borderTopLeftRadius) * scale || 0);
    ctx.fill();
  }
  const sides = [
    [s.borderTopWidth, s.borderTopStyle, s.borderTopColor, x, y, w, 0],
    [s.borderBottomWidth, s.borderBottomStyle, s.borderBottomColor, x, y + h, w, 0],
    [s.borderLeftWidth, s.borderLeftStyle, s.borderLeftColor, x, y, 0, h],
    [s.borderRightWidth, s.borderRightStyle, s.borderRightColor, x + w, y, 0, h],
  ] as const;
  for (const [width, style, colour, sx, sy, sw, sh] of sides) {
    const t = parseFloat(width) * scale;
    if (!t || style === 'none' || paintsNothing(colour)) continue;
    ctx.fillStyle = colour;
    // Inside the box: a top or left border starts at its edge, a bottom or right one ends there.
    ctx.fillRect(
      sw ? sx : sx - (sx > x ? t : 0),
      sh ? sy : sy - (sy > y ? t : 0),
      sw || t,
      sh || t,
    );
  }
}

/** A text field or select: its value, where the browser writes it. */
function paintField(
  f: Frame,
  field: HTMLInputElement | HTMLSelectElement,
  s: CSSStyleDeclaration,
  rect: DOMRect,
): void {
  const { ctx, scale } = f;
  if (field instanceof HTMLInputElement && (field.type === 'checkbox' || field.type === 'radio')) {
    return paintTick(f, field, s, rect);
  }
  if (field instanceof HTMLInputElement && field.type === 'range') return;
  const text =
    field instanceof HTMLSelectElement ? (field.selectedOptions[0]?.text ?? '') : field.value;
  ctx.font = fontOf(s, scale);
  ctx.fillStyle = s.color;
  ctx.textBaseline = 'middle';
  const x = rect.left - f.left + parseFloat(s.paddingLeft) + parseFloat(s.borderLeftWidth);
  ctx.fillText(text, x * scale, (rect.top - f.top + rect.height / 2) * scale);
}

/** A radio button (a ring, with a dot when chosen) or a checkbox (a box, with a tick when checked). */
function paintTick(f: Frame, field: HTMLInputElement, s: CSSStyleDeclaration, rect: DOMRect): void {
  const { ctx, scale } = f;
  const size = Math.min(rect.width, rect.height) * scale;
  const x = (rect.left - f.left) * scale + (rect.width * scale - size) / 2;
  const y = (rect.top - f.top) * scale + (rect.height * scale - size) / 2;
  const ink = paintsNothing(s.accentColor) || s.accentColor === 'auto' ? s.color : s.accentColor;
  ctx.lineWidth = Math.max(1, scale);
  ctx.strokeStyle = ink;
  ctx.fillStyle = ink;
  ctx.beginPath();
  if (field.type === 'radio')
    ctx.arc(x + size / 2, y + size / 2, size / 2 - scale / 2, 0, 2 * Math.PI);
  else ctx.roundRect(x + scale / 2, y + scale / 2, size - scale, size - scale, 2 * scale);
  ctx.stroke();
  if (!field.checked) return;
  ctx.beginPath();
  if (field.type === 'radio') ctx.arc(x + size / 2, y + size / 2, size / 4, 0, 2 * Math.PI);
  else ctx.roundRect(x + size / 4, y + size / 4, size / 2, size / 2, scale);
  ctx.fill();
}

/** A text node in its parent's font and colour: whole on one line, word by word where it wraps. */
function paintText(f: Frame, node: Text): void {
  const parent = node.parentElement;
  const text = node.data;
  if (!parent || !text.trim()) return;
  const s = getComputedStyle(parent);
  const { ctx, scale } = f;
  ctx.font = fontOf(s, scale);
  ctx.fillStyle = s.color;
  ctx.textBaseline = 'alphabetic';
  const range = node.ownerDocument.createRange();
  range.selectNodeContents(node);
  const wraps = range.getClientRects().length > 1;
  const struck = /line-through/.test(lineDecoration(parent));
  const preserved = s.whiteSpace.startsWith('pre') || s.whiteSpace === 'break-spaces';
  // One line keeps its inner spaces as the page shows them; a wrapped node goes word by word.
  const pieces = wraps ? text.matchAll(/\S+/g) : text.matchAll(/\S(?:.*\S)?/gs);
  for (const piece of pieces) {
    range.setStart(node, piece.index);
    range.setEnd(node, piece.index + piece[0].length);
    const r = range.getBoundingClientRect();
    if (r.width === 0) continue;
    const shown = preserved ? piece[0] : piece[0].replace(/\s+/g, ' ');
    const metrics = ctx.measureText(shown);
    // A text box spans the font's ascent and descent: the baseline is its ascent below the top.
    const ascent = metrics.fontBoundingBoxAscent / scale;
    const descent = metrics.fontBoundingBoxDescent / scale;
    const baseline = r.top - f.top + (r.height - ascent - descent) / 2 + ascent;
    ctx.fillText(shown, (r.left - f.left) * scale, baseline * scale);
    if (struck) {
      const middle = (r.top - f.top + r.height / 2) * scale;
      ctx.fillRect((r.left - f.left) * scale, middle, r.width * scale, Math.max(1, scale));
    }
  }
}

/** The text-decoration lines an element's text shows: its own, or one drawn by an ancestor. */
function lineDecoration(el: Element): string {
  for (let at: Element | null = el; at; at = at.parentElement) {
    const line = getComputedStyle(at).textDecorationLine;
    if (line !== 'none') return line;
  }
  return 'none';
}

/** SVG style properties a drawing depends on, copied onto the clone (an SVG image sees no page CSS). */
const SVG_PROPERTIES = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-dasharray',
  'stroke-linecap',
  'stroke-linejoin',
  'opacity',
  'display',
  'visibility',
  'font-family',
  'font-size',
  'font-weight',
  'font-style',
  'text-anchor',
  'dominant-baseline',
  'paint-order',
  'color',
];

/** An SVG element as an image: a clone carrying its computed styles, decoded and drawn. */
async function drawSvg(f: Frame, svg: SVGSVGElement, rect: DOMRect): Promise<void> {
  if (rect.width === 0 || rect.height === 0) return;
  const clone = svg.cloneNode(true) as SVGSVGElement;
  const originals = [svg, ...svg.querySelectorAll('*')];
  const copies = [clone, ...clone.querySelectorAll('*')];
  originals.forEach((el, i) => {
    const s = getComputedStyle(el);
    const style = SVG_PROPERTIES.map((p) => `${p}:${s.getPropertyValue(p)}`).join(';');
    copies[i]!.setAttribute('style', style);
  });
  clone.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  clone.setAttribute('width', String(rect.width));
  clone.setAttribute('height', String(rect.height));
  const blob = new Blob([new XMLSerializer().serializeToString(clone)], { type: 'image/svg+xml' });
  const url = URL.createObjectURL(blob);
  try {
    const image = new Image();
    image.src = url;
    await image.decode();
    drawAt(f, image, rect);
  } finally {
    URL.revokeObjectURL(url);
  }
}
