// Numbers as code writes them: "0.5f", "1.0d", "0." (numpy), "−0.5", "Math.PI/2", "np.pi / 4",
// "2*Math.PI/3", "M_PI_2", "math.radians(90)", "1/sqrt(2)", "90°". Each numeral goes, stripped of
// its code suffix, to parseDecimal (the one decimal grammar, src/widgets/numbers.ts); this file adds
// only a small layer of named constants, a few functions and * and /. Nothing is ever evaluated.
import { degToRad, parseDecimal } from '../../widgets/numbers';

/** A number read from code: its value, and whether it was marked in degrees ("90°"). */
export type CodeNumber =
  | { readonly ok: true; readonly value: number; readonly degrees: boolean }
  | {
      readonly ok: false;
      /** Offset in the text where reading stopped. */
      readonly at: number;
      /** What was expected there, e.g. "a number". */
      readonly expected: string;
      /** Why the text there is not that, when there is more to say (parseDecimal's reason). */
      readonly reason?: string;
    };

/** Named constants, lower-cased: π in every language's spelling, its fractions, √2 and √½. */
const CONSTANTS: Readonly<Record<string, number>> = {
  pi: Math.PI,
  π: Math.PI,
  'math.pi': Math.PI,
  'np.pi': Math.PI,
  'numpy.pi': Math.PI,
  'scipy.pi': Math.PI,
  'mathf.pi': Math.PI,
  'three.mathutils.pi': Math.PI,
  m_pi: Math.PI,
  eigen_pi: Math.PI,
  m_pi_2: Math.PI / 2,
  m_pi_4: Math.PI / 4,
  tau: 2 * Math.PI,
  τ: 2 * Math.PI,
  'math.tau': 2 * Math.PI,
  'mathf.deg2rad': Math.PI / 180,
  'three.mathutils.deg2rad': Math.PI / 180,
  'mathutils.deg2rad': Math.PI / 180,
  'math.sqrt1_2': Math.SQRT1_2,
  'math.sqrt2': Math.SQRT2,
  m_sqrt1_2: Math.SQRT1_2,
  m_sqrt2: Math.SQRT2,
};

/** Functions of one argument, lower-cased: degrees to radians, and the square root. */
const FUNCTIONS: Readonly<Record<string, (x: number) => number>> = {
  radians: degToRad,
  'math.radians': degToRad,
  'np.radians': degToRad,
  'numpy.radians': degToRad,
  deg2rad: degToRad,
  'np.deg2rad': degToRad,
  'numpy.deg2rad': degToRad,
  degtorad: degToRad,
  'mathutils.degtorad': degToRad,
  'three.mathutils.degtorad': degToRad,
  sqrt: Math.sqrt,
  'math.sqrt': Math.sqrt,
  'np.sqrt': Math.sqrt,
  'numpy.sqrt': Math.sqrt,
  'std::sqrt': Math.sqrt,
  'mathf.sqrt': Math.sqrt,
};

/** Code suffixes after a numeral: C# and Java float, double and decimal ("0.5f", "1.0d", "2m"). */
const SUFFIX = /[fFdDmM]$/;

/** A reader over one piece of text; `pos` only moves forward. */
interface Cursor {
  readonly text: string;
  pos: number;
}

/** Thrown inside this module only, and caught by readCodeNumber: reading stopped at `at`. */
class Stop {
  constructor(
    readonly at: number,
    readonly expected: string,
    readonly reason?: string,
  ) {}
}

const skipSpace = (c: Cursor): void => {
  while (c.pos < c.text.length && /\s/.test(c.text[c.pos]!)) c.pos++;
};

/** A finite value, or a stop at `at` (an overflowing product such as 1e308 * pi). */
function finite(value: number, at: number): number {
  if (!Number.isFinite(value))
    throw new Stop(at, 'a finite number', 'the value is beyond ±1.8 × 10³⁰⁸ (or divides by 0)');
  return value === 0 ? 0 : value; // never −0
}

