// The scene host's entry: finds the page's scene frames, loads each scene when its frame first comes
// near the viewport, and runs them all on one frame loop and (for webgl scenes) one WebGLRenderer.
// This file does not import three.js: the renderer and each scene are loaded only when needed.
import { disposeObjectTree } from './dispose';
import { FrameScheduler } from './frame-scheduler';
import type { GlFault, GlHost } from './gl-host';
import { holdForPrint, releaseAfterPrint } from './print-scenes';
import { CONTEXT_LOST_MESSAGE, NO_WEBGL_MESSAGE, sceneFailedMessage } from './messages';
import { SceneSlot, type SlotHost } from './scene-slot';
import type { MountedScene, SceneCatalog, SceneModule } from './scene-types';
import { createStats, type GpuCounts, type SceneState } from './stats';

/** The renderer's module (loaded on first need). */
type GlHostCode = typeof import('./gl-host');

/** How far outside the viewport a scene counts as near (loaded, updated, drawn). */
const NEAR_MARGIN = '50% 0px';
/** Beyond this (two screens above or below), a mounted scene is released: freed, its state kept. */
const FAR_MARGIN = '200% 0px';

/** Mounts every `figure.scene-frame[data-scene]` under root from `catalog` (main.ts passes src/scenes/index.ts); dispose() tears all of it down. */
export function mountScenes(root: ParentNode, catalog: SceneCatalog): { dispose(): void } {
  const params = new URLSearchParams(window.location.search);
  const scheduler = new FrameScheduler(
    (cb) => window.requestAnimationFrame(cb),
    (h) => window.cancelAnimationFrame(h),
  );
  const { stats, record } = createStats(
    params.has('debug'),
    Object.keys(catalog),
    () => scheduler.pending,
  );
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  const slots: SceneSlot[] = [];
  let disposed = false;

  const slotHost: SlotHost = {
    reducedMotion,
    request: () => scheduler.request(),
    drew: (slot) => {
      stats.ticks = scheduler.ticks;
      record(slot.id, slot.frame, { frames: slot.frames });
    },
  };

  // The shared renderer: its code loads on first need, and the renderer is created once that code
  // is here, synchronously (printing mounts every scene in one task; see holdForPrint below).
  let glCode: Promise<GlHostCode> | undefined;
  let glLoaded: GlHostCode | undefined;
  let glHost: GlHost | GlFault | undefined;
  const loadGlCode = (): Promise<GlHostCode> =>
    (glCode ??= import('./gl-host').then((code) => (glLoaded = code)));

  /** The shared renderer, created now if it is not yet; its faults reach every webgl scene. */
  function glNow(code: GlHostCode): GlHost | GlFault {
    if (glHost !== undefined) return glHost;
    const host = (glHost = code.createGlHost());
    if (typeof host === 'string') {
      stats.webgl = 'unavailable';
      return host;
    }
    stats.contexts++;
    stats.webgl = 'ok';
    stats.gpu = () => host.memory();
    host.onFault((fault) => {
      stats.webgl = fault ?? 'ok';
      for (const slot of slots) {
        if (slot.isMounted && slot.usesWebGL)
          slot.setFault(fault ? CONTEXT_LOST_MESSAGE : undefined);
      }
      scheduler.request();
    });
    return host;
  }

  // Each scene's code, by id: loaded when its frame comes near, or earlier while the page is idle.
  const modules = new Map<string, Promise<SceneModule>>();
  const loaded = new Map<string, SceneModule>();
  function loadModule(id: string): Promise<SceneModule> {
    const load = catalog[id];
    if (!load) return Promise.reject(new Error(`no scene ${id}`));
    let module = modules.get(id);
    if (!module) {
      module = load().then((m) => (loaded.set(id, m), m));
      module.catch(() => modules.delete(id)); // a failed load is tried again next time
      modules.set(id, module);
    }
    return module;
  }

  const disposeGraph = (m: MountedScene) => {
    if (m.scene) disposeObjectTree(m.scene);
  };

  /** Mounts `module` into `slot` with the renderer `host` (undefined for a dom scene). */
  function mountWith(slot: SceneSlot, module: SceneModule, host: GlHost | GlFault | undefined) {
    const setState = (state: SceneState) => record(slot.id, slot.frame, { state });
    if (typeof host === 'string') {
      slot.setFault(NO_WEBGL_MESSAGE);
      return setState('no-webgl');
    }
    slot.mount(module, host);
    if (host?.lost) slot.setFault(CONTEXT_LOST_MESSAGE);
    setState('mounted');
  }

  const isWebGL = (module: SceneModule): boolean => (module.kind ?? 'webgl') === 'webgl';

  async function start(slot: SceneSlot): Promise<void> {
    const setState = (state: SceneState) => record(slot.id, slot.frame, { state });
    if (!catalog[slot.id]) return setState('unknown-scene'); // not written yet: the page's placeholder stays
    setState('loading');
    try {
      const module = await loadModule(slot.id);
      const host = isWebGL(module) ? glNow(await loadGlCode()) : undefined;
      if (disposed || slot.isMounted) return;
      mountWith(slot, module, host);
    } catch (error) {
      console.error(`scene ${slot.id}:`, error);
      slot.setFault(sceneFailedMessage(error instanceof Error ? error.message : String(error)));
      setState('failed');
    }
  }

  const started = new WeakSet<SceneSlot>();
  const bySlotFrame = new Map<Element, SceneSlot>();
  const visibility = new IntersectionObserver(
    (entries) => {
      for (const entry of entries) {
        const slot = bySlotFrame.get(entry.target);
        if (!slot) continue;
        slot.near = entry.isIntersecting;
        record(slot.id, slot.frame, { near: slot.near });
        if (slot.near && !started.has(slot)) {
          started.add(slot);
          void start(slot);
        }
      }
      scheduler.request();
    },
    { rootMargin: NEAR_MARGIN },
  );
  // Far scenes are released (freed, their stores kept) and mount again when they come near; not
  // while the page prints, which shows every scene (they are released again once scrolled far).
  let printing = false;
  /** True when `frame` is beyond FAR_MARGIN now (an observer's entry may be older than the mount). */
  const farNow = (frame: Element): boolean => {
    const box = frame.getBoundingClientRect();
    const screen = window.innerHeight;
    return box.bottom <= -2 * screen || box.top >= 3 * screen;
  };
  const reach = new IntersectionObserver(
    (entries) => {
      for (const entry of entries) {
        const slot = bySlotFrame.get(entry.target);
        if (!slot || entry.isIntersecting || printing || !slot.isMounted) continue;
        if (!farNow(slot.frame)) continue;
        slot.release(disposeGraph);
        started.delete(slot);
        record(slot.id, slot.frame, { state: 'released' });
      }
    },
    { rootMargin: FAR_MARGIN },
  );
  const resizes = new ResizeObserver((entries) => {
    for (const entry of entries) bySlotFrame.get(entry.target)?.measure();
  });

  for (const frame of root.querySelectorAll<HTMLElement>('figure.scene-frame[data-scene]')) {
    const id = frame.dataset.scene ?? '';
    const slot = new SceneSlot(id, frame, slotHost);
    slots.push(slot);
    scheduler.add(slot);
    bySlotFrame.set(frame, slot);
    bySlotFrame.set(slot.viewport, slot);
    record(id, frame, { frames: 0, state: 'waiting', near: false });
    visibility.observe(frame);
    reach.observe(frame);
    resizes.observe(slot.viewport);
  }

  /**
   * Printing cannot wait for code to load: while the page is idle, every scene's code (and the
   * renderer's, if a scene needs it) loads, so that beforeprint can mount and draw them all at once.
   */
  const ids = [...new Set(slots.map((slot) => slot.id))].filter((id) => catalog[id]);
  whenIdle(() => {
    Promise.all(ids.map(loadModule))
      .then((all) => (all.some(isWebGL) ? loadGlCode() : undefined))
      .then(() => (stats.printReady = true))
      .catch((error: unknown) => console.warn('Scenes could not load ahead of printing:', error));
  });

  /** Mounts, in this task, every scene whose code is here (the paper shows each one's picture). */
  const onBeforePrint = () => {
    printing = true;
    for (const slot of slots) {
      const module = loaded.get(slot.id);
      if (slot.isMounted || slot.fault !== undefined || !module) continue;
      if (isWebGL(module) && !glLoaded) continue;
      started.add(slot);
      mountWith(slot, module, isWebGL(module) && glLoaded ? glNow(glLoaded) : undefined);
    }
    holdForPrint(slots);
  };
  const onAfterPrint = () => {
    printing = false;
    releaseAfterPrint(slots);
    scheduler.request();
  };
  window.addEventListener('beforeprint', onBeforePrint);
  window.addEventListener('afterprint', onAfterPrint);

  if (params.has('debug')) {
    stats.cycle = (id, n) =>
      cycle(id, n, loadModule, async () => glNow(await loadGlCode()), disposeGraph);
    const frameTimes: { at: number; js: number; copy: number }[] = (stats.frameTimes = []);
    const copied = () => (glHost && typeof glHost !== 'string' ? glHost.copyMs : 0);
    let copiedBefore = 0;
    scheduler.onTick = (at, js) => {
      const copy = copied() - copiedBefore;
      copiedBefore += copy;
      if (frameTimes.push({ at, js, copy }) > 1000) frameTimes.shift();
    };
  }

  return {
    dispose() {
      disposed = true;
      window.removeEventListener('beforeprint', onBeforePrint);
      window.removeEventListener('afterprint', onAfterPrint);
      visibility.disconnect();
      reach.disconnect();
      resizes.disconnect();
      scheduler.stop();
      for (const slot of slots) {
        scheduler.remove(slot);
        slot.dispose(disposeGraph);
      }
      if (glHost && typeof glHost !== 'string') glHost.dispose();
    },
  };
}

