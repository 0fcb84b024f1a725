// One scene in its frame: builds the picture and controls elements, implements the SceneView the
// scene sees, and gives the frame scheduler its wants (near the viewport, and dirty or animating).
import {
  SCENE_START_EVENT,
  type AnimationTick,
  type MountedScene,
  type SceneKind,
  type SceneModule,
  type SceneView,
} from './scene-types';
import type { FrameClient } from './frame-scheduler';
import type { GlHost } from './gl-host';
import { createStore, type Store } from '../state/store';
import { quatOrder } from '../state/quaternion-order';
import { addSaveButton, type PictureSource } from './picture/save-picture';

/** What a slot needs from the page-wide host. */
export interface SlotHost {
  /** Asks the frame loop to run if anyone wants a frame. */
  request(): void;
  /** Called after each draw of this slot (the frame counter). */
  drew(slot: SceneSlot): void;
  readonly reducedMotion: boolean;
}

/** Device-pixel ratio used for the picture, capped so a 4K phone does not draw 16× the pixels. */
const pixelRatio = (): number => Math.min(2, window.devicePixelRatio || 1);

/** A frame's runtime: lifecycle state, the view given to its scene, and the frame counts. */
export class SceneSlot implements FrameClient, PictureSource {
  readonly viewport: HTMLElement;
  readonly controls: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly message: HTMLElement;
  private readonly body: HTMLElement;
  private mounted: MountedScene | undefined;
  private kind: SceneKind = 'webgl';
  private gl: GlHost | undefined;
  private cleanups: (() => void)[] = [];
  private readonly animations = new Set<AnimationTick>();
  private dirty = false;
  private width = 0;
  private height = 0;
  /** Near the viewport (IntersectionObserver); far scenes are neither updated nor drawn. */
  near = false;
  /** Frames drawn since mount. */
  frames = 0;
  /** Set while the picture cannot be drawn (no WebGL, context lost); the message is showing. */
  fault: string | undefined;
  /** The scene's stores (view.keep), in the order it asked for them: they outlive a release. */
  private readonly kept: Store<object>[] = [];
  /** The state each store was first made with (before any slide's start). */
  private readonly firsts: object[] = [];

  constructor(
    readonly id: string,
    readonly frame: HTMLElement,
    private readonly host: SlotHost,
  ) {
    const doc = frame.ownerDocument;
    // The page writes the frame's boxes (render-page.ts), laid out before the scene loads; a frame
    // made by script (a scratch frame) gets them here.
    const made = (tag: string, className: string, parent: Element): HTMLElement => {
      const found = parent.querySelector<HTMLElement>(`:scope > .${className}`);
      if (found) return found;
      const el = doc.createElement(tag);
      el.className = className;
      parent.append(el);
      return el;
    };
    const body = (this.body = made('div', 'scene-body', frame));
    this.viewport = made('div', 'scene-viewport', body);
    this.controls = made('div', 'scene-controls', body);
    this.canvas = doc.createElement('canvas');
    this.canvas.className = 'scene-canvas';
    this.canvas.setAttribute('aria-hidden', 'true');
    this.message = doc.createElement('p');
    this.message.className = 'scene-message';
    this.message.setAttribute('role', 'status');
    this.message.hidden = true;
    this.viewport.append(this.canvas, this.message);
    frame.addEventListener(SCENE_START_EVENT, () => this.startAsAsked());
  }

  /** The frame's `data-scene-start`: a patch (or null) per store; [] when absent or unreadable. */
  private startPatches(): readonly (object | null)[] {
    try {
      const parsed: unknown = JSON.parse(this.frame.dataset.sceneStart ?? '[]');
      return Array.isArray(parsed) ? (parsed as (object | null)[]) : [];
    } catch {
      return [];
    }
  }

  /** Sets every made store to its first state, patched by the frame's start (SCENE_START_EVENT). */
  private startAsAsked(): void {
    const patches = this.startPatches();
    this.kept.forEach((store, i) => store.set({ ...this.firsts[i], ...(patches[i] ?? {}) }));
  }

