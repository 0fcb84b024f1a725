// How a derivation's normalization changed the reader's values, as plain words for the panel's
// note under its inputs. Pure; no DOM (src/ui/stepper.ts shows the message).
import { formatShort } from '../widgets/numbers';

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
      const before = `(${group.map((m) => formatShort(raw[m] ?? 0)).join(', ')})`;
      const after = `(${group.map((m) => formatShort(used[m] ?? 0)).join(', ')})`;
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
        `${labels[n] ?? n} = ${formatShort(raw[n] ?? 0)} is changed to ${formatShort(used[n] ?? 0)} to fit the derivation`,
      );
    }
  }
  const text = notes.join('; ');
  return text.startsWith('a unit') ? `A${text.slice(1)}.` : `${text}.`;
}
