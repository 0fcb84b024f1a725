// The query string's segments and keys (src/state/query.ts), as the calculator and the
// hypersphere read them to keep every other parameter byte for byte.
import { describe, expect, it } from 'vitest';
import { querySegments, segmentKey } from '../../src/state/query';

describe('querySegments and segmentKey', () => {
  it('splits a query into its non-empty segments, with or without its "?"', () => {
    expect(querySegments('?present&calc-q1=1,0,0,0&&embed=arcball')).toEqual([
      'present',
      'calc-q1=1,0,0,0',
      'embed=arcball',
    ]);
    expect(querySegments('')).toEqual([]);
  });

  it('decodes a key, and keeps a malformed one as it is', () => {
    expect(segmentKey('calc%2Dq1=1,0,0,0')).toBe('calc-q1');
    expect(segmentKey('a+b=1')).toBe('a b');
    expect(segmentKey('present')).toBe('present');
    expect(segmentKey('%E0%A4%A=1')).toBe('%E0%A4%A=1');
  });
});
