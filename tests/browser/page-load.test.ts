// The app loads in a real Chromium with no console errors and no requests off its own origin.
import { afterEach, expect, it } from 'vitest';
import { describeInBrowser, openApp, type AppPage } from './harness';

describeInBrowser('page load', () => {
  let app: AppPage | undefined;
  afterEach(async () => app?.close());

  it('loads with zero console errors and zero off-origin requests', async () => {
    app = await openApp('');
    await app.page.waitForLoadState('networkidle');
    expect(await app.page.title()).toMatch(/Quaternions/);
    expect(app.errors).toEqual([]);
    expect(app.offOrigin).toEqual([]);
  });

  it('shows the lecture agenda', async () => {
    app = await openApp('');
    const text = await app.page.locator('body').innerText();
    expect(text).toContain('Shortcomings of other rotation methods');
    expect(text).toContain('Quaternion operations');
    expect(text).toContain('Rotations with quaternions');
  });
});
