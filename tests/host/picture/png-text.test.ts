// The PNG text chunks Save picture writes: a real PNG (a 1×1 one, built here) keeps its pixels and
// gains the title and readouts as UTF-8 text that reads back the same.
import { deflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import {
  crc32,
  NotAPngError,
  pngChunks,
  pngSize,
  readText,
  withText,
} from '../../../src/host/picture/png-text';

/** A chunk as bytes, written independently of the module (Node's Buffer, the same CRC check values). */
function chunk(type: string, data: Uint8Array): Buffer {
  const length = Buffer.alloc(4);
  length.writeUInt32BE(data.length);
  const body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(body));
  return Buffer.concat([length, body, crc]);
}

/** A 3×2 RGBA PNG, every pixel red. */
function redPng(): Uint8Array {
  const header = Buffer.alloc(13);
  header.writeUInt32BE(3, 0);
  header.writeUInt32BE(2, 4);
  header.set([8, 6, 0, 0, 0], 8); // 8 bits, RGBA, deflate, no filter method, no interlace
  const rows = Buffer.concat(
    [0, 1].map(() => Buffer.from([0, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255])),
  );
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header),
    chunk('IDAT', deflateSync(rows)),
    chunk('IEND', new Uint8Array()),
  ]);
}

describe('crc32', () => {
  it('gives the check value of the PNG specification’s CRC (over "123456789")', () => {
    expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
  });
  it('gives the CRC every PNG file’s IEND chunk carries', () => {
    expect(crc32(new TextEncoder().encode('IEND'))).toBe(0xae426082);
  });
});

describe('withText', () => {
  const titled = withText(redPng(), {
    Title: 'q and −q: one rotation',
    Description: 'q = (0.7071, 0, 0, 0.7071)\nθ = 90°',
  });

  it('writes each entry after the header, and keeps every chunk of the picture', () => {
    expect(pngChunks(titled).map((c) => c.type)).toEqual(['IHDR', 'iTXt', 'iTXt', 'IDAT', 'IEND']);
    const original = pngChunks(redPng());
    const kept = pngChunks(titled).filter((c) => c.type !== 'iTXt');
    expect(kept.map((c) => [...c.data])).toEqual(original.map((c) => [...c.data]));
  });

  it('reads back the same text, Unicode and line breaks included', () => {
    expect(readText(titled)).toEqual({
      Title: 'q and −q: one rotation',
      Description: 'q = (0.7071, 0, 0, 0.7071)\nθ = 90°',
    });
  });

  it('keeps the size in the header', () => {
    expect(pngSize(titled)).toEqual({ width: 3, height: 2 });
  });

  it('gives each chunk a CRC a PNG reader accepts', () => {
    const bytes = Buffer.from(titled);
    for (let at = 8; at < bytes.length;) {
      const length = bytes.readUInt32BE(at);
      const crc = bytes.readUInt32BE(at + 8 + length);
      expect(crc32(bytes.subarray(at + 4, at + 8 + length))).toBe(crc);
      at += 12 + length;
    }
  });

  it('refuses bytes that are not a PNG, by name', () => {
    expect(() => withText(new TextEncoder().encode('GIF89a'), { Title: 'x' })).toThrow(
      NotAPngError,
    );
    const cut = redPng().subarray(0, 30);
    expect(() => pngChunks(cut)).toThrow(/runs past the end/);
  });
});
