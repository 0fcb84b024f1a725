// Reads the pixels of a PNG the app saved (8-bit RGB or RGBA, not interlaced: what Chromium's
// canvas.toBlob writes), so a test can ask whether a picture is blank.
import { inflateSync } from 'node:zlib';
import { pngChunks, pngSize } from '../../src/host/picture/png-text';

/** A decoded picture: width, height, and one RGBA number per pixel by rows. */
export interface Pixels {
  width: number;
  height: number;
  rgba: Uint32Array;
}

/** The Paeth predictor of the PNG specification. */
function paeth(a: number, b: number, c: number): number {
  const p = a + b - c;
  const pa = Math.abs(p - a);
  const pb = Math.abs(p - b);
  const pc = Math.abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/** Decodes `png`'s pixels. */
export function decodePng(png: Uint8Array): Pixels {
  const { width, height } = pngSize(png);
  const chunks = pngChunks(png);
  const header = chunks[0]!.data;
  const [depth, colour, , , interlace] = header.subarray(8);
  if (depth !== 8 || (colour !== 2 && colour !== 6) || interlace !== 0)
    throw new Error(
      `unsupported PNG: depth ${depth}, colour type ${colour}, interlace ${interlace}`,
    );
  const bpp = colour === 6 ? 4 : 3;
  const data = inflateSync(
    Buffer.concat(chunks.filter((c) => c.type === 'IDAT').map((c) => c.data)),
  );
  const stride = width * bpp;
  const out = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = data[y * (stride + 1)]!;
    const row = data.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= bpp ? out[y * stride + x - bpp]! : 0;
      const b = y > 0 ? out[(y - 1) * stride + x]! : 0;
      const c = x >= bpp && y > 0 ? out[(y - 1) * stride + x - bpp]! : 0;
      const predicted = [0, a, b, (a + b) >> 1, paeth(a, b, c)][filter];
      if (predicted === undefined) throw new Error(`bad PNG filter ${filter} on row ${y}`);
      out[y * stride + x] = (row[x]! + predicted) & 0xff;
    }
  }
  const rgba = new Uint32Array(width * height);
  for (let i = 0; i < rgba.length; i++) {
    const p = i * bpp;
    rgba[i] =
      ((out[p]! << 24) |
        (out[p + 1]! << 16) |
        (out[p + 2]! << 8) |
        (bpp === 4 ? out[p + 3]! : 255)) >>>
      0;
  }
  return { width, height, rgba };
}

/** How many different colours the rows from `top` to `bottom` (exclusive) hold. */
export function coloursIn(pixels: Pixels, top = 0, bottom = pixels.height): number {
  return new Set(pixels.rgba.subarray(top * pixels.width, bottom * pixels.width)).size;
}
