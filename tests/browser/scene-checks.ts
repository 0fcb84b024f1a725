// Shared checks and inputs for the scene browser tests: drag, type and press keys on a scene, and the
// checks several scenes share (draws and idles, renders alone in embed mode, keys redraw).
import type { Page } from 'playwright-core';
import { expect } from 'vitest';
import { runAxe, type AppPage } from './harness';
import {
  canvasPixels,
  frameOf,
  glContextCount,
  idleWindow,
  openInstrumented,
  saveScreenshot,
  settle,
  showScene,
  SCENES,
} from './scenes-support';

/** Plot text is 12 px; the viewBox follows the plot's width in whole pixels, so it may draw a hair smaller. */
export const PLOT_TEXT_PX = 11.9;

/** What a readout must never show. */
export const BAD_TEXT = /NaN|undefined|Infinity/;

/** How far the page scrolls sideways (0 or less: not at all). */
export const sideScroll = (page: Page): Promise<number> =>
  page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);

/** Drags across the middle of the scene's picture by (dx, dy) CSS pixels, from (fx, fy) of its size. */
export async function drag(
  page: Page,
  id: string,
  dx: number,
  dy: number,
  fx = 0.5,
  fy = 0.5,
): Promise<void> {
  const box = (await page.locator(`${frameOf(id)} .scene-viewport`).boundingBox())!;
  const x = box.x + box.width * fx;
  const y = box.y + box.height * fy;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 5 });
  await page.mouse.up();
}

/** Text of the scene's frame (controls and readouts). */
export const frameText = (page: Page, id: string) => page.locator(frameOf(id)).innerText();

/** Types into the textbox with this accessible name and presses Enter. */
export async function typeInto(page: Page, name: string, value: string): Promise<void> {
  const field = page.locator(SCENES).getByRole('textbox', { name, exact: true });
  await field.fill(value);
  await field.press('Enter');
}

/** The common checks: pixels, idle for 2 s, no NaN, no errors. */
export async function drawsAndIdles(app: AppPage, id: string, shot: string): Promise<void> {
  const { page } = app;
  await showScene(page, id);
  const frames = await settle(page, id);
  const px = await canvasPixels(page, id);
  expect(px.width).toBeGreaterThan(200);
  expect(px.opaque / (px.width * px.height)).toBeGreaterThan(0.02);
  expect(px.opaque / (px.width * px.height)).toBeLessThan(0.9);
  const idle = await idleWindow(page, id, frames, 2000); // the text check runs inside the window
  const text = await frameText(page, id);
  expect(text).not.toMatch(/NaN|undefined|Infinity/);
  await idle();
  await saveScreenshot(page, frameOf(id), shot); // may scroll: other scenes may come near and draw
  expect(app.errors).toEqual([]);
}

/** Pressing keys on the focused picture redraws the scene; returns the frames drawn. */
export async function keysRedraw(page: Page, id: string, keys: string[]): Promise<number> {
  await page.locator(`${frameOf(id)} .scene-viewport`).focus();
  const frames = await settle(page, id);
  const before = await canvasPixels(page, id);
  for (const k of keys) await page.keyboard.press(k);
  const after = await settle(page, id);
  expect((await canvasPixels(page, id)).hash).not.toBe(before.hash);
  return after - frames;
}

/** Embed mode: the scene's frame alone, drawn (many pixels) on the page's one context, no errors. */
export async function rendersAlone(app: AppPage, id: string, shot: string): Promise<void> {
  const { page } = app;
  expect(await page.locator('figure.scene-frame').count()).toBe(1);
  await showScene(page, id);
  await settle(page, id);
  expect((await canvasPixels(page, id)).opaque).toBeGreaterThan(1000);
  expect(await glContextCount(page)).toBe(1);
  await saveScreenshot(page, 'body', shot);
  expect(app.errors).toEqual([]);
}

/** Embed mode: one frame, mounted, drawn, idle at zero frames for 2 s, no NaN, no errors. */
export async function embedAlone(id: string, width = 1280): Promise<AppPage> {
  const app = await openInstrumented(`?embed=${id}`, { viewport: { width, height: 900 } });
  const { page } = app;
  expect(await page.locator('figure.scene-frame').count()).toBe(1);
  await showScene(page, id);
  const frames = await settle(page, id);
  expect((await canvasPixels(page, id)).opaque).toBeGreaterThan(1000);
  expect(await glContextCount(page)).toBe(1);
  const idle = await idleWindow(page, id, frames, 2000); // the checks below run inside the window
  expect(await page.locator(frameOf(id)).innerText()).not.toMatch(/NaN|undefined|Infinity/);
  expect(await runAxe(page, { include: frameOf(id) })).toEqual([]);
  await idle();
  return app;
}

/** Embed mode at 360 px (see embedAlone): the page is no wider than the phone; a screenshot. */
export async function aloneAt360(id: string, shot: string): Promise<AppPage> {
  const app = await embedAlone(id, 360);
  expect(await app.page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
    360,
  );
  await saveScreenshot(app.page, 'body', shot);
  return app;
}
