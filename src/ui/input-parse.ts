// What a derivation panel's input box holds, and how the derivation's normalization changed the
// reader's values, as plain words. Pure; no DOM (src/ui/stepper.ts shows the messages).

/** Largest magnitude a panel accepts: beyond it the checks' products overflow or lose all digits. */
export const INPUT_LIMIT = 1e6;

/** A typed value: a number the checks can use, or why not. */
export type ParsedInput = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly message: string };

/** Parses one input box's text ("1.5", "−2", "1e-3"); empty, non-numeric, non-finite and huge values fail. */
export function parseInput(text: string, limit = INPUT_LIMIT): ParsedInput {
  const t = text.trim().replace(/\u2212/g, '-');
  if (t === '') return { ok: false, message: 'Type a number' };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t)) return { ok: false, message: `Type a number (“${text.trim()}” is not one)` };
  const x = Number(t);
  if (!Number.isFinite(x)) return { ok: false, message: `${text.trim()} is too large: it overflows to Infinity` };
  if (Math.abs(x) > limit) {
    return { ok: false, message: `${text.trim()} is too large: keep it between −${limit.toExponential(0)} and ${limit.toExponential(0)}` };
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
  const moved = names.filter((n) => n in used && Math.abs((used[n] ?? 0) - (raw[n] ?? 0)) > SAME * Math.max(1, Math.abs(raw[n] ?? 0)));
  if (moved.length === 0) return '';
  const notes: string[] = [];
  const done = new Set<string>();
  for (const n of moved) {
    if (done.has(n)) continue;
    const prefix = /^(.+)[wxyz]$/.exec(n)?.[1];
    const group = prefix ? names.filter((m) => m.length === prefix.length + 1 && m.startsWith(prefix) && /[wxyz]$/.test(m)) : [];
    if (prefix && group.length >= 3) {
      group.forEach((m) => done.add(m));
      const kind = group.length === 4 ? 'quaternion' : 'vector';
      const before = `(${group.map((m) => short(raw[m] ?? 0)).join(', ')})`;
      const after = `(${group.map((m) => short(used[m] ?? 0)).join(', ')})`;
      const zero = group.every((m) => (raw[m] ?? 0) === 0);
      const nonFinite = group.some((m) => !Number.isFinite(raw[m] ?? 0));
      notes.push(
        zero || nonFinite
          ? `a unit ${kind} is needed: ${before} has no direction, so the checks use ${prefix} = ${after}`
          : `a unit ${kind} is needed: ${prefix} = ${before} is scaled to length 1, so the checks use ${after}`,
      );
    } else {
      done.add(n);
      notes.push(`${labels[n] ?? n} = ${short(raw[n] ?? 0)} is changed to ${short(used[n] ?? 0)} to fit the derivation`);
    }
  }
  const text = notes.join('; ');
  return text.startsWith('a unit') ? `A${text.slice(1)}.` : `${text}.`;
}
