// The derivation stepper's state, kept pure: which step is current. Steps 0…current are shown;
// the highlight of what changed sits on the current step only.

/** A stepper over `count` steps; `current` is the index of the last step shown. */
export interface StepperState {
  readonly count: number;
  readonly current: number;
}

/** The state at the first step (a derivation with no steps stays at 0 of 0). */
export function initialStepper(count: number): StepperState {
  return { count: Math.max(0, count), current: 0 };
}

/**
 * Jumps to step `index`, clamped to the derivation: the one move. Next is goTo(s, current + 1),
 * Previous goTo(s, current − 1), Show all goTo(s, count − 1), Reset goTo(s, 0) (src/ui/stepper.ts).
 */
export function goTo(s: StepperState, index: number): StepperState {
  const current = Math.min(Math.max(0, Math.trunc(index)), Math.max(0, s.count - 1));
  return current === s.current ? s : { count: s.count, current };
}

/** True when step `index` is shown. */
export function isShown(s: StepperState, index: number): boolean {
  return index >= 0 && index <= s.current && index < s.count;
}

/** True at the last step: Next does nothing (presenter mode moves on instead). */
export function atEnd(s: StepperState): boolean {
  return s.current >= s.count - 1;
}

/** True at the first step: Previous does nothing. */
export function atStart(s: StepperState): boolean {
  return s.current <= 0;
}

/** "Step 2 of 7". */
export function statusText(s: StepperState): string {
  return s.count === 0 ? 'No steps' : `Step ${s.current + 1} of ${s.count}`;
}
