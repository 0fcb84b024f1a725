// Helpers for the lecture-page browser tests.
import type { AppPage } from './harness';

/** The index of the current step of a panel, and how many steps are shown. */
export async function panelState(
  app: AppPage,
  id: string,
): Promise<{ current: number; shown: number; hash: string }> {
  return app.page.evaluate((pid) => {
    const panel = document.getElementById(pid)!;
    const steps = Array.from(panel.querySelectorAll<HTMLElement>('li.step'));
    return {
      current: steps.findIndex((s) => s.classList.contains('current')),
      shown: steps.filter((s) => !s.hidden).length,
      hash: location.hash,
    };
  }, id);
}