/** A numeral at the cursor: its extent found here ("0.5f", "2pi" is 2 then pi), its grammar in parseDecimal. */
function numeral(c: Cursor): number {
  const start = c.pos;
  const run = /[\d.](?:[\w.]|(?<=[eE])[+\-\u2212])*/y;
  run.lastIndex = start;
  const word = (run.exec(c.text) ?? [''])[0].replace(/\u2212/g, '-');
  const plain = parseDecimal(word);
  const stripped =
    SUFFIX.test(word) && !/^0x/i.test(word) ? parseDecimal(word.slice(0, -1)) : plain;
  const parsed = plain.ok ? plain : stripped;
  if (parsed.ok) {
    c.pos = start + word.length;
    return parsed.value;
  }
  // "2pi", "2Math.PI": a numeral, then a constant it multiplies.
  const prefix = (/^[\d.]+(?:[eE][+-]?\d+)?/.exec(word) ?? [''])[0];
  const head = parseDecimal(prefix);
  if (head.ok && CONSTANTS[word.slice(prefix.length).toLowerCase()] !== undefined) {
    c.pos = start + prefix.length;
    return head.value;
  }
  throw new Stop(start, 'a number', plain.ok ? undefined : plain.message);
}

/** An atom: a numeral (times a constant right after it, "2π"), a constant, a call, or ( … ). */
function atom(c: Cursor): number {
  skipSpace(c);
  const start = c.pos;
  const ch = c.text[start];
  if (ch === undefined) throw new Stop(start, 'a number');
  if (ch === '(') {
    c.pos++;
    const v = expression(c);
    skipSpace(c);
    if (c.text[c.pos] !== ')') throw new Stop(c.pos, '“)”');
    c.pos++;
    return v;
  }
  if (/[\d.]/.test(ch)) {
    const v = numeral(c);
    const after = c.pos;
    const name = identifier(c);
    if (name !== '' && CONSTANTS[name.toLowerCase()] !== undefined)
      return finite(v * CONSTANTS[name.toLowerCase()]!, start);
    c.pos = after;
    return v;
  }
  const name = identifier(c);
  const key = name.toLowerCase();
  if (CONSTANTS[key] !== undefined) return CONSTANTS[key]!;
  const f = FUNCTIONS[key];
  if (f !== undefined) {
    skipSpace(c);
    if (c.text[c.pos] !== '(') throw new Stop(c.pos, `“(” after “${name}”`);
    c.pos++;
    const x = expression(c);
    skipSpace(c);
    if (c.text[c.pos] !== ')') throw new Stop(c.pos, '“)”');
    c.pos++;
    if (f === Math.sqrt && x < 0)
      throw new Stop(start, 'a number', 'the square root of a negative');
    return finite(f(x), start);
  }
  throw new Stop(start, 'a number');
}

/** An identifier at the cursor, dots and "::" included ("Math.PI", "std::sqrt"), or '' if none. */
function identifier(c: Cursor): string {
  const re = /[A-Za-z_πτ](?:[\w.]|::)*/y;
  re.lastIndex = c.pos;
  const m = re.exec(c.text);
  if (!m) return '';
  c.pos += m[0].length;
  return m[0];
}

/** A signed atom: "+", "-" or "−" in front, any number of times. */
function factor(c: Cursor): number {
  skipSpace(c);
  const ch = c.text[c.pos];
  if (ch === '-' || ch === '\u2212') {
    c.pos++;
    const v = factor(c);
    return v === 0 ? 0 : -v;
  }
  if (ch === '+') {
    c.pos++;
    return factor(c);
  }
  return atom(c);
}

/** Factors joined by * and /: "2*Math.PI/3". */
function expression(c: Cursor): number {
  let v = factor(c);
  for (;;) {
    skipSpace(c);
    const op = c.text[c.pos];
    if (op !== '*' && op !== '/') return v;
    const at = c.pos;
    c.pos++;
    const w = factor(c);
    v = finite(op === '*' ? v * w : v / w, at);
  }
}

/**
 * Reads one number as code writes it (the whole text: "Math.PI / 2", "0.7071f", "90°"). The numerals
 * go through parseDecimal; a "°" at the end marks degrees and the value stays in degrees. Never
 * evaluates anything, never returns NaN, ±Infinity or −0.
 */
export function readCodeNumber(text: string): CodeNumber {
  const c: Cursor = { text, pos: 0 };
  try {
    const value = expression(c);
    skipSpace(c);
    let degrees = false;
    if (c.text[c.pos] === '°') {
      degrees = true;
      c.pos++;
      skipSpace(c);
    }
    if (c.pos < text.length)
      throw new Stop(c.pos, c.pos === 0 ? 'a number' : 'the end of the number');
    return { ok: true, value: finite(value, 0), degrees };
  } catch (error) {
    if (!(error instanceof Stop)) throw error;
    return error.reason === undefined
      ? { ok: false, at: error.at, expected: error.expected }
      : { ok: false, at: error.at, expected: error.expected, reason: error.reason };
  }
}