/** Mounts, draws and disposes scene `id` n times in a scratch frame; GPU counts before and after. */
async function cycle(
  id: string,
  n: number,
  loadModule: (id: string) => Promise<SceneModule>,
  getGl: () => Promise<GlHost | GlFault>,
  disposeGraph: (m: MountedScene) => void,
): Promise<{ before: GpuCounts; during: GpuCounts; after: GpuCounts }> {
  const module = await loadModule(id);
  const host = await getGl();
  if (typeof host === 'string') throw new Error(`no WebGL: ${host}`);
  const before = host.memory();
  const quiet: SlotHost = { reducedMotion: true, request: () => {}, drew: () => {} };
  /** Mounts and draws a copy in a scratch frame; returns what disposes it and removes the frame. */
  const mountCopy = (): (() => void) => {
    const frame = document.createElement('figure');
    frame.className = 'scene-frame scene-scratch';
    document.body.append(frame);
    const slot = new SceneSlot(id, frame, quiet);
    slot.near = true;
    slot.mount(module, (module.kind ?? 'webgl') === 'webgl' ? host : undefined);
    slot.drawFrame(0);
    return () => {
      slot.dispose(disposeGraph);
      frame.remove();
    };
  };
  // A first copy stays mounted through the loop, so the shader programs the copies share stay
  // compiled (compiling them again each time was most of the cycle's cost in software WebGL).
  // A copy that leaks still shows: its geometries and textures are its own, and a material it
  // leaks keeps its program alive after the first copy is gone too.
  const disposeFirst = mountCopy();
  const during = host.memory();
  for (let i = 0; i < n; i++) mountCopy()();
  disposeFirst();
  return { before, during, after: host.memory() };
}

/** Runs `task` when the page is idle (or after a few seconds where the browser cannot say). */
function whenIdle(task: () => void): void {
  if ('requestIdleCallback' in window) window.requestIdleCallback(task, { timeout: 10_000 });
  else setTimeout(task, 3000);
}
