// embed.js from a course page on another origin (a second loopback port): the elements make their
// iframes, size them to their content from the height messages, pass a state attribute into the
// scene, and an unknown id shows the list of ids.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { BrowserContext } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { baseUrl, describeInBrowser, getBrowser } from './harness';

describeInBrowser('embed.js on a course page of another origin', () => {
  let server: Server;
  let course = '';
  let context: BrowserContext;

  beforeAll(async () => {
    const page = (script: string) =>
      `<!doctype html><html lang="en"><head><title>Course</title></head><body><h1>Week 3</h1>` +
      `<quaternion-derivation id="polar-multiplication"></quaternion-derivation>` +
      `<quaternion-scene id="quaternion-calculator" state="calc-q1=0.5,-1,2,0"></quaternion-scene>` +
      `<quaternion-scene id="none-such"></quaternion-scene>` +
      `<script src="${script}" async></script></body></html>`;
    server = createServer((_req, res) => {
      res.setHeader('content-type', 'text/html');
      res.end(page(new URL('embed.js', baseUrl()).href));
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    course = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
    context = await (await getBrowser()).newContext({ viewport: { width: 1000, height: 800 } });
  });

  afterAll(async () => {
    await context?.close();
    await new Promise((resolve) => server?.close(resolve));
  });

  it('sizes each frame to its content, passes the state, and lists the ids for an unknown one', async () => {
    expect(new URL(course).origin).not.toBe(new URL(baseUrl()).origin);
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(course, { waitUntil: 'load' });
    const frameOf = (selector: string) => page.locator(`${selector} > iframe`);
    // Each frame's height follows the height its page posted (data-posted-height on its root).
    for (const selector of [
      'quaternion-derivation',
      'quaternion-scene[id="quaternion-calculator"]',
    ]) {
      const frame = frameOf(selector);
      await frame.scrollIntoViewIfNeeded();
      const inner = (await frame.elementHandle())!;
      const content = (await inner.contentFrame())!;
      await content.waitForSelector('.embed-root[data-posted-height]');
      await expect
        .poll(async () => {
          const posted = await content.locator('.embed-root').getAttribute('data-posted-height');
          const shown = await frame.evaluate((f) => (f as HTMLIFrameElement).style.height);
          return shown === `${posted}px` && shown !== '480px';
        })
        .toBe(true);
    }
    const calculator = (await (await frameOf(
      'quaternion-scene[id="quaternion-calculator"]',
    ).elementHandle())!.contentFrame())!;
    await calculator.waitForSelector('[data-quat="q1"] [data-field="x"]');
    const q1 = ['w', 'x', 'y', 'z'].map((f) =>
      calculator.locator(`[data-quat="q1"] [data-field="${f}"]`).inputValue(),
    );
    expect(await Promise.all(q1)).toEqual(['0.5', '-1', '2', '0']);

    const unknown = frameOf('quaternion-scene[id="none-such"]');
    await unknown.scrollIntoViewIfNeeded();
    const message = (await (await unknown.elementHandle())!.contentFrame())!.locator(
      '.embed-error',
    );
    expect(await message.locator('h1').innerText()).toContain('“none-such”');
    expect(await message.locator('code').allInnerTexts()).toContain('arcball');
    expect(errors).toEqual([]);
    await page.close();
  });
});
