// Embed mode: every section, scene and derivation id renders alone without page chrome, posts its
// height to the parent, and an unknown id lists the valid ones.
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { derivations } from '../../src/derivations/index';
import { sections } from '../../src/lecture/sections';
import { baseUrl, describeInBrowser, openApp, type AppPage } from './harness';

const sceneIds: string[] = [...new Set(sections.flatMap((s) => (s.scene ? [s.scene.id] : [])))];
const derivationIds = derivations.map((d) => d.id);
const sectionIds = sections.map((s) => s.id);

/** What the embedded page shows. */
async function embedded(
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

describeInBrowser('embed mode', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await openApp('?embed=none-such', { waitFor: 'html[data-ready="true"]' });
  });
  afterAll(async () => {
    expect(app.errors).toEqual([]);
    expect(app.offOrigin).toEqual([]);
    await app.close();
  });

  it('an unknown id shows a clear message listing the valid ids', async () => {
    const alert = app.page.locator('.embed-error[role="alert"]');
    expect(await alert.innerText()).toContain('Nothing to embed with the id “none-such”');
    const listed = await alert.locator('code').allInnerTexts();
    for (const id of [...sceneIds, ...derivationIds, ...sectionIds]) expect(listed).toContain(id);
  });

  it.each([
    ['scene', sceneIds],
    ['derivation', derivationIds],
    ['section', sectionIds],
  ] as const)(
    'every %s id renders alone',
    async (kind, ids) => {
      for (const id of ids) {
        await app.page.goto(new URL(`?embed=${id}`, baseUrl()).href, {
          waitUntil: 'domcontentloaded',
        });
        await app.page.waitForSelector('html[data-ready="true"]');
        const shown = await embedded(app.page);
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
    },
    300_000,
  );

  it('posts its height to the parent in the documented shape', async () => {
    const id = derivationIds[0];
    // The parent page: any page of the same server, its content replaced by an iframe.
    await app.page.goto(new URL('?embed=none-such', baseUrl()).href);
    await app.page.setContent(
      `<script>window.messages = []; addEventListener('message', (e) => messages.push(e.data));</script>` +
        `<iframe title="embed" style="width:360px;height:200px" src="${new URL(`?embed=${id}`, baseUrl()).href}"></iframe>`,
    );
    await app.page.waitForFunction(
      () => (window as unknown as { messages: unknown[] }).messages.length > 0,
    );
    const message = await app.page.evaluate(() =>
      (window as unknown as { messages: unknown[] }).messages.at(-1),
    );
    expect(message).toMatchObject({ type: 'quaternions:height', id });
    expect((message as { height: number }).height).toBeGreaterThan(100);
  }, 120_000);
});
