// The store: typed get/set, batched notifications, unsubscribe, and nothing heard when nothing changed.
import { describe, expect, it, vi } from 'vitest';
import { createStore, type Schedule } from '../../src/state/store';

/** A scheduler the test runs by hand: `run()` is "the next frame". */
function manualSchedule(): { schedule: Schedule; run(): void; queued(): number } {
  let queue: (() => void)[] = [];
  return {
    schedule: (f) => void queue.push(f),
    run() {
      const q = queue;
      queue = [];
      q.forEach((f) => f());
    },
    queued: () => queue.length,
  };
}

/** A store on a manual schedule with one listener subscribed: where most tests start. */
function subscribed<T extends object>(initial: T) {
  const m = manualSchedule();
  const s = createStore(initial, m.schedule);
  const listener = vi.fn();
  const off = s.subscribe(listener);
  return { m, s, listener, off };
}

describe('store', () => {
  it('get returns the latest set at once, before any subscriber hears', () => {
    const s = createStore({ yaw: 0, pitch: 0 }, manualSchedule().schedule);
    s.set({ yaw: 1 });
    expect(s.get()).toEqual({ yaw: 1, pitch: 0 });
  });

  it('batches many sets in one task into one notification with the final state', () => {
    const { m, s, listener } = subscribed({ yaw: 0, pitch: 0 });
    s.set({ yaw: 1 });
    s.set({ pitch: 2 });
    s.set((st) => ({ yaw: st.yaw + 1 }));
    expect(listener).not.toHaveBeenCalled();
    expect(m.queued()).toBe(1);
    m.run();
    expect(listener).toHaveBeenCalledTimes(1);
    expect(listener).toHaveBeenCalledWith({ yaw: 2, pitch: 2 }, { yaw: 0, pitch: 0 });
  });

  it('setting equal values schedules nothing and notifies no one', () => {
    const { m, s, listener } = subscribed({ yaw: 0, name: 'a' });
    s.set({ yaw: 0, name: 'a' });
    expect(m.queued()).toBe(0);
    m.run();
    expect(listener).not.toHaveBeenCalled();
  });

  it('a change undone within the batch notifies no one', () => {
    const { m, s, listener } = subscribed({ yaw: 0 });
    const before = s.get();
    s.set({ yaw: 1 });
    s.set({ yaw: 0 });
    m.run();
    expect(listener).not.toHaveBeenCalled();
    expect(s.get()).toBe(before);
  });

  it('unsubscribe stops notifications, also for a batch already pending', () => {
    const { m, s, listener, off } = subscribed({ n: 0 });
    s.set({ n: 1 });
    off();
    m.run();
    expect(listener).not.toHaveBeenCalled();
  });

  it('flush delivers a pending batch at once', () => {
    const { m, s, listener } = subscribed({ n: 0 });
    s.set({ n: 5 });
    s.flush();
    expect(listener).toHaveBeenCalledWith({ n: 5 }, { n: 0 });
    m.run();
    expect(listener).toHaveBeenCalledTimes(1);
  });

  it('a set inside a listener is delivered in the next batch', () => {
    const m = manualSchedule();
    const s = createStore({ n: 0 }, m.schedule);
    const seen: number[] = [];
    s.subscribe((st) => {
      seen.push(st.n);
      if (st.n < 3) s.set({ n: st.n + 1 });
    });
    s.set({ n: 1 });
    m.run();
    m.run();
    m.run();
    expect(seen).toEqual([1, 2, 3]);
  });

  it('the default schedule delivers at the end of the current task', async () => {
    const s = createStore({ n: 0 });
    const listener = vi.fn();
    s.subscribe(listener);
    s.set({ n: 1 });
    s.set({ n: 2 });
    expect(listener).not.toHaveBeenCalled();
    await Promise.resolve();
    expect(listener).toHaveBeenCalledTimes(1);
    expect(listener).toHaveBeenCalledWith({ n: 2 }, { n: 0 });
  });
});
