// Render on demand: an idle page asks for no frames; far scenes get none; animations end by themselves.
import { describe, expect, it } from 'vitest';
import { FrameScheduler, type FrameClient } from '../../src/host/frame-scheduler';

/** A fake requestAnimationFrame: `step(ms)` runs the pending callback at time ms. */
function fakeFrames() {
  let pending: ((t: number) => void) | undefined;
  let requests = 0;
  return {
    request: (cb: (t: number) => void) => {
      requests++;
      pending = cb;
      return requests;
    },
    step(timeMs: number) {
      const cb = pending;
      pending = undefined;
      cb?.(timeMs);
    },
    get pending() {
      return pending !== undefined;
    },
    get requests() {
      return requests;
    },
  };
}

/** A client like a scene slot: near or far, dirty flag, an animation of n frames. */
function client({ near = true, animationFrames = 0 } = {}) {
  const c = {
    near,
    dirty: false,
    animationFrames,
    draws: [] as number[],
    wantsFrame: () => c.near && (c.dirty || c.animationFrames > 0),
    drawFrame(dt: number) {
      if (c.animationFrames > 0) c.animationFrames--;
      c.dirty = false;
      c.draws.push(dt);
    },
  };
  return c satisfies FrameClient;
}

/** A scheduler on fake frames, with `clients` added. */
function scheduling(...clients: FrameClient[]) {
  const f = fakeFrames();
  const s = new FrameScheduler(f.request);
  for (const c of clients) s.add(c);
  return { f, s };
}

describe('FrameScheduler', () => {
  it('an idle page requests no frame at all', () => {
    const { f, s } = scheduling(client(), client());
    s.request();
    expect(f.requests).toBe(0);
    expect(s.pending).toBe(false);
  });

  it('one change gives exactly one draw, then the loop stops', () => {
    const c = client();
    const { f, s } = scheduling(c);
    c.dirty = true;
    s.request();
    s.request(); // asking twice still schedules one frame
    expect(f.requests).toBe(1);
    f.step(16);
    expect(c.draws).toHaveLength(1);
    expect(f.pending).toBe(false);
  });

  it('a far scene is not drawn, and is drawn once it comes near', () => {
    const far = client({ near: false });
    const { f, s } = scheduling(far);
    far.dirty = true;
    s.request();
    expect(f.requests).toBe(0);
    far.near = true;
    s.request();
    f.step(0);
    expect(far.draws).toHaveLength(1);
  });

  it('only the clients that want a frame draw in it', () => {
    const a = client();
    const b = client();
    const { f, s } = scheduling(a, b);
    a.dirty = true;
    s.request();
    f.step(0);
    expect(a.draws).toHaveLength(1);
    expect(b.draws).toHaveLength(0);
  });

  it('an animation gets one frame per callback until it ends, with dt in seconds', () => {
    const c = client({ animationFrames: 3 });
    const { f, s } = scheduling(c);
    s.request();
    f.step(1000);
    f.step(1016);
    f.step(1048);
    expect(c.draws).toEqual([0, 0.016, 0.032]);
    expect(f.pending).toBe(false);
    expect(s.ticks).toBe(3);
  });

  it('dt is clamped after a long pause, and restarts at 0 after the loop went idle', () => {
    const c = client({ animationFrames: 2 });
    const { f, s } = scheduling(c);
    s.request();
    f.step(0);
    f.step(5000);
    expect(c.draws).toEqual([0, 0.1]);
    c.dirty = true;
    s.request();
    f.step(9000);
    expect(c.draws[2]).toBe(0);
  });

  it('a removed client gets no frames; stop cancels a pending frame', () => {
    const f = fakeFrames();
    let cancelled = 0;
    const s = new FrameScheduler(f.request, () => cancelled++);
    const c = client();
    s.add(c);
    c.dirty = true;
    s.request();
    s.stop();
    expect(cancelled).toBe(1);
    s.remove(c);
    s.request();
    f.step(0);
    expect(c.draws).toHaveLength(0);
  });

  it('onTick (?debug) hears each frame: its rAF time and how long its draws took', () => {
    const c = client({ animationFrames: 2 });
    const { f, s } = scheduling(c);
    const ticks: [number, number][] = [];
    s.onTick = (at, js) => ticks.push([at, js]);
    s.request();
    f.step(16);
    f.step(33);
    expect(ticks.map(([at]) => at)).toEqual([16, 33]);
    for (const [, js] of ticks) expect(js).toBeGreaterThanOrEqual(0);
  });
});
