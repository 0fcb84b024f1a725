// The built page is locked down (vite.config.ts, contentSecurityPolicy): scripts only from its own
// origin or the build's own inline script, by hash. A script injected at run time does not run, and
// hostile addresses show their text as text. Chromium logs every violation as a console error, so
// every browser test that expects no errors also holds the page to the policy: the full scroll in
// scenes-host, presenter mode in lecture-presenter, each embed in embed-panels and embed.
import type { Page } from 'playwright-core';
import { expect, it } from 'vitest';
import { describeInBrowser, openApp } from './harness';

/** Records the page's policy violations in window.__violations, from before its first script. */
const RECORD_VIOLATIONS = `(() => {
  window.__violations = [];
  document.addEventListener('securitypolicyviolation', (e) =>
    window.__violations.push(e.effectiveDirective + ' ' + e.blockedURI));
})();`;

/** Markup that runs a script if it is ever parsed as HTML. */
const HOSTILE = '<img src=x onerror="window.__pwned=1">';

const violations = (page: Page): Promise<string[]> =>
  page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);

describeInBrowser('content security policy', () => {
  it('the page allows scripts only from its own origin: one injected at run time is refused and reported', async () => {
    const app = await openApp('', { initScript: RECORD_VIOLATIONS, waitFor: 'html[data-ready]' });
    const policy = await app.page.getAttribute(
      'meta[http-equiv="Content-Security-Policy"]',
      'content',
    );
    const scriptSrc = policy?.split(';').find((d) => d.trim().startsWith('script-src')) ?? '';
    expect(policy).toContain("default-src 'self'");
    expect(scriptSrc).toMatch(/^ ?script-src 'self'( 'sha256-[A-Za-z0-9+/=]+')*$/);
    expect(await violations(app.page)).toEqual([]); // the page's own inline script matches its hash
    const ran = await app.page.evaluate(async () => {
      const s = document.createElement('script');
      s.textContent = 'window.__injected = true';
      document.body.append(s);
      await new Promise((r) => setTimeout(r, 50));
      return (window as unknown as { __injected?: boolean }).__injected ?? false;
    });
    expect(ran).toBe(false);
    expect(await violations(app.page)).toEqual(['script-src-elem inline']);
    expect(app.errors).toHaveLength(1);
    expect(app.errors[0]).toMatch(/violates the following Content Security Policy directive/);
  });

  it.each([
    ['an embed id', `?embed=${encodeURIComponent(HOSTILE)}`],
    ['a calculator state', `?calc-q1=${encodeURIComponent(HOSTILE)}#quaternion-calculator`],
    ['a hash', `#${encodeURIComponent(HOSTILE)}`],
  ])('markup in %s runs no script and is never parsed as markup', async (_, path) => {
    const app = await openApp(path, { initScript: RECORD_VIOLATIONS, waitFor: 'html[data-ready]' });
    const seen = await app.page.evaluate(() => ({
      pwned: (window as unknown as { __pwned?: number }).__pwned ?? 0,
      images: document.querySelectorAll('img[src="x"]').length,
    }));
    expect(seen).toEqual({ pwned: 0, images: 0 });
    expect(await violations(app.page)).toEqual([]);
    expect(app.errors).toEqual([]);
    if (path.startsWith('?calc-q1=')) {
      // The calculator says which part of the link it could not read, quoting it as text.
      expect(
        await app.page.locator('#scene-quaternion-calculator .calc-link-note').innerText(),
      ).toContain(`“calc-q1=${HOSTILE}” cannot be read`);
    }
    if (path.startsWith('?embed=')) {
      // The message names the id as the reader typed it, as text.
      expect(await app.page.locator('.embed-error h1').innerText()).toBe(
        `Nothing to embed with the id “${HOSTILE}”`,
      );
    }
  });
});
