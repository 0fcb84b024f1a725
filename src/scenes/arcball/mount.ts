// Scene "arcball" ("Arcball Controller", "2D to 3D", "Computing a Quaternion", "Arcball Version"):
// the same drags turn two objects, one that follows the cursor (q = sqrt(−qv qu), θ) and Shoemake's
// (q = qv qu⁻¹, 2θ). The ball, u, v, the rubber band and θ are drawn over the objects; readouts show
// the mapping and both angles live. Hand-written on src/math; three.js only draws.
import { toAxisAngle, fromAxisRotationAngle } from '../../math/action';
import { composeDrag } from '../../math/arcball';
import * as Q from '../../math/quaternion';
import { onArrowKeys, onDrag, type DragPoint } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import { moreControls } from '../../widgets/controls';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation } from '../shared/three-adapter';
import { buildControls } from './controls';
import { layoutPanes, mappingOf, paneAt, type Pane } from './layout';
import {
  START_ORIENTATIONS,
  beginDrag,
  chooseConstraint,
  classifyDrag,
  dragReadout,
  ballStep,
  keyStep,
  moveDrag,
  sessionOrientations,
  shownControllers,
  stepReadout,
  type ConstraintSetting,
  type ControllerId,
  type DragReadout,
  type DragSession,
  type Orientations,
  type ShowMode,
} from './logic';
import { buildArcball, placeObjects } from './model';
import { createOverlay, type BallMarks } from './overlay';
import { buildReadouts, dragNote, keyNote } from './readouts';
import './arcball.css';

export const kind = 'webgl';
/** A full-width picture with the controls below it (see SceneModule.layout). */
export const layout = 'below';

/** The scene's state: orientations, settings, and the drag in progress (if any). */
interface ArcballState {
  orientations: Orientations;
  mode: ShowMode;
  constraint: ConstraintSetting;
  inertia: boolean;
  drag: DragSession | undefined;
  /** The pane the drag started in and the cursor (picture pixels), while dragging. */
  cursor: { pane: Pane; x: number; y: number } | undefined;
  /** The last finished drag's figures: kept in the table after release, cleared by a press or Reset. */
  lastDrag: DragReadout | undefined;
  note: string;
}

/** Inertia: how fast a spin dies away (seconds) and below which speed it stops (radians per second). */
const SPIN_DECAY_SECONDS = 0.5;
const SPIN_STOP = 0.05;

