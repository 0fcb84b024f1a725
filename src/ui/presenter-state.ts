// Presenter mode's next place, kept pure: the clicker steps through the current section's
// derivations first, and after their last step moves to the next section (and back likewise).

/** The next move for a section whose panels have `counts[i]` steps and show `currents[i]`. */
export type PresenterMove =
  | { readonly kind: 'step'; readonly panel: number; readonly index: number }
  | { readonly kind: 'section'; readonly delta: 1 | -1 };

/** Forward: the first panel not at its end takes a step; else the next section. Backward mirrors it. */
export function presenterMove(
  counts: readonly number[],
  currents: readonly number[],
  dir: 1 | -1,
): PresenterMove {
  if (dir === 1) {
    for (let i = 0; i < counts.length; i++) {
      if (currents[i] < counts[i] - 1) return { kind: 'step', panel: i, index: currents[i] + 1 };
    }
  } else {
    for (let i = counts.length - 1; i >= 0; i--) {
      if (currents[i] > 0) return { kind: 'step', panel: i, index: currents[i] - 1 };
    }
  }
  return { kind: 'section', delta: dir };
}

/**
 * The presenter bar's label: "Section 6/23", and "· step 3/9" for the derivation being stepped
 * (the last panel of the section that has left its first step, else the first one with steps).
 */
export function presenterPositionText(
  section: number,
  sectionCount: number,
  panels: readonly { readonly count: number; readonly current: number }[],
): string {
  const head = `Section ${section + 1}/${sectionCount}`;
  let panel: { count: number; current: number } | undefined;
  for (const p of panels) if (p.count > 1 && p.current > 0) panel = p;
  panel ??= panels.find((p) => p.count > 1);
  return panel ? `${head} · step ${panel.current + 1}/${panel.count}` : head;
}
