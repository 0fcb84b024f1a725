// The picture "Save picture" makes: the scene's title, its picture painted at 2×, and its readouts
// under it, on the page's own colours. Sized in the page's CSS pixels, then drawn at `scale`.
import { paintDom, paintsNothing, type Substitutes } from './paint-dom';

/** What a scene's picture is made of (read from its frame when the reader asks for it). */
export interface PictureParts {
  readonly title: string;
  /** The element painted as the picture (a scene's viewport, or a dom scene's whole body). */
  readonly picture: HTMLElement;
  /** One line per readout, as the scene's controls show them. */
  readonly readouts: readonly string[];
  /** The WebGL canvas re-rendered at `scale` (drawn in place of the on-screen canvas). */
  readonly substitutes: Substitutes;
  readonly scale: number;
}

/** Space around the title and readouts, and their fonts (CSS pixels). */
const PAD = 12;
const TITLE_FONT = { size: 18, line: 26, weight: 700 };
const READOUT_FONT = { size: 14, line: 20 };
const SANS = 'system-ui, sans-serif';
const MONO = 'ui-monospace, monospace';

/** Lines of `text` no wider than `width` in the context's font (breaking at spaces, then anywhere). */
export function wrapLines(ctx: CanvasRenderingContext2D, text: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(/(?<=\s)/)) {
    if (line && ctx.measureText(line + word.trimEnd()).width > width) {
      lines.push(line.trimEnd());
      line = '';
    }
    line += word;
    while (ctx.measureText(line.trimEnd()).width > width && line.length > 1) {
      let cut = line.length - 1;
      while (cut > 1 && ctx.measureText(line.slice(0, cut)).width > width) cut--;
      lines.push(line.slice(0, cut));
      line = line.slice(cut);
    }
  }
  if (line.trim()) lines.push(line.trimEnd());
  return lines;
}

/** Composes the picture into a new canvas: title band, picture, readouts. */
export async function composePicture(parts: PictureParts): Promise<HTMLCanvasElement> {
  const doc = parts.picture.ownerDocument;
  const { scale } = parts;
  const width = Math.round(parts.picture.getBoundingClientRect().width);
  const height = Math.round(parts.picture.getBoundingClientRect().height);
  const page = getComputedStyle(doc.body);
  const canvas = doc.createElement('canvas');
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser gave no 2D canvas');
  const font = (size: number, family: string, weight = 400) =>
    `${weight} ${size * scale}px ${family}`;

  // Measure first: the canvas's height depends on how the title and readouts wrap.
  const textWidth = (width - 2 * PAD) * scale;
  ctx.font = font(TITLE_FONT.size, SANS, TITLE_FONT.weight);
  const title = wrapLines(ctx, parts.title, textWidth);
  ctx.font = font(READOUT_FONT.size, MONO);
  const readouts = parts.readouts.flatMap((r) => wrapLines(ctx, r, textWidth));
  const titleHeight = PAD + title.length * TITLE_FONT.line + PAD / 2;
  const readoutHeight = readouts.length ? PAD / 2 + readouts.length * READOUT_FONT.line + PAD : 0;
  canvas.width = width * scale;
  canvas.height = Math.round((titleHeight + height + readoutHeight) * scale);

  ctx.fillStyle = paintsNothing(page.backgroundColor) ? '#ffffff' : page.backgroundColor;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = page.color;
  ctx.textBaseline = 'top';
  ctx.font = font(TITLE_FONT.size, SANS, TITLE_FONT.weight);
  title.forEach((line, i) => ctx.fillText(line, PAD * scale, (PAD + i * TITLE_FONT.line) * scale));

  ctx.save();
  ctx.translate(0, titleHeight * scale);
  await paintDom(ctx, parts.picture, scale, parts.substitutes);
  ctx.restore();

  ctx.fillStyle = page.color;
  ctx.textBaseline = 'top';
  ctx.font = font(READOUT_FONT.size, MONO);
  const top = titleHeight + height + PAD / 2;
  readouts.forEach((line, i) =>
    ctx.fillText(line, PAD * scale, (top + i * READOUT_FONT.line) * scale),
  );
  return canvas;
}
