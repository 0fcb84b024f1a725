// Embed mode: every scene id renders alone without page chrome, the page posts its height to the
// parent, and an unknown id lists the valid ones (derivations and sections: embed-panels.test.ts).
import { expect, it } from 'vitest';
import { baseUrl, describeInBrowser } from './harness';
import { derivationIds, expectAlone, sceneIds, sectionIds, sharedEmbedPage } from './embed-support';

describeInBrowser('embed mode', () => {
  const shared = sharedEmbedPage();

  it('an unknown id shows a clear message listing the valid ids', async () => {
    const alert = shared().page.locator('.embed-error[role="alert"]');
    expect(await alert.innerText()).toContain('Nothing to embed with the id “none-such”');
    const listed = await alert.locator('code').allInnerTexts();
    for (const id of [...sceneIds, ...derivationIds, ...sectionIds]) expect(listed).toContain(id);
  });

  it('every scene id renders alone', async () => {
    for (const id of sceneIds) await expectAlone(shared().page, 'scene', id);
  }, 300_000);

  it('posts its height to the parent in the documented shape', async () => {
    const id = derivationIds[0];
    // The parent page: any page of the same server, its content replaced by an iframe. The
    // listener goes in through the DevTools protocol: the page's policy refuses inline scripts.
    await shared().page.goto(new URL('?embed=none-such', baseUrl()).href);
    await shared().page.evaluate(
      (src) => {
        const w = window as unknown as { messages: unknown[] };
        w.messages = [];
        addEventListener('message', (e) => w.messages.push(e.data));
        document.body.innerHTML = `<iframe title="embed" style="width:360px;height:200px" src="${src}"></iframe>`;
      },
      new URL(`?embed=${id}`, baseUrl()).href,
    );
    await shared().page.waitForFunction(
      () => (window as unknown as { messages: unknown[] }).messages.length > 0,
    );
    const message = await shared().page.evaluate(() =>
      (window as unknown as { messages: unknown[] }).messages.at(-1),
    );
    expect(message).toMatchObject({ type: 'quaternions:height', id });
    expect((message as { height: number }).height).toBeGreaterThan(100);
  }, 120_000);
});
