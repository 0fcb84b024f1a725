// The arcball scene in the real Chromium: a known drag gives θ and 2θ as the math module computes
// them, a closed loop brings Shoemake's object back and leaves the other turned, keys and touch work,
// the page does not scroll during a drag, embed mode shows the scene alone, and nothing logs errors.
import type { CDPSession, Page } from 'playwright-core';
import { afterEach, expect, it } from 'vitest';
import {
  followCursorQuat,
  screenToBallInCircle,
  shoemakeQuat,
  turnAngle,
} from '../../src/math/arcball';
import type { Pane } from '../../src/scenes/arcball/layout';
import {
  describeInBrowser,
  openApp,
  pageStill,
  saveScreenshot as saveWindowScreenshot,
  type AppPage,
  type OpenOptions,
} from './harness';
import { saveScreenshot, settle, showScene } from './scenes-support';

const FRAME = '#scene-arcball';

/** Opens the "More controls" fold the way a reader does: the objects, constraint and inertia are there. */
const openMore = (page: Page) =>
  page.locator(FRAME).getByText('More controls', { exact: true }).click();
const deg = (rad: number) => (rad * 180) / Math.PI;

/** The balls' geometry in page pixels (the picture's offset added). */
async function panes(page: Page): Promise<Record<string, Pane>> {
  return page.evaluate((frame) => {
    const f = document.querySelector<HTMLElement>(frame)!;
    const r = f.querySelector('.scene-viewport')!.getBoundingClientRect();
    const list = JSON.parse(f.dataset.panes ?? '[]') as Pane[];
    return Object.fromEntries(
      list.map((p) => [p.controller, { ...p, cx: p.cx + r.left, cy: p.cy + r.top }]),
    );
  }, FRAME);
}

/** Each object's quaternion (full precision, from the frame's data attributes) and the readout cells. */
async function readScene(page: Page) {
  return page.evaluate((frame) => {
    const f = document.querySelector<HTMLElement>(frame)!;
    const q = (s: string | undefined) => (s ?? '').split(' ').map(Number);
    const cell = (c: string, i: number) =>
      f.querySelector(`tr[data-controller="${c}"] td:nth-of-type(${i})`)?.textContent ?? '';
    return {
      follow: q(f.dataset.qFollow),
      shoemake: q(f.dataset.qShoemake),
      dragging: f.dataset.dragging,
      ball: cell('shoemake', 1),
      turnFollow: cell('follow', 2),
      turnShoemake: cell('shoemake', 2),
      text: f.querySelector('.scene-controls')!.textContent ?? '',
      live: f.querySelector('.arcball-live')?.textContent ?? '',
    };
  }, FRAME);
}

/** Largest component of q·p⁻¹ − (±1): how far q is from the pose p (0: the same pose, same sign or not). */
function fromPose(q: number[], p: number[]): number {
  const [w, x, y, z] = q as [number, number, number, number];
  const [pw, px, py, pz] = p as [number, number, number, number];
  // q p* for unit p, scalar first
  const r = [
    w * pw + x * px + y * py + z * pz,
    -w * px + x * pw - y * pz + z * py,
    -w * py + y * pw - z * px + x * pz,
    -w * pz + z * pw - x * py + y * px,
  ];
  return Math.min(
    ...[1, -1].map((s) => Math.max(Math.abs(r[0]! - s), ...r.slice(1).map(Math.abs))),
  );
}
/** The angle (degrees) that turns pose p into pose q. */
const turnBetween = (q: number[], p: number[]) =>
  deg(2 * Math.acos(Math.min(1, Math.abs(q.reduce((sum, c, i) => sum + c * p[i]!, 0)))));
/** Where the picture is on the screen (moves if the page scrolls; not if content above it changes size). */
const pictureTop = (page: Page) =>
  page.evaluate(
    (frame) => document.querySelector(`${frame} .scene-viewport`)!.getBoundingClientRect().top,
    FRAME,
  );
/** Waits until the picture stays put (a smooth scroll or late layout above it has ended). */
const stillPicture = (page: Page): Promise<number> => pageStill(page, `${FRAME} .scene-viewport`);
/** The degrees a cell starts with ("179.5°" reads 179.5). */
const readDegrees = (text: string) => Number(/^[−-]?[\d.]+/.exec(text)?.[0].replace('−', '-'));

async function openArcball(path = '?embed=arcball', options: OpenOptions = {}): Promise<AppPage> {
  const app = await openApp(path, options);
  await showScene(app.page, 'arcball');
  return app;
}