  /** True once a scene is mounted into the slot. */
  get isMounted(): boolean {
    return this.mounted !== undefined;
  }

  /** Mounts the scene module: `gl` is the shared host for a webgl scene (undefined for a dom one). */
  mount(module: SceneModule, gl: GlHost | undefined): void {
    this.kind = module.kind ?? 'webgl';
    this.gl = this.kind === 'webgl' ? gl : undefined;
    this.hidePlaceholder();
    this.frame.classList.add('scene-mounted');
    this.frame.dataset.sceneKind = this.kind;
    this.frame.dataset.sceneLayout = module.layout ?? 'beside';
    this.viewport.tabIndex = 0; // the picture takes focus, so its arrow keys work
    if (this.kind !== 'webgl') this.canvas.remove();
    this.mounted = module.mount(this.createView());
    this.cleanups.push(addSaveButton(this));
    // Forget any size read before the mount, so the new scene always gets its first resize().
    this.width = 0;
    this.height = 0;
    this.measure();
    this.invalidate();
    this.frame.style.removeProperty('min-height'); // held while released, if it was
  }

  /** Hides the frame's description of the scene (shown before it mounts): the scene or its message takes its place. */
  private hidePlaceholder(): void {
    for (const el of this.placeholders()) el.setAttribute('hidden', '');
  }

  /** What the page wrote in the picture's box: the poster (posters.ts) and the sentence. */
  private placeholders(): Element[] {
    return [
      ...this.viewport.querySelectorAll(':scope > .scene-poster, :scope > .scene-placeholder'),
    ];
  }

  /** Shows `text` in the frame instead of the picture (undefined hides it and redraws). */
  setFault(text: string | undefined): void {
    this.fault = text;
    this.hidePlaceholder();
    this.message.textContent = text ?? '';
    this.message.hidden = text === undefined;
    this.frame.classList.toggle('scene-fault', text !== undefined);
    this.canvas.hidden = text !== undefined;
    if (text === undefined) this.invalidate();
  }

  /** What Save picture and print show: a webgl scene's viewport; a dom scene's viewport and controls. */
  get picture(): HTMLElement {
    return this.kind === 'webgl' ? this.viewport : this.body;
  }

  /** True for a webgl scene (it depends on the shared context). */
  get usesWebGL(): boolean {
    return this.kind === 'webgl';
  }

  /** Reads the viewport's size; a change resizes the canvas and the camera, and asks for a draw. */
  measure(): void {
    const width = Math.round(this.viewport.clientWidth);
    const height = Math.round(this.viewport.clientHeight);
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    this.setResolution();
    if (this.mounted?.camera && this.gl) this.gl.fitCamera(this.mounted.camera, width, height);
    this.mounted?.resize?.(width, height);
    this.invalidate();
  }

  /** Sizes the canvas at `ratio` device pixels per CSS pixel (clearing it) and asks for a draw. */
  setResolution(ratio = pixelRatio()): void {
    this.canvas.width = Math.max(1, Math.round(this.width * ratio));
    this.canvas.height = Math.max(1, Math.round(this.height * ratio));
    this.invalidate();
  }

  /** Marks the scene for a draw on the next frame. */
  invalidate(): void {
    this.dirty = true;
    this.host.request();
  }

  wantsFrame(): boolean {
    if (!this.mounted || !this.near || this.fault !== undefined) return false;
    return this.dirty || this.animations.size > 0;
  }

  drawFrame(dtSeconds: number): void {
    const mounted = this.mounted;
    if (!mounted) return;
    for (const tick of [...this.animations]) {
      if (!tick(dtSeconds)) this.animations.delete(tick);
    }
    this.dirty = false;
    mounted.update?.();
    if (this.gl && mounted.scene && mounted.camera)
      this.gl.draw(mounted.scene, mounted.camera, this.canvas);
    this.frames++;
    this.host.drew(this);
  }

