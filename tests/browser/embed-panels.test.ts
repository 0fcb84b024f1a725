// Embed mode: every derivation and section id renders alone, without page chrome.
import { it } from 'vitest';
import { describeInBrowser } from './harness';
import { derivationIds, expectAlone, sectionIds, sharedEmbedPage } from './embed-support';

describeInBrowser('embed mode, derivations and sections', () => {
  const shared = sharedEmbedPage();

  it.each([
    ['derivation', derivationIds],
    ['section', sectionIds],
  ] as const)(
    'every %s id renders alone',
    async (kind, ids) => {
      for (const id of ids) await expectAlone(shared().page, kind, id);
    },
    300_000,
  );
});