const RESET_NOTE = 'Reset: both objects are back in the start pose.';

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<ArcballState>({
    orientations: START_ORIENTATIONS,
    mode: 'both',
    constraint: 'none',
    inertia: false,
    drag: undefined,
    cursor: undefined,
    lastDrag: undefined,
    note: 'Press on a ball and drag. Both objects start in the same pose.',
  });
  const model = buildArcball();
  const overlay = createOverlay(view.viewport);
  // Measured here too: the host's first resize() may not come if it measured before the mount.
  let size = { width: view.viewport.clientWidth, height: view.viewport.clientHeight };
  let panes: Pane[] = [];
  const relayout = () => {
    panes = layoutPanes(size.width, size.height, state.get().mode);
    placeObjects(model, size.width, size.height, panes);
    view.frame.dataset.panes = JSON.stringify(panes);
  };

  const spinning = animationSlot(view);
  const stop = spinning.stop;
  // At the picture: the hint, Reset, the θ table and the note; the rest waits in the fold, last.
  const more = moreControls(view);
  buildControls(
    view,
    more,
    {
      setMode: (mode) => {
        state.set({ mode });
        relayout();
      },
      setConstraint: (constraint) => state.set({ constraint }),
      setInertia: (inertia) => {
        if (!inertia) stop();
        state.set({ inertia });
      },
      reset: () => {
        stop();
        state.set({
          orientations: START_ORIENTATIONS,
          drag: undefined,
          cursor: undefined,
          lastDrag: undefined,
          inertia: false,
          note: RESET_NOTE,
        });
        announce(RESET_NOTE);
      },
    },
    !view.reducedMotion,
  );

  const readouts = buildReadouts(view, more);
  view.controls.append(more.parentElement!);
  const announce = (note: string) => readouts.announce(note, state.get());

  // Input changes state only; drawing follows from the state (view.watch invalidates).
  let lastStep: { time: number; steps: Record<ControllerId, Q.Quat> } | undefined;
  const press = (p: DragPoint) => {
    stop();
    const pane = paneAt(panes, p.x, p.y);
    if (!pane) return;
    const s = state.get();
    const ball = mappingOf(pane, p.x, p.y).ball;
    const axisKey = chooseConstraint(
      s.constraint,
      p.shiftKey,
      ball,
      s.orientations[pane.controller],
    );
    lastStep = undefined;
    state.set({
      drag: beginDrag(ball, s.orientations, axisKey),
      cursor: { pane, x: p.x, y: p.y },
      lastDrag: undefined,
    });
  };
  const move = (p: DragPoint) => {
    const s = state.get();
    if (!s.drag || !s.cursor) return;
    const before = sessionOrientations(s.drag);
    const drag = moveDrag(s.drag, mappingOf(s.cursor.pane, p.x, p.y).ball);
    const after = sessionOrientations(drag);
    const step = (c: ControllerId) => Q.multiply(after[c], Q.conjugate(before[c]));
    lastStep = {
      time: performance.now(),
      steps: { follow: step('follow'), shoemake: step('shoemake') },
    };
    state.set({ drag, orientations: after, cursor: { ...s.cursor, x: p.x, y: p.y } });
  };
  const release = (cancelled: boolean) => {
    const s = state.get();
    if (!s.drag) return;
    const lastDrag = dragReadout(s.drag);
    const kindOfDrag = classifyDrag(s.drag, lastDrag);
    const note = cancelled
      ? 'The drag was interrupted (pointer cancelled); the objects stay where the drag left them.'
      : dragNote(kindOfDrag, lastDrag, shownControllers(s.mode));
    state.set({
      drag: undefined,
      cursor: undefined,
      lastDrag,
      note,
      orientations: sessionOrientations(s.drag),
    });
    announce(note);
    if (
      !cancelled &&
      s.inertia &&
      !view.reducedMotion &&
      lastStep &&
      performance.now() - lastStep.time < 80
    )
      spin(lastStep.steps);
  };
  // touch-action: none (scenes.css) keeps the page still; when the browser's copy of that region is
  // stale (a busy main thread after a scroll), a cancelled touchstart still does.
  const holdPage = (e: Event) => {
    if (e.cancelable) e.preventDefault();
  };
  view.listen(view.viewport, 'touchstart', holdPage, { passive: false });
  view.listen(view.viewport, 'touchmove', holdPage, { passive: false });
  onDrag(view, {
    start: press,
    move: (_dx, _dy, p) => move(p),
    end: (_p, cancelled) => release(cancelled), // onDrag has already delivered the last move
  });
  onArrowKeys(view, ({ dx, dy, shiftKey }) => {
    stop();
    const s = state.get();
    const axisKey =
      s.constraint === 'none' || s.constraint === 'nearest' ? undefined : s.constraint;
    const orientations = keyStep(s.orientations, dx, dy, shiftKey, axisKey);
    const lastDrag = stepReadout(s.orientations, orientations, ballStep(shiftKey));
    state.set({
      orientations,
      lastDrag,
      note: keyNote(shiftKey),
    });
    announce(state.get().note);
  });

  /** Keeps turning by the last step, slowing down; one spin at a time, stopped by any new input. */
  function spin(steps: Record<ControllerId, Q.Quat>) {
    const rates = (['follow', 'shoemake'] as const).map((c) => {
      const { axis, rotationAngle } = toAxisAngle(steps[c]);
      const angle = rotationAngle > Math.PI ? rotationAngle - 2 * Math.PI : rotationAngle;
      return { c, axis, speed: angle * 60 }; // one step per 60 Hz frame, as radians per second
    });
    spinning.play((dt) => {
      const o = { ...state.get().orientations };
      let alive = false;
      for (const r of rates) {
        o[r.c] = composeDrag(fromAxisRotationAngle(r.axis, r.speed * dt), o[r.c]);
        r.speed *= Math.exp(-dt / SPIN_DECAY_SECONDS);
        alive ||= Math.abs(r.speed) > SPIN_STOP;
      }
      state.set({ orientations: o });
      state.flush();
      if (!alive) announce('The spin has stopped.');
      return alive;
    });
  }

  // The DOM readouts follow the state.
  relayout();
  view.watch(state, (s) => readouts.show(s));

  /** What each ball shows during a drag: u, v, θ, the constraint, and the cursor if it left the ball. */
  const marksOf = (s: ArcballState): Partial<Record<ControllerId, BallMarks>> => {
    if (!s.drag || !s.cursor) return {};
    const r = dragReadout(s.drag);
    const { pane, x, y } = s.cursor;
    const off = mappingOf(pane, x, y).outside;
    const marks: Partial<Record<ControllerId, BallMarks>> = {};
    for (const p of panes) {
      const d = s.drag.controllers[p.controller];
      const cursorOff = off
        ? { x: p.cx + ((x - pane.cx) * p.r) / pane.r, y: p.cy + ((y - pane.cy) * p.r) / pane.r }
        : undefined;
      marks[p.controller] = {
        u: d.u,
        v: d.v,
        theta: r.ball[p.controller],
        axis: d.axis,
        cursorOff,
      };
    }
    return marks;
  };

  return {
    scene: model.scene,
    camera: model.camera,
    resize(width, height) {
      size = { width, height };
      relayout();
    },
    update() {
      const s = state.get();
      setOrientation(model.objects.follow, s.orientations.follow);
      setOrientation(model.objects.shoemake, s.orientations.shoemake);
      overlay.draw(size.width, size.height, panes, marksOf(s));
    },
    dispose() {
      stop();
      overlay.element.remove(); // the graph, listeners and the store subscription are freed by the host
    },
  };
}