  /** The picture drawn again at `scale`× its size on the page, into a new canvas (webgl scenes that can draw). */
  renderAt(scale: number): { canvas: HTMLCanvasElement; picture: HTMLCanvasElement } | undefined {
    const mounted = this.mounted;
    if (!this.gl || !mounted?.scene || !mounted.camera || this.fault !== undefined)
      return undefined;
    const picture = this.frame.ownerDocument.createElement('canvas');
    picture.width = Math.max(1, Math.round(this.width * scale));
    picture.height = Math.max(1, Math.round(this.height * scale));
    mounted.update?.();
    this.gl.draw(mounted.scene, mounted.camera, picture);
    return { canvas: this.canvas, picture };
  }

  /** Disposes the scene, everything registered through its view, and (for webgl) its whole graph. */
  private unmount(disposeGraph: (m: MountedScene) => void): void {
    const mounted = this.mounted;
    this.mounted = undefined;
    this.animations.clear();
    if (mounted) {
      mounted.dispose();
      disposeGraph(mounted);
    }
    const cleanups = this.cleanups;
    this.cleanups = [];
    for (const cleanup of cleanups.reverse()) cleanup();
  }

  /**
   * Frees a scene far from the viewport (its graph, listeners, controls) but keeps its stores, its
   * last picture on the canvas and its frame's height, so that it mounts again as it was, and the
   * page does not move under the reader meanwhile.
   */
  release(disposeGraph: (m: MountedScene) => void): void {
    if (!this.mounted) return;
    this.frame.style.minHeight = `${this.frame.offsetHeight}px`;
    this.unmount(disposeGraph);
    const kept = [this.canvas, this.message, ...this.placeholders()];
    for (const child of [...this.viewport.children]) if (!kept.includes(child)) child.remove();
    this.controls.replaceChildren();
  }

  /** Disposes the scene for good: the frame goes back to how the page wrote it. */
  dispose(disposeGraph: (m: MountedScene) => void): void {
    this.unmount(disposeGraph);
    const placeholders = this.placeholders();
    for (const child of [...this.viewport.children])
      if (!placeholders.includes(child)) child.remove();
    this.controls.replaceChildren();
    this.viewport.removeAttribute('tabindex');
    for (const el of placeholders) el.removeAttribute('hidden');
    this.frame.classList.remove('scene-mounted', 'scene-fault');
  }

  /** The view the scene sees: its only way to ask for frames and to listen. */
  private createView(): SceneView {
    let asked = 0;
    return {
      id: this.id,
      frame: this.frame,
      viewport: this.viewport,
      controls: this.controls,
      reducedMotion: this.host.reducedMotion,
      invalidate: () => this.invalidate(),
      animate: (tick) => {
        this.animations.add(tick);
        this.host.request();
        return () => {
          this.animations.delete(tick);
        };
      },
      listen: (target, type, handler, options) => {
        const h = handler as EventListener;
        target.addEventListener(type, h, options);
        this.cleanups.push(() => target.removeEventListener(type, h, options));
      },
      watch: <T extends object>(store: Store<T>, listener?: (state: Readonly<T>) => void) => {
        const off = store.subscribe((state) => {
          listener?.(state);
          this.invalidate();
        });
        // The page-wide quaternion order (the one formatter reads it) re-shows every readout.
        const offOrder = quatOrder.subscribe(() => {
          listener?.(store.get());
          this.invalidate();
        });
        this.cleanups.push(off, offOrder);
        listener?.(store.get()); // the controls show the state from the start, not from its first change
      },
      keep: <T extends object>(initial: T): Store<T> => {
        const i = asked++;
        if (!this.kept[i]) {
          this.firsts[i] = initial;
          this.kept[i] = createStore({ ...initial, ...(this.startPatches()[i] ?? {}) });
        }
        return this.kept[i] as Store<T>;
      },
      onDispose: (cleanup) => {
        this.cleanups.push(cleanup);
      },
    };
  }
}