describeInBrowser('arcball scene', () => {
  let app: AppPage | undefined;
  afterEach(async () => {
    expect(app?.errors ?? []).toEqual([]);
    await app?.close();
    app = undefined;
  });

  it('embed mode shows the arcball alone, two balls drawn over the objects', async () => {
    app = await openArcball();
    const { page } = app;
    const ids = await page.$$eval('.embed-root > *', (els) =>
      els.map((e) => (e as HTMLElement).dataset.scene),
    );
    expect(ids).toEqual(['arcball']);
    expect(Object.keys(await panes(page))).toEqual(['follow', 'shoemake']);
    expect(await page.locator(`${FRAME} .arcball-circle`).count()).toBe(2);
    expect(await page.locator(`${FRAME} .scene-controls`).innerText()).not.toMatch(/NaN|undefined/);
  });

  it('a drag of known start and end reads θ and 2θ as the math module computes them (within 0.1°)', async () => {
    app = await openArcball();
    const { page } = app;
    const p = (await panes(page)).follow!;
    const [x0, y0, x1, y1] = [
      p.cx - 0.3 * p.r,
      p.cy + 0.1 * p.r,
      p.cx + 0.55 * p.r,
      p.cy - 0.35 * p.r,
    ];
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    await page.mouse.move(x1, y1, { steps: 1 }); // one move: a single drag u → v, no path in between
    const u = screenToBallInCircle(x0, y0, p.cx, p.cy, p.r);
    const v = screenToBallInCircle(x1, y1, p.cx, p.cy, p.r);
    const theta = deg(Math.acos(u.x * v.x + u.y * v.y + u.z * v.z));
    const mid = await readScene(page);
    expect(mid.dragging).toBe('true');
    expect(Math.abs(readDegrees(mid.ball) - theta)).toBeLessThanOrEqual(0.1);
    expect(
      Math.abs(readDegrees(mid.turnFollow) - deg(turnAngle(followCursorQuat(u, v)))),
    ).toBeLessThanOrEqual(0.1);
    expect(
      Math.abs(readDegrees(mid.turnShoemake) - deg(turnAngle(shoemakeQuat(u, v)))),
    ).toBeLessThanOrEqual(0.1);
    expect(Math.abs(readDegrees(mid.turnShoemake) - 2 * theta)).toBeLessThanOrEqual(0.1);
    expect(mid.text).toMatch(/speed-up, Shoemake ÷ follow: 2\.00×/);
    expect(await page.locator(`${FRAME} .arcball-note-row:not([hidden])`).count()).toBe(0); // one straight move: θ
    expect(mid.text).toMatch(
      /\(x′, y′\) = \(0\.550, 0\.350\) → on the ball \(0\.550, 0\.350, 0\.758\)/,
    );
    await settle(page, 'arcball');
    await saveScreenshot(page, FRAME, 'arcball-mid-drag');
    await page.mouse.up();
    const after = await readScene(page);
    expect(after.dragging).toBe('false');
    expect(mid.text).toMatch(/Dragging: θ = .+° on the ball;.*release to see the result/i);
    expect(after.turnShoemake).toBe(mid.turnShoemake); // the last drag stays in the table after release
    expect(after.text).toMatch(/Last drag/);
    expect(after.text).toMatch(/speed-up, Shoemake ÷ follow \(last drag\): 2\.00×/);
    expect(after.live).toMatch(
      /Shoemake’s arcball: q_total = \(.+\), turned .+° from the rest pose/,
    );
  });

  it('a closed loop: Shoemake’s drag is the identity (1e-9), the other object is left turned', async () => {
    app = await openArcball();
    const { page } = app;
    const p = (await panes(page)).shoemake!;
    const before = await readScene(page);
    const start = { x: p.cx + 0.2 * p.r, y: p.cy };
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 60; i++) {
      const t = (2 * Math.PI * i) / 60;
      await page.mouse.move(
        p.cx + 0.2 * p.r + 0.5 * p.r * (Math.cos(t) - 1),
        p.cy + 0.5 * p.r * Math.sin(t),
      );
    }
    await page.mouse.move(start.x, start.y);
    await page.mouse.up();
    const s = await readScene(page);
    expect(fromPose(s.shoemake, before.shoemake)).toBeLessThan(1e-9); // q_drag = q_total q_start⁻¹ = ±1
    expect(turnBetween(s.follow, before.follow)).toBeGreaterThan(5);
    expect(s.text).toMatch(
      /Closed loop: Shoemake’s object is back where it started .*; the follow-the-cursor object is left turned by \d+\.\d°/,
    );
    await settle(page, 'arcball');
    await saveScreenshot(page, FRAME, 'arcball-after-loop');
  });

  it('a curved drag: the follow-the-cursor row says, in plain words, why its turn is not θ', async () => {
    app = await openArcball();
    const { page } = app;
    const p = (await panes(page)).follow!;
    // Half a circle over the top of the ball, from left to right: θ is the end points' angle.
    await page.mouse.move(p.cx - 0.7 * p.r, p.cy);
    await page.mouse.down();
    for (let i = 1; i <= 40; i++) {
      const t = (Math.PI * i) / 40;
      await page.mouse.move(p.cx - 0.7 * p.r * Math.cos(t), p.cy - 0.7 * p.r * Math.sin(t));
    }
    await page.mouse.up();
    const s = await readScene(page);
    const ball = readDegrees(s.ball);
    expect(Math.abs(readDegrees(s.turnFollow) - ball)).toBeGreaterThan(1); // the figures differ…
    const note = page.locator(`${FRAME} tr[data-note-for="follow"] .arcball-turn-note`);
    expect(await note.isVisible()).toBe(true); // …and the row says why, where the reader compares them
    expect(await note.innerText()).toBe(
      'Not θ, and not an error: this version is applied step by step along your curved drag, and its steps add up to a different angle.',
    );
    expect(s.turnShoemake).toMatch(/^\d+\.\d°$/); // Shoemake's steps telescope: no note
    expect(s.text).not.toMatch(/NaN|Infinity|undefined/);
    await settle(page, 'arcball');
    await saveScreenshot(page, FRAME, 'arcball-curved-drag');
    // The note sits just under the follow-the-cursor row, as wide as the table.
    const [rowBox, noteBox, tableBox] = await Promise.all(
      [`tr[data-controller="follow"]`, `tr[data-note-for="follow"]`, '.arcball-table'].map(
        async (s) => (await page.locator(`${FRAME} ${s}`).boundingBox())!,
      ),
    );
    expect(Math.abs(noteBox.y - (rowBox.y + rowBox.height))).toBeLessThan(1);
    expect(noteBox.width).toBeCloseTo(tableBox.width, 0);
    expect(await page.locator(`${FRAME} tr[data-note-for="shoemake"]`).isVisible()).toBe(false);
    // A straight key step turns the follow object by θ exactly: the note goes.
    await page.locator(`${FRAME} .scene-viewport`).focus();
    await page.keyboard.press('ArrowRight');
    expect(await note.isVisible()).toBe(false);
  });

  it('past a half turn, the orientation line gives q_total’s angle and the rotation’s, and why they differ', async () => {
    app = await openArcball();
    const { page } = app;
    await page.locator(`${FRAME} .scene-viewport`).focus();
    // 14 steps of 15° for Shoemake's object: its q_total passes w = 0 (its own angle over 180°).
    for (let i = 0; i < 14; i++) await page.keyboard.press('ArrowRight');
    const s = await readScene(page);
    expect(s.shoemake[0]).toBeLessThan(0);
    await openMore(page);
    const line = (await page.locator(`${FRAME} .arcball-orientation`).innerText())
      .split('\n')
      .find((l) => l.startsWith('Shoemake’s arcball'))!;
    const turned = Number(/turned ([\d.]+)° from the rest pose/.exec(line)![1]);
    const own = Number(/q_total’s own angle is ([\d.]+)°/.exec(line)![1]);
    expect(own).toBeGreaterThan(180);
    // The turn named is the rotation's, the smaller angle: the object's angle from the rest pose.
    expect(Math.abs(turned - turnBetween(s.shoemake, [1, 0, 0, 0]))).toBeLessThanOrEqual(0.1);
    expect(turned).toBeCloseTo(360 - own, 5);
    expect(line).toContain('−q_total is the same rotation (q and −q always are: the double cover)');
    expect(line).toContain(`the smaller one, 360° − ${own.toFixed(1)}° = ${turned.toFixed(1)}°`);
    expect(line).not.toMatch(/NaN|Infinity|undefined/);
  });

  it('a drag straight across the ball turns Shoemake’s object a full 360°', async () => {
    app = await openArcball();
    const { page } = app;
    const p = (await panes(page)).shoemake!;
    await page.mouse.move(p.cx - p.r - 8, p.cy); // just outside: pushed onto the rim, (−1, 0, 0)
    await page.mouse.down();
    await page.mouse.move(p.cx + p.r + 8, p.cy, { steps: 40 }); // to (1, 0, 0): θ = 180°
    const mid = await readScene(page);
    expect(readDegrees(mid.ball)).toBeCloseTo(180, 6);
    expect(readDegrees(mid.turnShoemake)).toBeCloseTo(360, 6);
    expect(readDegrees(mid.turnFollow)).toBeCloseTo(180, 6);
    await page.mouse.up();
    expect((await readScene(page)).text).toMatch(/a full turn/);
  });

  it('a drag that leaves the picture keeps going on the rim; the arrow keys turn through the 2θ math', async () => {
    app = await openArcball();
    const { page } = app;
    // With a mouse, the hint says what the keys do as well as what a drag does.
    expect(await page.locator(`${FRAME} .scene-hint .hint-drag`).isVisible()).toBe(true);
    expect(await page.locator(`${FRAME} .scene-hint .hint-keys`).isVisible()).toBe(true);
    const p = (await panes(page)).follow!;
    await page.mouse.move(p.cx, p.cy);
    await page.mouse.down();
    await page.mouse.move(-300, p.cy - 900, { steps: 10 }); // far outside the canvas and the window
    const off = await readScene(page);
    expect(off.text).toMatch(/outside: pushed onto the rim/);
    expect(off.text).not.toMatch(/NaN|undefined/);
    await page.mouse.up();
    await page.locator('button', { hasText: 'Reset' }).click();
    await page.locator(`${FRAME} .scene-viewport`).focus();
    const start = await readScene(page);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    let s = await readScene(page);
    expect(turnBetween(s.shoemake, start.shoemake)).toBeCloseTo(30, 6); // 2 × 2θ, θ = 7.5°
    expect(turnBetween(s.follow, start.follow)).toBeCloseTo(15, 6);
    expect(s.live).toMatch(
      /Shoemake’s arcball: q_total = \(.+\), turned \d+\.\d° from the rest pose/,
    );
    // The table reads the last key step as a drag: θ = 7.5° on the ball, 7.5° and 15.0° turned.
    expect([s.ball, s.turnFollow, s.turnShoemake]).toEqual(['7.5°', '7.5°', '15.0°']);
    await page.keyboard.press('Shift+ArrowLeft');
    s = await readScene(page);
    expect(turnBetween(s.shoemake, start.shoemake)).toBeCloseTo(29, 6);
  });

  it('a touch drag on a 360 px phone turns the objects, and the page does not scroll', async () => {
    app = await openArcball('', {
      viewport: { width: 360, height: 740 },
      hasTouch: true,
      isMobile: true,
      deviceScaleFactor: 2,
    });
    const { page } = app;
    // A phone has no keys to press: its hint says only what a drag does.
    expect(await page.locator(`${FRAME} .scene-hint .hint-drag`).isVisible()).toBe(true);
    expect(await page.locator(`${FRAME} .scene-hint .hint-keys`).isHidden()).toBe(true);
    await page
      .locator(FRAME)
      .evaluate((f) => f.querySelector('.scene-viewport')!.scrollIntoView({ block: 'center' }));
    const topBefore = await stillPicture(page);
    const p = (await panes(page)).shoemake!;
    expect(p.cx + p.r).toBeLessThanOrEqual(360);
    const before = await readScene(page);
    const cdp: CDPSession = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
      cdp.send('Input.dispatchTouchEvent', {
        type,
        touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }],
      });
    await touch('touchStart', p.cx, p.cy + 0.6 * p.r);
    for (let i = 1; i <= 12; i++)
      await touch('touchMove', p.cx, p.cy + 0.6 * p.r - (1.1 * p.r * i) / 12);
    const mid = await readScene(page);
    expect(mid.dragging).toBe('true');
    expect(readDegrees(mid.turnShoemake)).toBeGreaterThan(30);
    expect(Math.abs((await pictureTop(page)) - topBefore)).toBeLessThan(1); // the page stayed put
    await saveWindowScreenshot(page, 'arcball-phone-touch'); // the window as it is: no scrolling
    await touch('touchEnd', 0, 0);
    expect(Math.abs((await pictureTop(page)) - topBefore)).toBeLessThan(1);
    expect(turnBetween((await readScene(page)).shoemake, before.shoemake)).toBeGreaterThan(30);
    // A touch taken away by the browser (pointercancel) ends the drag cleanly, no NaN.
    await touch('touchStart', p.cx, p.cy);
    await touch('touchMove', p.cx + 20, p.cy);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchCancel', touchPoints: [] });
    const cancelled = await readScene(page);
    expect(cancelled.dragging).toBe('false');
    expect(cancelled.shoemake.every(Number.isFinite)).toBe(true);
    expect(cancelled.text).not.toMatch(/NaN|undefined/);
    expect(Math.abs((await pictureTop(page)) - topBefore)).toBeLessThan(1);
  });

  it('with inertia on, a flick keeps the objects turning after release, slowing until the spin stops; a press stops it', async () => {
    app = await openArcball();
    const { page } = app;
    await openMore(page);
    await page.locator(FRAME).getByLabel('Keep spinning after release (inertia)').check();
    // The flick runs inside the page, so its last move and the release come within one frame (a
    // release later than 80 ms after the last move is a stop, not a flick), however busy the machine.
    const flick = async () => {
      const p = (await panes(page)).shoemake!;
      await page.evaluate(
        async ({ frame, x, y, step }) => {
          const target = document.querySelector<HTMLElement>(`${frame} .scene-viewport`)!;
          const fire = (type: string, dx: number) =>
            target.dispatchEvent(
              new PointerEvent(type, {
                pointerId: 7,
                pointerType: 'mouse',
                button: 0,
                buttons: 1,
                bubbles: true,
                cancelable: true,
                clientX: x + dx,
                clientY: y,
              }),
            );
          fire('pointerdown', 0);
          for (let i = 1; i <= 6; i++) {
            await new Promise(requestAnimationFrame);
            fire('pointermove', step * i);
          }
          fire('pointerup', step * 6);
        },
        { frame: FRAME, x: p.cx - 0.3 * p.r, y: p.cy, step: 0.08 * p.r },
      );
    };
    await flick();
    const atRelease = (await readScene(page)).shoemake;
    await page.waitForTimeout(150);
    const soon = (await readScene(page)).shoemake;
    expect(turnBetween(soon, atRelease)).toBeGreaterThan(0.5); // still turning after the release
    await expect
      .poll(async () => (await readScene(page)).live, { timeout: 20_000 })
      .toContain('The spin has stopped.');
    const stopped = (await readScene(page)).shoemake;
    await page.waitForTimeout(300);
    expect(fromPose((await readScene(page)).shoemake, stopped)).toBeLessThan(1e-12); // and it stays stopped
    expect(stopped.every(Number.isFinite)).toBe(true);

    // A new press ends a spin at once (on the picture, brought back into view: checking the
    // inertia box in "More controls" scrolled the page).
    await page.locator(`${FRAME} .scene-viewport`).scrollIntoViewIfNeeded();
    await flick();
    const p = (await panes(page)).shoemake!;
    await page.mouse.move(p.cx, p.cy + 0.4 * p.r);
    await page.mouse.down();
    const held = (await readScene(page)).shoemake;
    await page.waitForTimeout(250);
    expect(fromPose((await readScene(page)).shoemake, held)).toBeLessThan(1e-12);
    await page.mouse.up();
  });

  it('inertia is off and cannot be switched on when the system asks for reduced motion', async () => {
    app = await openArcball('?embed=arcball', { reducedMotion: 'reduce' });
    await openMore(app.page);
    const box = app.page.locator(FRAME).getByRole('checkbox');
    await expect.poll(() => box.isDisabled()).toBe(true);
    expect(await app.page.locator(FRAME).innerText()).toContain(
      'Inertia is off: your system asks for reduced motion',
    );
  });

  it('a mouse drag on the full page does not scroll it; single mode shows one object', async () => {
    app = await openArcball('');
    const { page } = app;
    const topBefore = await stillPicture(page);
    const p = (await panes(page)).follow!;
    await page.mouse.move(p.cx, p.cy + 0.5 * p.r);
    await page.mouse.down();
    await page.mouse.move(p.cx, p.cy - 0.8 * p.r, { steps: 10 });
    await page.mouse.wheel(0, 0);
    expect(Math.abs((await pictureTop(page)) - topBefore)).toBeLessThan(1);
    await page.mouse.up();
    await openMore(page);
    await page.locator(FRAME).getByLabel('Shoemake’s only').check();
    expect(Object.keys(await panes(page))).toEqual(['shoemake']);
    await settle(page, 'arcball');
    await saveScreenshot(page, FRAME, 'arcball-single');
  });
});
