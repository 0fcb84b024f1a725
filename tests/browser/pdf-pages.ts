// Reads a PDF the browser printed, page by page: its text (whitespace removed, since PDF text comes
// in runs whose spacing is the printer's guess) and the raster pictures drawn on it. pdf.js runs
// here in Node with no canvas: text and images are decoded, nothing is rendered.
import { getDocument, OPS } from 'pdfjs-dist/legacy/build/pdf.mjs';

/** A raster image drawn on a page: its pixel size and how many different colours it holds. */
export interface PdfPicture {
  width: number;
  height: number;
  colours: number;
}

/** One printed page. */
export interface PdfPage {
  /** The page's text in reading order, with every whitespace character removed. */
  text: string;
  pictures: PdfPicture[];
}

/** Text compared the way PdfPage.text holds it: without whitespace. */
export const squeezed = (text: string): string => text.replace(/\s+/g, '');

/** Distinct colours of decoded image data (RGB or RGBA bytes), counted up to `cap`. */
function colourCount(data: Uint8Array | Uint8ClampedArray, channels: number, cap = 64): number {
  const seen = new Set<number>();
  for (let i = 0; i + channels <= data.length && seen.size < cap; i += channels * 7)
    seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
  return seen.size;
}

/** Every page of `pdf`, with its text and its pictures of at least `minWidth` pixels across. */
export async function readPdf(pdf: Uint8Array, minWidth: number): Promise<PdfPage[]> {
  const doc = await getDocument({ data: pdf, isEvalSupported: false, verbosity: 0 }).promise;
  const pages: PdfPage[] = [];
  for (let n = 1; n <= doc.numPages; n++) {
    const page = await doc.getPage(n);
    const text = (await page.getTextContent()).items.map((item) => ('str' in item ? item.str : ''));
    const ops = await page.getOperatorList();
    const names = new Set<string>();
    ops.fnArray.forEach((fn, i) => {
      if (fn === OPS.paintImageXObject) names.add(String((ops.argsArray[i] as unknown[])[0]));
    });
    const pictures: PdfPicture[] = [];
    for (const name of names) {
      const image = await new Promise<{
        width: number;
        height: number;
        kind: number;
        data: Uint8Array;
      }>((resolve) => page.objs.get(name, resolve));
      if (image.width < minWidth) continue; // a label's or a dot's few pixels, not a scene
      const channels = image.data.length / (image.width * image.height);
      pictures.push({
        width: image.width,
        height: image.height,
        colours: colourCount(image.data, channels),
      });
    }
    pages.push({ text: squeezed(text.join('')), pictures });
    page.cleanup();
  }
  await doc.destroy();
  return pages;
}
