// The calculator's state in the URL's query, so a link reproduces it. Two parameters of its own,
// `calc-q1` and `calc-q2`, beside whatever else the query holds (embed, present, debug); the hash
// is left alone because the page's deep links live there (src/main.ts, src/ui/page-index.ts).
//   calc-q1=1,2,3,4          numbers w, x, y, z
//   calc-q2=axis:0,0,1,90    axis x, y, z and the turn angle in degrees
import { AXIS_FIELDS, NUMBER_FIELDS, readQuat, type Field, type QuatInput } from './logic';
import { querySegments, segmentKey } from '../../state/query';

/** The query parameters the calculator owns, for q1 and q2. */
export const URL_KEYS = ['calc-q1', 'calc-q2'] as const;

const AXIS_PREFIX = 'axis:';

/** One input as a parameter value; only valid input is written (the caller checks with readQuat). */
export function encodeInput(input: QuatInput): string {
  const fields = input.mode === 'numbers' ? NUMBER_FIELDS : AXIS_FIELDS;
  const values = fields.map((f) => input.text[f].trim().replace(/\u2212/g, '-'));
  return (input.mode === 'numbers' ? '' : AXIS_PREFIX) + values.join(',');
}

/**
 * Reads a parameter value back into an input, filling the other mode's fields from `fallback`.
 * Returns null when the value is missing, malformed, or does not describe a valid quaternion.
 */
export function decodeInput(value: string | null, fallback: QuatInput): QuatInput | null {
  if (value === null) return null;
  const axis = value.startsWith(AXIS_PREFIX);
  const parts = (axis ? value.slice(AXIS_PREFIX.length) : value).split(',');
  const fields: readonly Field[] = axis ? AXIS_FIELDS : NUMBER_FIELDS;
  if (parts.length !== fields.length) return null;
  const text: Record<Field, string> = { ...fallback.text };
  fields.forEach((f, i) => {
    text[f] = (parts[i] ?? '').trim();
  });
  const input: QuatInput = { mode: axis ? 'axis-angle' : 'numbers', text };
  return readQuat(input).ok ? input : null;
}

/** The inputs a query string holds (each null where it holds none or a bad one). */
export function readUrlState(
  search: string,
  fallback: readonly [QuatInput, QuatInput],
): [QuatInput | null, QuatInput | null] {
  const params = new URLSearchParams(search);
  return [
    decodeInput(params.get(URL_KEYS[0]), fallback[0]),
    decodeInput(params.get(URL_KEYS[1]), fallback[1]),
  ];
}

/**
 * What the reader is told when a link holds a calculator parameter that does not describe a
 * quaternion (a typo, a cut-off link, markup): which one, what it held (as text), what the
 * calculator reads, and that it starts from its own values. '' when every parameter is readable.
 */
export function unreadableLinkNote(
  search: string,
  fallback: readonly [QuatInput, QuatInput],
): string {
  const params = new URLSearchParams(search);
  const read = readUrlState(search, fallback);
  const unread = URL_KEYS.flatMap((key, i) => {
    const value = params.get(key);
    return value !== null && read[i] === null ? [`${key}=${value}`] : [];
  });
  if (unread.length === 0) return '';
  const quoted = unread.map((u) => `“${u}”`).join(' and ');
  return (
    `The link’s ${quoted} cannot be read: the calculator takes four numbers w,x,y,z ` +
    `(calc-q1=1,0,0,0) or an axis and an angle in degrees (calc-q2=axis:0,0,1,90). ` +
    `It starts from its own values instead.`
  );
}

/**
 * The query string with the calculator's parameters set to `inputs` (or removed where an input is
 * null), every other parameter kept in order. Commas stay readable. Returns '' or '?…'.
 */
export function writeUrlState(
  search: string,
  inputs: readonly [QuatInput | null, QuatInput | null],
): string {
  // The other parameters stay byte for byte as they were ("?present" stays "?present").
  const own = new Set<string>(URL_KEYS);
  const rest = querySegments(search)
    .filter((segment) => !own.has(segmentKey(segment)))
    .join('&');
  const mine = inputs
    .map((input, i) =>
      input
        ? `${URL_KEYS[i]}=${encodeURIComponent(encodeInput(input)).replace(/%2C/g, ',').replace(/%3A/g, ':')}`
        : '',
    )
    .filter((s) => s !== '');
  const all = [rest, ...mine].filter((s) => s !== '').join('&');
  return all === '' ? '' : `?${all}`;
}
