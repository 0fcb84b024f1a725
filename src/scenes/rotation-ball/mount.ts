// Scene "rotation-ball" ("Uniqueness"): every rotation as the point θn̂ of a ball of radius π, where
// the two ends of a diameter on the surface are one rotation. The shared quaternion path is traced
// through it, broken and marked where it jumps across the surface; a 360° turn crosses once and can
// never shrink, a 720° turn crosses twice, and the "Shrink the loop" slider draws the family of loops
// that shrinks it to the point 0. Logic in logic.ts, drawing in model.ts, text in readouts.ts.
import { PerspectiveCamera } from 'three';
import type { MountedScene, SceneView } from '../../host/scene-types';
import * as V from '../../math/vec3';
import { button, buttonRow, caption, describeViewport, moreControls } from '../../widgets/controls';
import { degToRad, formatNumber, radToDeg } from '../../widgets/numbers';
import { animationSlot } from '../../widgets/playback';
import { slider } from '../../widgets/slider';
import { cameraAxes, placeCamera, type OrbitPose } from '../shared/orbit-camera';
import { PATH_HINT, pathControls } from '../shared/path-controls';
import { MAX_DEGREES } from '../shared/path-state';
import { createLabels } from '../shared/shapes';
import { applyPose } from '../shared/three-adapter';
import {
  BALL_RADIUS,
  BALL_START,
  GHOST_US,
  PATH_SAMPLES,
  ballPicture,
  isTwoFullTurns,
  shrinkTurns,
  jumpArc,
  jumpLabels,
  lineOffsets,
  silhouette,
  toScene,
  type BallPicture,
  type BallState,
} from './logic';
import { ARC_POINTS, MAX_MARKED, buildBallModel } from './model';
import { ballReadouts } from './readouts';
import '../shared/labels.css';
import './rotation-ball.css';

export const kind = 'webgl';

/** The fixed camera: a little from the right and above, so all three axes show apart. */
const POSE: OrbitPose = {
  yaw: degToRad(32),
  elevation: degToRad(20),
  distance: 4.2,
  target: V.ZERO3,
  fov: degToRad(34),
};
/** Seconds Play takes to shrink the 720° loop from u = 0 to 1. */
const SHRINK_SECONDS = 5;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const store = view.keep<BallState>(BALL_START);
  const model = buildBallModel(2 * PATH_SAMPLES + 1, GHOST_US.length, lineOffsets(POSE, 0.007));
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, POSE);
  model.setRim(silhouette(POSE, 128));
  const labels = createLabels(view.viewport, 'rotation-ball-labels');
  const { up, back } = cameraAxes(placeCamera(POSE));

  describeViewport(
    view,
    'The ball of rotations: each rotation is the point θn̂, and opposite points of the surface are one rotation. The path is traced in red, its jumps across the surface marked in orange.',
    PATH_HINT,
  );
  // At the picture: the turn (its slider, 360° and 720°) and the shrinking, the angle so far and
  // the crossings over the picture; which path and axis, q and its sign wait in the fold.
  const onPicture = caption(view, '', 'left');
  const more = moreControls(view);
  const path = pathControls(view, store, view.controls, more);

  // The shrinking family, for the 720° loop (and the 360° one, which cannot): a slider and a Play.
  const shrink = animationSlot(view);
  const u = slider(view, view.controls, {
    label: 'Shrink the loop',
    min: 0,
    max: 100,
    onInput: (p) => {
      shrink.stop();
      store.set({ u: p / 100 });
    },
  });
  button(view, buttonRow(view), 'Play: shrink the 720° loop', () => {
    shrink.stop();
    store.set({ mode: 'turn', degrees: MAX_DEGREES });
    if (view.reducedMotion) return void store.set({ u: 1 });
    store.set({ u: 0 });
    shrink.play((dt) => {
      const s = store.get();
      if (!isTwoFullTurns(s) || s.playing) return false; // the reader moved the path
      const next = Math.min(1, s.u + dt / SHRINK_SECONDS);
      store.set({ u: next });
      store.flush(); // this frame draws the new loop
      return next < 1;
    });
  });
  const readouts = ballReadouts(view, view.controls, more, onPicture);
  view.controls.append(more.parentElement!); // the fold goes last

  // One picture per state (the store gives a new object on each change).
  let seen: BallState | undefined;
  let pic: BallPicture | undefined;
  const pictureOf = (s: BallState): BallPicture => {
    if (s !== seen || !pic) {
      seen = s;
      pic = ballPicture(s);
    }
    return pic;
  };

  // A new path starts its loop unshrunk: the shrinking belongs to one loop.
  let lastPath = '';
  view.watch(store, (s) => {
    const key = `${s.mode} ${s.axis} ${s.degrees} ${s.way} ${s.t} ${s.drag.length}`;
    if (key !== lastPath) {
      const first = lastPath === '';
      lastPath = key;
      if (!first && s.u !== 0) {
        shrink.stop();
        store.set({ u: 0 });
      }
    }
    const p = pictureOf(s);
    path.show(s);
    const active = shrinkTurns(s) !== undefined;
    u.input.disabled = !active;
    u.show(Math.round(s.u * 100), formatNumber(s.u, 2));
    readouts.show(s, p);
  });

  return {
    scene: model.scene,
    camera,
    update() {
      const s = store.get();
      const p = pictureOf(s);
      const jumps = p.shown.jumps.slice(0, MAX_MARKED);
      model.setTrace(
        p.shown,
        p.ghosts,
        jumps.map((j) => jumpArc(j, back, up, ARC_POINTS)),
      );
      // While a 360° loop is being shrunk its end lets go: the dot follows the end, where it went.
      const freeEnd = p.turns === 1 && s.u > 0;
      const now = freeEnd ? p.shown.end : p.path.end;
      model.setNow(now);

      const width = view.viewport.clientWidth;
      const height = view.viewport.clientHeight;
      const put = (key: string, text: string, at: V.Vec3, cls: string, dx = 0, dy = 0) => {
        labels.label(key, text, cls);
        labels.place(key, at, POSE, width, height, dx, dy);
      };
      const axisEnd = 1.15 * BALL_RADIUS; // where the axis lines end, the labels just beside
      put('x', 'x', V.scale(V.X_AXIS, axisEnd), 'lbl-axis', 10, 8);
      put('y', 'y', V.scale(V.Y_AXIS, axisEnd), 'lbl-axis', 12, 0);
      put('z', 'z', V.scale(V.Z_AXIS, axisEnd), 'lbl-axis', -10, 8);
      put('centre', 'no turn', V.ZERO3, 'lbl-centre', -30, 16);
      put('now', freeEnd ? 'the loop’s end' : 'q(t)', toScene(now), 'lbl-now', 22, -14);
      const marks = jumpLabels(jumps);
      for (let i = 0; i < 2 * MAX_MARKED; i++) {
        const mark = marks[i];
        const el = labels.label(`jump-${i}`, mark?.text ?? '', 'lbl-jump');
        if (mark) put(`jump-${i}`, mark.text, V.scale(toScene(mark.at), 1.1), 'lbl-jump', 0, -14);
        else el.hidden = true;
      }
    },
    dispose() {
      shrink.stop();
      labels.element.remove();
    },
  };
}
