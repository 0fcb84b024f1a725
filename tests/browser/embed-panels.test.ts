// Embed mode: every derivation and section id renders alone, without page chrome.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { describeInBrowser, openApp, type AppPage } from './harness';
import { derivationIds, expectAlone, sectionIds } from './embed-support';

describeInBrowser('embed mode, derivations and sections', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await openApp('?embed=none-such', { waitFor: 'html[data-ready="true"]' });
  });
  afterAll(async () => {
    expect(app.errors).toEqual([]);
    expect(app.offOrigin).toEqual([]);
    await app.close();
  });

  it.each([
    ['derivation', derivationIds],
    ['section', sectionIds],
  ] as const)(
    'every %s id renders alone',
    async (kind, ids) => {
      for (const id of ids) await expectAlone(app.page, kind, id);
    },
    300_000,
  );
});
