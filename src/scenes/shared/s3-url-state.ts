// The hypersphere scene's state in the URL's query, so another scene can open it with its own
// quaternions ("Show on S³"): one parameter, `s3`, beside whatever else the query holds (embed,
// present, debug, the calculator's); the hash is the page's deep link.
//   s3=0.94,0.33,0,0;0.5,0.5,0.5,0.5    q₀ then q₁, each w,x,y,z (normalized when read)
// Pure: parse and write, no DOM. Unreadable input is reported in words, never thrown.
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { INPUT_LIMIT, formatShort, parseNumbers, readableNumber } from '../../widgets/numbers';
import { querySegments, segmentKey } from '../../state/query';

/** The query parameter the scene owns. */
export const URL_KEY = 's3';

/** The scene's frame id: a link's hash lands on it. */
export const FRAME_HASH = '#scene-hypersphere';

/** Below this length a quaternion has no direction to draw on S³. */
const TOO_SHORT = 1e-9;

/** What a link holds: nothing, two quaternions (unit, and how they were written), or why not. */
export type UrlRead =
  | { readonly kind: 'none' }
  | {
      readonly kind: 'ok';
      readonly from: Quat;
      readonly to: Quat;
      /** Words for the reader when a quaternion was not unit and was scaled to length 1; '' if none. */
      readonly note: string;
    }
  | { readonly kind: 'bad'; readonly message: string };

const NAMES = ['q₀', 'q₁'] as const;

/** Reads `s3` from a query string ("?s3=…"); 'none' when the query has no such parameter. */
export function readUrlState(search: string): UrlRead {
  const value = new URLSearchParams(search).get(URL_KEY);
  if (value === null) return { kind: 'none' };
  const shown = value.length > 80 ? `${value.slice(0, 80)}…` : value;
  const bad = (why: string): UrlRead => ({
    kind: 'bad',
    message:
      `The link’s “${URL_KEY}=${shown}” cannot be read: ${why}. The scene takes q₀ and q₁ as ` +
      `four numbers w,x,y,z each, separated by “;” (${URL_KEY}=1,0,0,0;0,0,1,0). It starts from its own path instead.`,
  });
  const parts = value.split(';');
  if (parts.length !== 2)
    return bad(`it has ${parts.length} part${parts.length === 1 ? '' : 's'}, not two`);
  const quats: Quat[] = [];
  const scaled: string[] = [];
  for (const [i, part] of parts.entries()) {
    const parsed = parseNumbers(part, 4);
    if (!parsed.ok) return bad(`${NAMES[i]}: ${parsed.message}`);
    const [w, x, y, z] = parsed.values as [number, number, number, number];
    if (parsed.values.some((v) => Math.abs(v) > INPUT_LIMIT))
      return bad(
        `${NAMES[i]} is too large: keep each number between ${readableNumber(-INPUT_LIMIT)} and ${readableNumber(INPUT_LIMIT)}`,
      );
    const q = Q.quat(w, x, y, z);
    const length = Q.length(q);
    if (!(length > TOO_SHORT)) return bad(`${NAMES[i]} has length 0, so no point on S³`);
    if (Math.abs(length - 1) > 1e-6) scaled.push(`${NAMES[i]} (length ${formatShort(length, 4)})`);
    quats.push(Q.normalize(q));
  }
  return {
    kind: 'ok',
    from: quats[0]!,
    to: quats[1]!,
    note:
      scaled.length === 0
        ? ''
        : `The link’s ${scaled.join(' and ')} ${scaled.length === 1 ? 'is' : 'are'} not unit: drawn divided by ${scaled.length === 1 ? 'its' : 'their'} length.`,
  };
}

/** One quaternion as the parameter writes it: "w,x,y,z", plain ASCII numbers, 6 decimals at most. */
const encodeQuat = (q: Quat): string =>
  [q.w, q.x, q.y, q.z].map((x) => formatShort(x, 6).replace(/\u2212/g, '-')).join(',');

/** The parameter's value for q₀ and q₁. */
export const encodeUrlState = (from: Quat, to: Quat): string =>
  `${encodeQuat(from)};${encodeQuat(to)}`;

/** The query's segments other than `s3` and `embed`, byte for byte as they were. */
function otherSegments(search: string): { rest: string[]; embed: boolean } {
  const segments = querySegments(search);
  return {
    rest: segments.filter((s) => segmentKey(s) !== URL_KEY && segmentKey(s) !== 'embed'),
    embed: segments.some((s) => segmentKey(s) === 'embed'),
  };
}

/**
 * The href of "Show on S³" from a page whose query is `search`: the same page with s3 set to q₀ and
 * q₁, every other parameter kept; alone (embed mode) it opens the hypersphere scene alone, in the
 * page it lands on the scene's frame. Commas and semicolons stay readable.
 */
export function s3Href(search: string, from: Quat, to: Quat): string {
  const { rest, embed } = otherSegments(search);
  const value = encodeURIComponent(encodeUrlState(from, to))
    .replace(/%2C/g, ',')
    .replace(/%3B/g, ';');
  const query = [...(embed ? ['embed=hypersphere'] : []), ...rest, `${URL_KEY}=${value}`];
  return `?${query.join('&')}${embed ? '' : FRAME_HASH}`;
}
