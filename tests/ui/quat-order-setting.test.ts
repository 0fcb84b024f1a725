// Where the page-wide quaternion order is kept: the address wins over storage, and writing it back
// keeps every other part of the address as it was.
import { describe, expect, it } from 'vitest';
import { initialQuatOrder, searchWithOrder } from '../../src/ui/quat-order-setting';

describe('the page-wide quaternion order', () => {
  it('starts from the address, else from storage, else as the lecture writes it', () => {
    expect(initialQuatOrder('', null)).toBe('wxyz');
    expect(initialQuatOrder('', 'xyzw')).toBe('xyzw');
    expect(initialQuatOrder('?q-order=wxyz', 'xyzw')).toBe('wxyz');
    expect(initialQuatOrder('?embed=arcball&q-order=xyzw', null)).toBe('xyzw');
    // Anything else is ignored, never shown: a typo in a link or old storage falls back.
    expect(initialQuatOrder('?q-order=zyxw', 'nonsense')).toBe('wxyz');
  });

  it('writes the order into the address and keeps the other segments byte for byte', () => {
    expect(searchWithOrder('', 'xyzw')).toBe('?q-order=xyzw');
    expect(searchWithOrder('?present&calc-q1=1%2C0%2C0%2C0', 'xyzw')).toBe(
      '?present&calc-q1=1%2C0%2C0%2C0&q-order=xyzw',
    );
    expect(searchWithOrder('?q-order=xyzw&embed=arcball', 'wxyz')).toBe(
      '?embed=arcball&q-order=wxyz',
    );
  });
});
