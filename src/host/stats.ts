// Frames drawn per scene, counted for tests (window.__sceneStats, data-frames) and shown with ?debug.

/** Where a frame's scene is in its life. */
export type SceneState =
  | 'waiting'
  | 'loading'
  | 'mounted'
  /** Freed far from the viewport, its stores kept; it mounts again when it comes near. */
  | 'released'
  | 'no-webgl'
  | 'failed'
  | 'unknown-scene';

/** One scene's counts. */
export interface SceneCounts {
  frames: number;
  state: SceneState;
  near: boolean;
}

/** What tests read from window.__sceneStats. */
export interface SceneStats {
  /** WebGL contexts the host created (never more than 1). */
  contexts: number;
  /** 'pending' until a webgl scene needs the renderer. */
  webgl: 'pending' | 'ok' | 'unavailable' | 'lost';
  /** Frame callbacks run by the host's loop (0 while idle). */
  ticks: number;
  /** True while the host's loop has a frame pending; false once every scene is idle. */
  readonly pending: boolean;
  /** By frame: the scene id for its first frame, `<id>--<section>` for a repeated one. */
  scenes: Record<string, SceneCounts>;
  /** True once every scene's code has loaded while the page was idle: printing can then draw them all. */
  printReady: boolean;
  /** The ids the catalog can load. */
  catalog: string[];
  /** The shared renderer's live GPU objects (zeros before it exists). */
  gpu(): GpuCounts;
  /**
   * Only with ?debug: the host loop's last 1,000 frames, each its rAF time, the JS its draws took,
   * and how much of that was the copy into the scenes' canvases (which waits for the GPU), in ms.
   */
  frameTimes?: { at: number; js: number; copy: number }[];
  /** Only with ?debug: mounts, draws and disposes scene `id` n times; GPU counts before, while the first is mounted, after. */
  cycle?: (
    id: string,
    n: number,
  ) => Promise<{ before: GpuCounts; during: GpuCounts; after: GpuCounts }>;
}

/** The renderer's live GPU object counts. */
export interface GpuCounts {
  geometries: number;
  textures: number;
  programs: number;
}

declare global {
  interface Window {
    __sceneStats?: SceneStats;
  }
}

/**
 * Creates (or replaces) window.__sceneStats and keeps the frames' data attributes and overlays;
 * `pending` tells whether the host's loop has a frame pending.
 */
export function createStats(
  debug: boolean,
  catalog: string[],
  pending: () => boolean,
): {
  stats: SceneStats;
  record(id: string, frame: HTMLElement, counts: Partial<SceneCounts>): void;
} {
  const stats: SceneStats = {
    contexts: 0,
    webgl: 'pending',
    ticks: 0,
    get pending() {
      return pending();
    },
    scenes: {},
    printReady: false,
    catalog,
    gpu: () => ({ geometries: 0, textures: 0, programs: 0 }),
  };
  window.__sceneStats = stats;
  return {
    stats,
    record(id, frame, counts) {
      // Keyed by frame: a scene's second frame (`scene-action--<section>`) counts as 'action--<section>'.
      const key = frame.id.startsWith('scene-') ? frame.id.slice('scene-'.length) : id;
      const entry = (stats.scenes[key] ??= { frames: 0, state: 'waiting', near: false });
      Object.assign(entry, counts);
      frame.dataset.frames = String(entry.frames);
      frame.dataset.sceneState = entry.state;
      if (!debug) return;
      let overlay = frame.querySelector<HTMLElement>(':scope > .scene-debug');
      if (!overlay) {
        overlay = frame.ownerDocument.createElement('output');
        overlay.className = 'scene-debug';
        frame.prepend(overlay);
      }
      overlay.textContent = `${id}: ${entry.frames} frames · ${entry.state}${entry.near ? ' · near' : ''} · contexts ${stats.contexts}`;
    },
  };
}
