// What a derivation panel's input box holds, and how the derivation's normalization changed the
// reader's values, as plain words. Pure; no DOM (src/ui/stepper.ts shows the messages).

/** Largest magnitude a panel accepts: beyond it the checks' products overflow or lose all digits. */
export const INPUT_LIMIT = 1e6;

/** A typed value: a number the checks can use, or why not. */
export type ParsedInput =
  { readonly ok: true; readonly value: number } | { readonly ok: false; readonly message: string };

/** Non-decimal forms that Number() would read ("0x10" as 16): named, then refused. */
const NON_DECIMAL: readonly (readonly [RegExp, string])[] = [
  [/^[+-]?0x[\da-f]+$/i, 'hexadecimal'],
  [/^[+-]?0b[01]+$/i, 'binary'],
  [/^[+-]?0o[0-7]+$/i, 'octal'],
];

/** A number as people write it, for messages: "1,000,000", "−0.5". */
export function readableNumber(x: number): string {
  const text = Math.abs(x).toLocaleString('en-US', { maximumFractionDigits: 6 });
  return x < 0 ? `−${text}` : text;
}

/**
 * Parses one input box's text: decimal numbers only ("1.5", "−2" with a true minus, "+3", ".25",
 * "1e-3"). Empty, non-numeric, non-decimal ("0x10"), non-finite and huge values fail, each with a
 * message in plain words.
 */
export function parseInput(text: string, limit = INPUT_LIMIT): ParsedInput {
  const shown = text.trim();
  const t = shown.replace(/\u2212/g, '-');
  if (t === '') return { ok: false, message: 'Type a number' };
  const base = NON_DECIMAL.find(([pattern]) => pattern.test(t));
  if (base)
    return { ok: false, message: `Type a decimal number (“${shown}” is written in ${base[1]})` };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t))
    return { ok: false, message: `Type a number (“${shown}” is not one)` };
  const x = Number(t);
  if (!Number.isFinite(x))
    return { ok: false, message: `${shown} is too large: it overflows to Infinity` };
  if (Math.abs(x) > limit) {
    return {
      ok: false,
      message: `${shown} is too large: keep it between ${readableNumber(-limit)} and ${readableNumber(limit)}`,
    };
  }
  return { ok: true, value: x === 0 ? 0 : x };
}

/** Plain text of a number for a message: at most 4 decimals, no "−0". */
function short(x: number): string {
  const r = Number(x.toFixed(4));
  const s = String(r === 0 ? 0 : r);
  return s.startsWith('-') ? `−${s.slice(1)}` : s;
}

/** Values that differ by less than this are the same (the boxes show 4 decimals). */
const SAME = 5e-4;

/**
 * Says how `normalize` changed the reader's values `raw` into `used`, or returns '' when it did not.
 * Fields named `<prefix>w|x|y|z` form a quaternion (4) or vector (3): a zero one "has no direction";
 * one scaled to length 1 is said so; any other change lists the fields that moved.
 */
export function describeNormalization(
  raw: Readonly<Record<string, number>>,
  used: Readonly<Record<string, number>>,
  names: readonly string[],
  labels: Readonly<Record<string, string>> = {},
): string {
  const moved = names.filter(
    (n) =>
      n in used &&
      Math.abs((used[n] ?? 0) - (raw[n] ?? 0)) > SAME * Math.max(1, Math.abs(raw[n] ?? 0)),
  );
  if (moved.length === 0) return '';
  const notes: string[] = [];
  const done = new Set<string>();
  for (const n of moved) {
    if (done.has(n)) continue;
    const prefix = /^(.+)[wxyz]$/.exec(n)?.[1];
    const group = prefix
      ? names.filter(
          (m) => m.length === prefix.length + 1 && m.startsWith(prefix) && /[wxyz]$/.test(m),
        )
      : [];
    if (prefix && group.length >= 3) {
      group.forEach((m) => done.add(m));
      const kind = group.length === 4 ? 'quaternion' : 'vector';
      // The components in the boxes' order, named (w, x, y, z or x, y, z, w), so no order is a guess.
      const order = `(${group.map((m) => m.slice(prefix.length)).join(', ')})`;
      const before = `(${group.map((m) => short(raw[m] ?? 0)).join(', ')})`;
      const after = `(${group.map((m) => short(used[m] ?? 0)).join(', ')})`;
      const zero = group.every((m) => (raw[m] ?? 0) === 0);
      const nonFinite = group.some((m) => !Number.isFinite(raw[m] ?? 0));
      notes.push(
        zero || nonFinite
          ? `a unit ${kind} is needed: ${prefix} = ${order} = ${before} has no direction, so the checks use ${after}`
          : `a unit ${kind} is needed: ${prefix} = ${order} = ${before} is scaled to length 1, so the checks use ${after}`,
      );
    } else {
      done.add(n);
      notes.push(
        `${labels[n] ?? n} = ${short(raw[n] ?? 0)} is changed to ${short(used[n] ?? 0)} to fit the derivation`,
      );
    }
  }
  const text = notes.join('; ');
  return text.startsWith('a unit') ? `A${text.slice(1)}.` : `${text}.`;
}
