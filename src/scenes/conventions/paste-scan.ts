// The paste parser's scanner: pieces of the pasted text with their offsets, argument lists split at
// their top-level commas, numbers read from pieces, and the one error that says where reading stopped.
import { degToRad } from '../../widgets/numbers';
import { readCodeNumber } from './code-number';

/** A piece of the pasted text and the offset of its first character in the whole paste. */
export interface Slot {
  readonly text: string;
  readonly at: number;
}

/**
 * Thrown by the paste readers and caught by parsePaste (the only error they throw): reading stopped
 * at offset `at`, where `expected` was expected and `found` was there.
 */
export class PasteError extends Error {
  override readonly name = 'PasteError';
  constructor(
    message: string,
    readonly at: number,
    readonly expected: string,
  ) {
    super(message);
  }
}

/** What is at offset `at`: a quoted word of up to 16 characters, or "the end of the text". */
export function foundAt(text: string, at: number): string {
  const rest = text.slice(at).trimStart();
  if (rest === '') return 'the end of the text';
  const word = /^[^\s,;()[\]{}]+/.exec(rest)?.[0] ?? rest[0]!;
  return `“${word.length > 16 ? `${word.slice(0, 16)}…` : word}”`;
}

/**
 * Throws a PasteError: `Expected a number after “_y:” at character 23; found “abc”` (characters
 * counted from 1), with `reason` appended when there is one.
 */
export function fail(text: string, at: number, expected: string, after = '', reason = ''): never {
  const where = Math.max(0, Math.min(at, text.length));
  const afterText = after === '' ? '' : ` after “${after.trim()}”`;
  const why = reason === '' ? '' : ` (${reason})`;
  throw new PasteError(
    `Expected ${expected}${afterText} at character ${where + 1}; found ${foundAt(text, where)}${why}`,
    where,
    expected,
  );
}

/** The slot trimmed of spaces at both ends, its offset moved to the first character kept. */
export function trimSlot(s: Slot): Slot {
  const lead = s.text.length - s.text.trimStart().length;
  return { text: s.text.trim(), at: s.at + lead };
}

const CLOSE: Readonly<Record<string, string>> = { '(': ')', '[': ']', '{': '}' };

/**
 * The arguments of the bracket opened at `open` (an offset in `text` holding "(", "[" or "{"):
 * pieces split at the commas of that level, brackets and quotes inside kept whole, and the offset
 * just after the closing bracket. An empty list gives no pieces.
 */
export function splitArgs(text: string, open: number): { args: Slot[]; end: number } {
  const close = CLOSE[text[open] ?? ''];
  if (close === undefined) fail(text, open, '“(” or “[”');
  const stack: string[] = [close];
  const args: Slot[] = [];
  let start = open + 1;
  let quote = '';
  for (let i = open + 1; i < text.length; i++) {
    const ch = text[i]!;
    if (quote !== '') {
      if (ch === quote) quote = '';
    } else if (ch === '"' || ch === "'") quote = ch;
    else if (CLOSE[ch] !== undefined) stack.push(CLOSE[ch]!);
    else if (ch === ')' || ch === ']' || ch === '}') {
      if (ch !== stack[stack.length - 1]) fail(text, i, `“${stack[stack.length - 1]}”`);
      stack.pop();
      if (stack.length === 0) {
        const last = trimSlot({ text: text.slice(start, i), at: start });
        if (last.text !== '' || args.length > 0) args.push(last);
        return { args, end: i + 1 };
      }
    } else if (ch === ',' && stack.length === 1) {
      args.push(trimSlot({ text: text.slice(start, i), at: start }));
      start = i + 1;
    }
  }
  return fail(text, text.length, `“${stack[stack.length - 1]}” to close “${text[open]}”`);
}

/** Reads a slot as one number in code (readCodeNumber); a "°" is refused unless `degreesOk`. */
export function readNumber(
  text: string,
  s: Slot,
  after: string,
): { value: number; degrees: boolean } {
  const t = trimSlot(s);
  const r = readCodeNumber(t.text);
  if (!r.ok) fail(text, t.at + r.at, r.expected, r.at === 0 ? after : '', r.reason ?? '');
  return { value: r.value, degrees: r.degrees };
}

/** Reads a slot as a plain number (a quaternion's component, an axis's): no degrees. */
export function readPlain(text: string, s: Slot, after: string): number {
  const r = readNumber(text, s, after);
  if (r.degrees) fail(text, trimSlot(s).at, 'a number without “°”', after);
  return r.value;
}

/** Reads a slot as an angle in radians: a "°" converts from degrees, else `unit` decides. */
export function readAngle(
  text: string,
  s: Slot,
  after: string,
  unit: 'degrees' | 'radians',
): number {
  const r = readNumber(text, s, after);
  return r.degrees || unit === 'degrees' ? degToRad(r.value) : r.value;
}

/**
 * Splits a slot holding a list into its numbers' slots: at commas or semicolons when it has them,
 * else at spaces ("[0.5 0 0 0.5]", MATLAB), keeping "Math.PI / 2" whole (a piece ending or starting
 * with * or / joins its neighbour).
 */
