// The contract between the scene host and a scene file. A scene file exports `mount(view)`;
// the host calls it once the frame comes near the viewport, and calls `dispose()` at the end.
//
// Lifecycle, in order:
//   mount(view)   build objects and controls; return { scene, camera, update?, resize?, dispose }
//   resize(w, h)  the viewport's CSS size changed (a PerspectiveCamera's aspect is already set)
//   update()      before each draw: copy the state into the drawn objects (never changes state)
//   dispose()     free what the host cannot see (the host then frees the whole `scene` graph and
//                 every listener, subscription and animation registered through `view`). The host
//                 disposes a scene that is far from the viewport and mounts it again when it comes
//                 back; what it kept with view.keep() is as the reader left it.
//
// A whole scene file, registered in src/scenes/index.ts as `'spin': () => import('./spin/mount')`:
//   export const kind = 'webgl';
//   export function mount(view: SceneView): MountedScene {
//     const state = view.keep({ angle: 0 });                // a store that outlives a remount
//     const scene = new Scene();
//     const box = new Mesh(new BoxGeometry(), new MeshLambertMaterial());
//     scene.add(box, new HemisphereLight(0xffffff, 0x444444, 3));
//     const camera = new PerspectiveCamera(40, 1, 0.1, 50);
//     camera.position.z = 4;
//     const angle = slider(view, view.controls, { beside: 'degrees', // src/widgets/slider.ts
//       label: 'Angle', min: -180, max: 180, onInput: (d) => state.set({ angle: degToRad(d) }) });
//     onArrowKeys(view, ({ dx }) => state.set((s) => ({ angle: s.angle + dx * 0.1 })));
//     view.watch(state, (s) => angle.show(radToDeg(s.angle)));      // shows it now, then on change
//     const update = () => setOrientation(box, fromAxisRotationAngle(Y_AXIS, state.get().angle));
//     return { scene, camera, update, dispose() {} };                // the host frees the graph
//   }
//
// The host draws a scene only when it is near the viewport and something changed: view.invalidate(),
// a store registered with view.watch() changed, the viewport resized, or view.animate() is playing.
import type { Camera, Scene } from 'three';
import type { Store } from '../state/store';

/**
 * 'webgl' scenes are drawn by the one shared WebGLRenderer into a 4:3 picture with touch-action: none.
 * 'dom' scenes draw themselves (SVG, 2D canvas, forms) in `update()`; their viewport sizes to its
 * content and scrolls normally on touch, so a dom scene sets `touch-action: none` on what it drags.
 */
export type SceneKind = 'webgl' | 'dom';

/** One animation step: advance by dtSeconds; return false when the animation is over. */
export type AnimationTick = (dtSeconds: number) => boolean;

/** What the host gives a scene: its elements, and the only ways it asks for frames and listens. */
export interface SceneView {
  /** The scene id, as in data-scene (e.g. 'gimbal-lock'). */
  readonly id: string;
  /** The page's figure for this scene. */
  readonly frame: HTMLElement;
  /** The picture: focusable, takes drags and arrow keys; a webgl scene's pixels appear in it. */
  readonly viewport: HTMLElement;
  /** Where the scene puts its sliders, inputs and readouts (beside or under the picture). */
  readonly controls: HTMLElement;
  /** True when the reader asked for reduced motion: animations should jump or be very short. */
  readonly reducedMotion: boolean;
  /** Asks for one draw on the next frame (dropped while the scene is far from the viewport). */
  invalidate(): void;
  /** Plays `tick` once per drawn frame until it returns false or the returned cancel is called. */
  animate(tick: AnimationTick): () => void;
  /** Adds an event listener that the host removes on dispose. */
  listen<E extends Event = Event>(
    target: EventTarget,
    type: string,
    handler: (event: E) => void,
    options?: AddEventListenerOptions,
  ): void;
  /**
   * Subscribes to a store: calls `listener` (if any) with the current state at once, then after
   * each batch of changes, and invalidates on each change; also again when the page-wide quaternion
   * order changes (src/state/quaternion-order.ts), so readouts written by formatQuat follow it.
   */
  watch<T extends object>(store: Store<T>, listener?: (state: Readonly<T>) => void): void;
  /**
   * The scene's state: a store made from `initial` the first time the scene asks, and the SAME store
   * when the scene mounts again after the host freed it far from the viewport (the n-th call of a
   * mount gets the n-th store), so the reader finds it as they left it.
   */
  keep<T extends object>(initial: T): Store<T>;
  /** Runs `cleanup` on dispose, after the scene's own dispose. */
  onDispose(cleanup: () => void): void;
}

/** What a mounted scene gives back to the host. */
export interface MountedScene {
  /** For a webgl scene: the graph the host draws; the host disposes it after `dispose()`. */
  readonly scene?: Scene;
  /** For a webgl scene: the camera the host draws with. */
  readonly camera?: Camera;
  /** Copies the state into the drawn objects; called right before each draw. */
  update?(): void;
  /** The viewport's CSS size changed (called once after mount too). */
  resize?(width: number, height: number): void;
  /** Frees what is not in `scene` and not registered through the view. */
  dispose(): void;
}

/** How a scene's picture and controls are laid out (see SceneModule.layout). */
export type SceneLayout = 'beside' | 'below';

/** Heights (CSS px) a frame holds for its scene before the scene mounts, at one reference screen. */
export interface FrameReserve {
  /** The controls' box: all the controls and readouts the scene shows with its folds closed. */
  readonly controls: number;
  /** A 'dom' scene's picture, which sizes to its content (a webgl picture's size follows from its width). */
  readonly picture?: number;
}

/**
 * How a scene's frame is laid out, declared in the scene's folder (`frame.ts`) so that the page can
 * lay the frame out before the scene's code loads, and the page does not move when it mounts.
 * The reserves are measured at the two reference screens, 1280 × 800 ('wide': the frame is as wide
 * as it gets there) and 390 × 844 ('narrow': a phone, controls under the picture); the browser
 * suite (frames-hold-still) fails when a scene's mounted size drifts from them.
 */
export interface SceneFrameSpec {
  readonly kind: SceneKind;
  readonly layout: SceneLayout;
  readonly reserve: { readonly wide: FrameReserve; readonly narrow: FrameReserve };
}

/** A scene file: `export const kind = 'webgl'; export function mount(view) { … }`. */
export interface SceneModule {
  /** Defaults to 'webgl'. */
  readonly kind?: SceneKind;
  /**
   * Where the controls go: 'beside' the picture when the frame is wide enough (the default; the
   * picture then stays in view while the controls scroll), or always 'below' a full-width picture.
   */
  readonly layout?: SceneLayout;
  /** Builds the scene into the view. */
  mount(view: SceneView): MountedScene;
}

/**
 * Dispatched on a scene's frame by presenter mode when a slide first shows it, and on Reset scene:
 * the host sets every store of the scene to its first state, patched by the frame's
 * `data-scene-start` (JSON, one object or null per store, in view.keep order; absent: no patch). A
 * store not made yet starts from it when it is made.
 */
export const SCENE_START_EVENT = 'quaternions:scene-start';

/** The lazy catalog: scene id → the import of its file. */
export type SceneCatalog = Readonly<Record<string, () => Promise<SceneModule>>>;
