// Text inside a PNG file: "Save picture" writes the scene's title and readouts into the file as
// iTXt chunks (UTF-8), so a picture pasted into slides still says what it shows. Pure bytes: no DOM.

/** The 8 bytes every PNG file starts with. */
const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** The CRC-32 table of the PNG specification (polynomial 0xEDB88320). */
const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

/** CRC-32 of `bytes`, as a PNG chunk's last four bytes carry it (over type and data). */
export function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** Why bytes are not a PNG this module can read. */
export class NotAPngError extends Error {
  constructor(why: string) {
    super(`Not a PNG file: ${why}`);
    this.name = 'NotAPngError';
  }
}

/** One chunk of a PNG file. */
export interface PngChunk {
  readonly type: string;
  readonly data: Uint8Array;
}

/** The chunks of a PNG file, in order (throws NotAPngError on anything else). */
export function pngChunks(png: Uint8Array): PngChunk[] {
  if (png.length < 8 || SIGNATURE.some((b, i) => png[i] !== b))
    throw new NotAPngError('no signature');
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  const chunks: PngChunk[] = [];
  for (let at = 8; at < png.length;) {
    if (at + 12 > png.length) throw new NotAPngError('a chunk runs past the end');
    const length = view.getUint32(at);
    const type = String.fromCharCode(...png.subarray(at + 4, at + 8));
    if (at + 12 + length > png.length) throw new NotAPngError(`chunk ${type} runs past the end`);
    chunks.push({ type, data: png.subarray(at + 8, at + 8 + length) });
    at += 12 + length;
  }
  return chunks;
}

/** A chunk as bytes: length, type, data, CRC. */
function chunkBytes(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

/** An iTXt chunk's data: keyword, no compression, no language, UTF-8 text. */
function itxtData(keyword: string, text: string): Uint8Array {
  const encoder = new TextEncoder();
  const head = encoder.encode(keyword);
  const body = encoder.encode(text);
  const out = new Uint8Array(head.length + 5 + body.length);
  out.set(head, 0); // then: NUL, compression flag 0, method 0, empty language NUL, empty keyword NUL
  out.set(body, head.length + 5);
  return out;
}

/** `png` with one iTXt chunk per entry (keyword → text) after its header chunk. */
export function withText(png: Uint8Array, entries: Readonly<Record<string, string>>): Uint8Array {
  const chunks = pngChunks(png);
  if (chunks[0]?.type !== 'IHDR') throw new NotAPngError('the first chunk is not IHDR');
  const parts = [
    Uint8Array.from(SIGNATURE),
    chunkBytes('IHDR', chunks[0].data),
    ...Object.entries(entries).map(([k, v]) => chunkBytes('iTXt', itxtData(k, v))),
    ...chunks.slice(1).map((c) => chunkBytes(c.type, c.data)),
  ];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** The iTXt entries of a PNG file (keyword → text): what withText wrote. */
export function readText(png: Uint8Array): Record<string, string> {
  const decoder = new TextDecoder();
  const entries: Record<string, string> = {};
  for (const { type, data } of pngChunks(png)) {
    if (type !== 'iTXt') continue;
    const end = data.indexOf(0);
    const language = data.indexOf(0, end + 3);
    const translated = data.indexOf(0, language + 1);
    entries[decoder.decode(data.subarray(0, end))] = decoder.decode(data.subarray(translated + 1));
  }
  return entries;
}

/** Width and height from a PNG's header. */
export function pngSize(png: Uint8Array): { width: number; height: number } {
  const header = pngChunks(png)[0];
  if (header?.type !== 'IHDR') throw new NotAPngError('the first chunk is not IHDR');
  const view = new DataView(header.data.buffer, header.data.byteOffset, header.data.byteLength);
  return { width: view.getUint32(0), height: view.getUint32(4) };
}
