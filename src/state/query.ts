// The page's query string, segment by segment, for the scenes that keep state in it (the
// calculator's q1/q2, the hypersphere's s3): each keeps every other segment byte for byte as it was
// ("?present" stays "?present"), so it needs the segments and their keys, nothing more.

/** The query's segments ("a=1", "present"), without the "?" and without empty ones. */
export function querySegments(search: string): string[] {
  return search
    .replace(/^\?/, '')
    .split('&')
    .filter((segment) => segment !== '');
}

/** A segment's key, decoded ("calc%2Dq1=…" → "calc-q1"); a malformed one is its own key. */
export function segmentKey(segment: string): string {
  try {
    return decodeURIComponent(segment.split('=')[0]!.replace(/\+/g, ' '));
  } catch {
    return segment;
  }
}
