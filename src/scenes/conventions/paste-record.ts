// Key–value pastes: three.js's console objects ({_x: 0, _w: 1}), ROS's YAML (x: 0.0 on lines,
// under "orientation:"), Python keywords (x=0.0) and Blender's printouts (<Quaternion (w=1.0, …)>).
import { fail, readPlain, trimSlot, type Slot } from './paste-scan';

/** One "key: value" or "key=value" entry, with where its key starts and its column (YAML nesting). */
export interface Entry {
  readonly key: string;
  /** The key and its separator as written ("_y:"), for messages. */
  readonly head: string;
  readonly keyAt: number;
  readonly column: number;
  readonly value: Slot;
}

/** The pieces of text[from, to) split at top-level commas and line breaks (quotes, brackets kept). */
function pieces(text: string, from: number, to: number): Slot[] {
  const out: Slot[] = [];
  let depth = 0;
  let quote = '';
  let start = from;
  for (let i = from; i < to; i++) {
    const ch = text[i]!;
    if (quote !== '') {
      if (ch === quote) quote = '';
    } else if (ch === '"' || ch === "'") quote = ch;
    else if ('([{'.includes(ch)) depth++;
    else if (')]}'.includes(ch)) depth--;
    else if ((ch === ',' || ch === '\n') && depth <= 0) {
      out.push({ text: text.slice(start, i), at: start });
      start = i + 1;
    }
  }
  out.push({ text: text.slice(start, to), at: start });
  return out;
}

/** A value without the brackets that close its record ("1.5708)" in Blender's printout), if it opens none. */
const closersOff = (v: string): string => (/[([{<]/.test(v) ? v : v.replace(/[)\]}>\s]+$/, ''));

/** The "key: value" entries of text[from, to); pieces without a key are skipped. */
export function entries(text: string, from: number, to: number): Entry[] {
  const out: Entry[] = [];
  for (const p of pieces(text, from, to)) {
    const m = /^(\s*)['"]?([A-Za-z_]\w*)['"]?\s*[:=]\s*/.exec(p.text);
    if (!m) continue;
    const keyAt = p.at + m[1]!.length;
    const lineStart = text.lastIndexOf('\n', keyAt - 1) + 1;
    out.push({
      key: m[2]!,
      head: m[0].trim(),
      keyAt,
      column: keyAt - lineStart,
      value: trimSlot({ text: closersOff(p.text.slice(m[0].length)), at: p.at + m[0].length }),
    });
  }
  return out;
}

/**
 * The entries nested under the first entry named `section` with an empty value (YAML's
 * "orientation:"), those indented deeper than it; all entries when there is no such section.
 */
export function section(all: readonly Entry[], name: string): Entry[] {
  const i = all.findIndex((e) => e.key === name && e.value.text === '');
  if (i < 0) return [...all];
  const out: Entry[] = [];
  for (const e of all.slice(i + 1)) {
    if (e.column <= all[i]!.column) break;
    out.push(e);
  }
  return out;
}

/** The numbers of `keys`, in that order, from entries; a missing key fails at `end` naming it. */
export function numbersOf(
  text: string,
  all: readonly Entry[],
  keys: readonly string[],
  end: number,
  sep = ':',
): number[] {
  return keys.map((k) => {
    const e = all.find((x) => x.key === k);
    if (e === undefined) return fail(text, end, `“${k}${sep}” and its number`);
    return readPlain(text, e.value, e.head);
  });
}