export function splitList(s: Slot): Slot[] {
  const t = trimSlot(s);
  if (t.text === '') return [];
  // One comma or semicolon and the spaces and line breaks around it are one separator (";⏎" too).
  const separator = /[,;]/.test(t.text) ? /\s*[,;]\s*|\s*\n\s*/g : /\s+/g;
  const pieces: Slot[] = [];
  let start = 0;
  for (const m of t.text.matchAll(separator)) {
    pieces.push({ text: t.text.slice(start, m.index), at: t.at + start });
    start = m.index + m[0].length;
  }
  pieces.push({ text: t.text.slice(start), at: t.at + start });
  const joined: Slot[] = [];
  for (const p of pieces.map(trimSlot)) {
    const prev = joined[joined.length - 1];
    if (prev && (/[*/]$/.test(prev.text) || /^[*/]/.test(p.text)) && separator.source === '\\s+')
      joined[joined.length - 1] = { text: `${prev.text} ${p.text}`, at: prev.at };
    else joined.push(p);
  }
  return joined.filter((p, i) => p.text !== '' || i < joined.length - 1);
}

/** The offset of the first bracket at or after `from` (skipping spaces), or fails expecting one. */
export function bracketAt(text: string, from: number, which = '(['): number {
  let i = from;
  while (i < text.length && /\s/.test(text[i]!)) i++;
  if (!which.includes(text[i] ?? '')) fail(text, i, [...which].map((b) => `“${b}”`).join(' or '));
  return i;
}

/** A quoted string's content ('XYZ' or "XYZ") in a slot, or null when the slot is not one. */
export function quoted(s: Slot): string | null {
  const m = /^(['"])(.*)\1$/s.exec(trimSlot(s).text);
  return m ? m[2]! : null;
}

/**
 * What a wrong count says when the text has a decimal comma, in parseNumbers's words
 * (src/widgets/numbers.ts): "“0,7071” looks like a decimal comma; write decimals with a point, as
 * in 0.7071".
 */
export const decimalCommaReason = (numeral: string): string =>
  `“${numeral}” looks like a decimal comma; write decimals with a point, as in 0.7071`;

/**
 * The first decimal comma in text[from, to): a comma between two digits ("0,7071"), with its
 * numeral, or null. Only asked when the count is wrong: "0,0,0,1" is four numbers.
 */
export function decimalComma(
  text: string,
  from = 0,
  to = text.length,
): { at: number; numeral: string } | null {
  const re = /\d+,\d+/g;
  re.lastIndex = from;
  const m = re.exec(text);
  return m === null || m.index + m[0].length > to ? null : { at: m.index, numeral: m[0] };
}

/**
 * Fails at the first empty slot ("0.7071,, 0": "Expected a number between the commas at
 * character 8"), pointing at the separator after the gap; does nothing when every slot has text.
 */
export function expectNoGap(text: string, slots: readonly Slot[]): void {
  const gap = slots.find((s) => s.text.trim() === '');
  if (gap === undefined) return;
  const at = trimSlot(gap).at;
  const before = text.slice(0, at).trimEnd().slice(-1);
  const after = text[at] ?? '';
  const names: Readonly<Record<string, string>> = { ',': 'commas', ';': 'semicolons' };
  fail(
    text,
    at,
    before === after && names[after] !== undefined
      ? `a number between the ${names[after]}`
      : `a number after “${before}”`,
  );
}

/**
 * Reads `count` numbers from slots, failing at an empty slot, or at the first missing or extra
 * one (at the first decimal comma when the text has one: "0,7071" is two numbers here).
 */
export function expectCount(
  text: string,
  slots: readonly Slot[],
  count: number,
  what: string,
  end: number,
): void {
  expectNoGap(text, slots);
  if (slots.length === count) return;
  const comma = decimalComma(text, slots[0]?.at ?? end, end);
  const expected =
    slots.length < count
      ? `${count} numbers for ${what} (got ${slots.length})`
      : `${count} numbers for ${what}, not ${slots.length}`;
  if (comma !== null) fail(text, comma.at, expected, '', decimalCommaReason(comma.numeral));
  if (slots.length < count) fail(text, slots.length === 0 ? end : end - 1, expected);
  fail(text, slots[count]!.at, expected);
}

/** A recogniser: a head that marks the syntax, and the reader of the whole paste once it matched. */
export interface Recogniser<R> {
  readonly head: RegExp;
  read(text: string, m: RegExpExecArray): R;
}

/** The arguments of the call whose head `m` ends with its opening bracket, and the end offset. */
export function callArgs(text: string, m: RegExpExecArray): { args: Slot[]; end: number } {
  return splitArgs(text, m.index + m[0].length - 1);
}

/** A note for text after the part read (the reader ignored it), or none: ";" and comments are fine. */
export function trailingNotes(text: string, end: number): string[] {
  const rest = text
    .slice(end)
    .replace(/\/\/.*$|#.*$/gm, '')
    .replace(/^[\s;,)>\]}]+|[\s;]+$/g, '');
  if (rest === '') return [];
  const shown = rest.length > 24 ? `${rest.slice(0, 24)}…` : rest;
  return [`Ignored “${shown}” after the rotation.`];
}
