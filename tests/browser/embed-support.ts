// Embed mode, shared by the embed browser tests: the ids, what an embedded page shows, and the check
// that one id renders alone.
import type { Page } from 'playwright-core';
import { expect } from 'vitest';
import { derivations } from '../../src/derivations/index';
import { sections } from '../../src/lecture/sections';
import { baseUrl, sharedApp, type AppPage } from './harness';

export const sceneIds: string[] = [
  ...new Set(sections.flatMap((s) => (s.scene ? [s.scene.id] : []))),
];
export const derivationIds = derivations.map((d) => d.id);
export const sectionIds = sections.map((s) => s.id);

/** What the embedded page shows. */
export async function embedded(
  page: Page,
): Promise<{ kind: string; ids: string[]; chrome: number; height: number }> {
  return page.evaluate(() => {
    const root = document.querySelector<HTMLElement>('.embed-root');
    return {
      kind: root?.dataset.embedKind ?? '',
      ids: Array.from(
        root?.children ?? [],
        (c) =>
          (c as HTMLElement).dataset.scene ??
          (c as HTMLElement).dataset.derivation ??
          (c as HTMLElement).dataset.section ??
          '',
      ),
      chrome: document.querySelectorAll(
        '.site-header, .toc, .site-footer, .embed-snippet:not(.embed-root *)',
      ).length,
      height: Number(root?.dataset.postedHeight ?? 0),
    };
  });
}

/** Loads `?embed=<id>` in `page` and checks it shows that one thing, as a `kind`, without chrome. */
export async function expectAlone(
  page: Page,
  kind: 'scene' | 'derivation' | 'section',
  id: string,
): Promise<void> {
  await page.goto(new URL(`?embed=${id}`, baseUrl()).href, {
    waitUntil: 'domcontentloaded',
  });
  await page.waitForSelector('html[data-ready="true"]');
  const shown = await embedded(page);
  // A section whose id is also a scene id embeds as the scene (scenes win; see src/ui/page-index.ts).
  const expectedKind =
    kind === 'section' && sceneIds.includes(id)
      ? 'scene'
      : kind === 'section' && derivationIds.includes(id)
        ? 'derivation'
        : kind;
  expect({ id, ...shown, height: shown.height > 0 }).toEqual({
    id,
    kind: expectedKind,
    ids: [id],
    chrome: 0,
    height: true,
  });
}

/** One page for the whole file (each id is a navigation in it); see sharedApp. */
export const sharedEmbedPage = (): (() => AppPage) =>
  sharedApp('?embed=none-such', { waitFor: 'html[data-ready="true"]' });
