// What a reader's browser measures of the page: long tasks, largest contentful paint and layout
// shifts (PerformanceObservers installed before the page's first script), and a full scroll from
// top to bottom. Timings are reported, not asserted; layout shift is exported so it can be asserted.
import type { Page } from 'playwright-core';

/**
 * Runs before the page's scripts (page.addInitScript): keeps every long task, LCP candidate and
 * layout shift in window.__pageMetrics, with buffered: true so nothing before it is missed. A
 * shift's sources are described when it happens (the nodes may be gone by the time it is read).
 */
export const METRICS_INIT_SCRIPT = `(() => {
  const m = (window.__pageMetrics = { longTasks: [], lcp: [], shifts: [] });
  const describe = (node) => {
    if (!node || node.nodeType !== 1) return node ? node.nodeName.toLowerCase() : '(gone)';
    const id = node.id ? '#' + node.id : '';
    const cls = node.classList.length ? '.' + [...node.classList].slice(0, 2).join('.') : '';
    const place = node.closest('section[id], figure[id]');
    const inside = place && place !== node ? ' in #' + place.id : '';
    return node.localName + id + cls + inside;
  };
  const watch = (type, keep) => {
    try {
      new PerformanceObserver((list) => list.getEntries().forEach(keep)).observe({ type, buffered: true });
    } catch {}
  };
  watch('longtask', (e) => m.longTasks.push({ start: e.startTime, duration: e.duration }));
  watch('largest-contentful-paint', (e) => m.lcp.push({ start: e.startTime, size: e.size }));
  watch('layout-shift', (e) =>
    m.shifts.push({
      start: e.startTime,
      value: e.value,
      input: e.hadRecentInput,
      sources: (e.sources || []).map((s) => describe(s.node)),
    }),
  );
})();`;

/** What METRICS_INIT_SCRIPT keeps. */
interface RawMetrics {
  longTasks: { start: number; duration: number }[];
  lcp: { start: number; size: number }[];
  shifts: { start: number; value: number; input: boolean; sources: string[] }[];
}

declare global {
  interface Window {
    __pageMetrics?: RawMetrics;
  }
}

/** Cumulative layout shift in a time window: the sum of shifts without recent input, and the largest few. */
export interface LayoutShift {
  cls: number;
  largest: { at: number; value: number; sources: string[] }[];
}

/** Layout shift between page times `from` and `to` (ms since navigation), from window.__pageMetrics. */
export function layoutShift(page: Page, from = 0, to = Infinity): Promise<LayoutShift> {
  return page.evaluate(
    ([a, b]) => {
      const shifts = window.__pageMetrics!.shifts.filter(
        (s) => !s.input && s.start >= a && s.start <= b,
      );
      return {
        cls: shifts.reduce((sum, s) => sum + s.value, 0),
        largest: [...shifts]
          .sort((x, y) => y.value - x.value)
          .slice(0, 5)
          .map((s) => ({ at: s.start, value: s.value, sources: s.sources })),
      };
    },
    [from, to === Infinity ? Number.MAX_VALUE : to] as const,
  );
}

/** Long tasks and load as the page saw them: times in ms since navigation. */
export interface TaskMetrics {
  loadMs: number;
  lcpMs: number | undefined;
  count: number;
  totalMs: number;
  longestMs: number;
  duringLoad: number;
  /** Tasks over 200 ms that started after the load event. */
  over200AfterLoad: { start: number; duration: number }[];
}

/** Reads the load time, LCP and long tasks so far. */
export function taskMetrics(page: Page): Promise<TaskMetrics> {
  return page.evaluate(() => {
    const m = window.__pageMetrics!;
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
    const loadMs = nav.loadEventEnd;
    const tasks = m.longTasks;
    return {
      loadMs,
      lcpMs: m.lcp.at(-1)?.start,
      count: tasks.length,
      totalMs: tasks.reduce((sum, t) => sum + t.duration, 0),
      longestMs: Math.max(0, ...tasks.map((t) => t.duration)),
      duringLoad: tasks.filter((t) => t.start < loadMs).length,
      over200AfterLoad: tasks.filter((t) => t.start >= loadMs && t.duration > 200),
    };
  });
}

/** The ids of the scenes mounted now. */
export const mountedIds = (page: Page): Promise<string[]> =>
  page.evaluate(() =>
    Object.entries(window.__sceneStats!.scenes)
      .filter(([, s]) => s.state === 'mounted')
      .map(([id]) => id),
  );

/**
 * Scrolls the whole page down in steps of half a screen, as a reader scrolling steadily: after each
 * step, two animation frames and until no scene is loading (the scenes it came near have mounted);
 * returns the most scenes mounted at once.
 */
export async function scrollThrough(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    const states = () => Object.values(window.__sceneStats!.scenes).map((s) => s.state);
    let most = 0;
    for (let y = 0; ; y += Math.round(window.innerHeight / 2)) {
      window.scrollTo(0, y);
      await frame();
      do await frame();
      while (states().includes('loading'));
      most = Math.max(most, states().filter((s) => s === 'mounted').length);
      if (y >= document.documentElement.scrollHeight - window.innerHeight) return most;
    }
  });
}

/** The page's size now: elements in its DOM and its height in CSS px. */
export const pageSize = (page: Page): Promise<{ elements: number; height: number }> =>
  page.evaluate(() => ({
    elements: document.getElementsByTagName('*').length,
    height: document.documentElement.scrollHeight,
  }));

/** The JS heap in use (Chromium's performance.memory), in MB; undefined where it is not reported. */
export const jsHeapMb = (page: Page): Promise<number | undefined> =>
  page.evaluate(() => {
    const memory = (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory;
    return memory ? memory.usedJSHeapSize / 1e6 : undefined;
  });

/** Median and 95th percentile of a sample. */
export interface Spread {
  median: number;
  p95: number;
}

const spread = (values: number[]): Spread => {
  const sorted = [...values].sort((a, b) => a - b);
  const pick = (q: number) =>
    sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? 0;
  return { median: pick(0.5), p95: pick(0.95) };
};

/**
 * Over the next `ms` of a page opened with ?debug whose loop is drawing every frame, from
 * window.__sceneStats.frameTimes: each frame's JavaScript (the scenes' updates and render calls),
 * the copy of the drawn picture into its canvas (which waits for the GPU to finish it: the WebGL
 * raster, in software WebGL) and the raster, i.e. the rest of the frame until the next began (the
 * copy, style, layout, paint and compositing).
 */
export async function frameSplit(
  page: Page,
  ms: number,
): Promise<{ frames: number; js: Spread; copy: Spread; raster: Spread; whole: Spread }> {
  const frames = await page.evaluate(async (wait) => {
    const stats = window.__sceneStats!;
    const from = stats.frameTimes!.length ? stats.frameTimes!.at(-1)!.at : 0;
    // Animation frames until `wait` ms of them have passed (the page's frames, not a fixed sleep).
    await new Promise<void>((resolve) => {
      const step = (t: number) => (t - from < wait ? requestAnimationFrame(step) : resolve());
      requestAnimationFrame(step);
    });
    return stats.frameTimes!.filter((f) => f.at > from);
  }, ms);
  const split = frames.slice(1).map((f, i) => {
    const { at, js, copy } = frames[i]!;
    return { js: js - copy, copy, whole: f.at - at };
  });
  return {
    frames: split.length,
    js: spread(split.map((f) => f.js)),
    copy: spread(split.map((f) => f.copy)),
    raster: spread(split.map((f) => f.whole - f.js)),
    whole: spread(split.map((f) => f.whole)),
  };
}
