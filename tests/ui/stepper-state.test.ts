// The stepper's pure state: Next, Previous, Show all and Reset move within the derivation, each
// as the stepper makes it, one goTo.
import { describe, expect, it } from 'vitest';
import * as S from '../../src/ui/stepper-state';
import type { StepperState } from '../../src/ui/stepper-state';

/** The buttons' moves, as src/ui/stepper.ts makes them. */
const next = (s: StepperState) => S.goTo(s, s.current + 1);
const previous = (s: StepperState) => S.goTo(s, s.current - 1);
const showAll = (s: StepperState) => S.goTo(s, s.count - 1);
const reset = (s: StepperState) => S.goTo(s, 0);

describe('stepper state', () => {
  it('starts at the first step, with only that step shown', () => {
    const s = S.initialStepper(4);
    expect(s.current).toBe(0);
    expect([0, 1, 2, 3].map((i) => S.isShown(s, i))).toEqual([true, false, false, false]);
    expect(S.statusText(s)).toBe('Step 1 of 4');
  });

  it('Next reveals one more step and stops at the last', () => {
    let s = S.initialStepper(3);
    s = next(s);
    expect(S.isShown(s, 1)).toBe(true);
    expect(S.isShown(s, 2)).toBe(false);
    s = next(next(next(s)));
    expect(s.current).toBe(2);
    expect(S.atEnd(s)).toBe(true);
    expect(S.statusText(s)).toBe('Step 3 of 3');
  });

  it('Previous hides the last shown step and stops at the first', () => {
    let s = S.goTo(S.initialStepper(3), 2);
    s = previous(s);
    expect(s.current).toBe(1);
    s = previous(previous(s));
    expect(s.current).toBe(0);
    expect(S.atStart(s)).toBe(true);
  });

  it('Show all shows every step; Reset goes back to the first', () => {
    const all = showAll(S.initialStepper(5));
    expect([0, 1, 2, 3, 4].every((i) => S.isShown(all, i))).toBe(true);
    expect(reset(all).current).toBe(0);
  });

  it('goTo clamps out-of-range and fractional indices', () => {
    const s = S.initialStepper(3);
    expect(S.goTo(s, -5).current).toBe(0);
    expect(S.goTo(s, 99).current).toBe(2);
    expect(S.goTo(s, 1.7).current).toBe(1);
  });

  it('returns the same object when nothing changes, so callers can skip work', () => {
    const s = S.initialStepper(2);
    expect(previous(s)).toBe(s);
  });

  it('handles a derivation with no steps', () => {
    const s = S.initialStepper(0);
    expect(next(s).current).toBe(0);
    expect(S.isShown(s, 0)).toBe(false);
    expect(S.statusText(s)).toBe('No steps');
  });
});
