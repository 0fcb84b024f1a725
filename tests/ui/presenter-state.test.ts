// Presenter mode's clicker logic: steps first, then the next section; backwards mirrors it.
import { describe, expect, it } from 'vitest';
import { presenterMove, presenterPositionText } from '../../src/ui/presenter-state';

describe('presenterMove', () => {
  it('moves to the next section when the section has no derivations', () => {
    expect(presenterMove([], [], 1)).toEqual({ kind: 'section', delta: 1 });
    expect(presenterMove([], [], -1)).toEqual({ kind: 'section', delta: -1 });
  });

  it('steps the first unfinished panel, then the next one, then leaves the section', () => {
    expect(presenterMove([3, 2], [0, 0], 1)).toEqual({ kind: 'step', panel: 0, index: 1 });
    expect(presenterMove([3, 2], [2, 0], 1)).toEqual({ kind: 'step', panel: 1, index: 1 });
    expect(presenterMove([3, 2], [2, 1], 1)).toEqual({ kind: 'section', delta: 1 });
  });

  it('steps back through the last panel first, then the previous section', () => {
    expect(presenterMove([3, 2], [2, 1], -1)).toEqual({ kind: 'step', panel: 1, index: 0 });
    expect(presenterMove([3, 2], [2, 0], -1)).toEqual({ kind: 'step', panel: 0, index: 1 });
    expect(presenterMove([3, 2], [0, 0], -1)).toEqual({ kind: 'section', delta: -1 });
  });
});

describe('presenterPositionText', () => {
  it('names the section, and the step of the derivation being stepped', () => {
    expect(presenterPositionText(5, 23, [])).toBe('Section 6/23');
    expect(presenterPositionText(5, 23, [{ count: 9, current: 0 }])).toBe(
      'Section 6/23 · step 1/9',
    );
    expect(presenterPositionText(5, 23, [{ count: 9, current: 2 }])).toBe(
      'Section 6/23 · step 3/9',
    );
    expect(
      presenterPositionText(0, 2, [
        { count: 3, current: 2 },
        { count: 4, current: 1 },
      ]),
    ).toBe('Section 1/2 · step 2/4');
  });
});
