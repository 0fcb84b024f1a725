// Pointer and keyboard input for a scene's picture. Pointer events cover mouse, touch and pen; the
// pointer is captured so a drag that leaves the picture keeps going; pointercancel ends it cleanly.
// The viewport has `touch-action: none` (scenes.css), so a drag there never scrolls the page.
import type { SceneView } from '../host/scene-types';

/** A point in the picture's CSS pixels, from its top-left corner, with the picture's size. */
export interface DragPoint {
  x: number;
  y: number;
  width: number;
  height: number;
  shiftKey: boolean;
}

/** Callbacks of a drag: move gets the step since the last move (dx, dy) and the current point. */
export interface DragHandlers {
  start?(p: DragPoint): void;
  move(dx: number, dy: number, p: DragPoint): void;
  /** After the last move (a release away from it arrives as one more move); `cancelled` is true for pointercancel. */
  end?(p: DragPoint | undefined, cancelled: boolean): void;
}

/** Makes `target` (default: the viewport) draggable with one pointer at a time. */
export function onDrag(
  view: SceneView,
  handlers: DragHandlers,
  target: HTMLElement = view.viewport,
): void {
  let active: number | undefined;
  let lastX = 0;
  let lastY = 0;
  const point = (e: PointerEvent): DragPoint => {
    const r = target.getBoundingClientRect();
    return {
      x: e.clientX - r.left,
      y: e.clientY - r.top,
      width: r.width,
      height: r.height,
      shiftKey: e.shiftKey,
    };
  };
  view.listen<PointerEvent>(target, 'pointerdown', (e) => {
    if (active !== undefined || (e.pointerType === 'mouse' && e.button !== 0)) return;
    active = e.pointerId;
    lastX = e.clientX;
    lastY = e.clientY;
    try {
      target.setPointerCapture(e.pointerId);
    } catch {
      // a synthetic or already-released pointer cannot be captured; the drag still works inside
    }
    target.focus({ preventScroll: true });
    e.preventDefault();
    handlers.start?.(point(e));
  });
  view.listen<PointerEvent>(target, 'pointermove', (e) => {
    if (e.pointerId !== active) return;
    const dx = e.clientX - lastX;
    const dy = e.clientY - lastY;
    lastX = e.clientX;
    lastY = e.clientY;
    if (dx !== 0 || dy !== 0) handlers.move(dx, dy, point(e));
  });
  const finish = (e: PointerEvent, cancelled: boolean) => {
    if (e.pointerId !== active) return;
    active = undefined;
    if (target.hasPointerCapture?.(e.pointerId)) target.releasePointerCapture(e.pointerId);
    // A release away from the last move is one more move; a release where the last move was is
    // not (re-mapping the same spot could only add the noise of a layout change in between).
    const dx = e.clientX - lastX;
    const dy = e.clientY - lastY;
    if (!cancelled && (dx !== 0 || dy !== 0)) handlers.move(dx, dy, point(e));
    handlers.end?.(cancelled ? undefined : point(e), cancelled);
  };
  view.listen<PointerEvent>(target, 'pointerup', (e) => finish(e, false));
  view.listen<PointerEvent>(target, 'pointercancel', (e) => finish(e, true));
}

/** Arrow-key steps: dx, dy in {−1, 0, 1} (right and up are +1), with the modifier keys. */
export interface ArrowStep {
  dx: number;
  dy: number;
  shiftKey: boolean;
  altKey: boolean;
}

const ARROWS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/** Calls `onStep` for arrow keys pressed while `target` (default: the viewport) has focus. */
export function onArrowKeys(
  view: SceneView,
  onStep: (step: ArrowStep) => void,
  target: HTMLElement = view.viewport,
): void {
  view.listen<KeyboardEvent>(target, 'keydown', (e) => {
    const arrow = ARROWS[e.key];
    if (!arrow || e.ctrlKey || e.metaKey) return;
    e.preventDefault(); // the arrows act on the scene, not the page's scroll
    onStep({ dx: arrow[0], dy: arrow[1], shiftKey: e.shiftKey, altKey: e.altKey });
  });
}
