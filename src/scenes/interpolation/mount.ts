// Scene "interpolation" ("Spherical Interpolation", "Exponential Solution", "Interpolation Hack"):
// between two orientations the reader turns, the n steps r = (cos θ/n, v sin θ/n) as ghost copies on
// the great circle, and the aeroplane moving by slerp, nlerp, a lerp of matrices or a lerp of Euler
// angles; the sign of q₁ picks the short or the long way round. Here the state and the input; the
// numbers in logic.ts, the drawing in model.ts, the panel in controls.ts and readouts.ts.
import { PerspectiveCamera } from 'three';
import * as V from '../../math/vec3';
import { describeViewport, moreControls } from '../../widgets/controls';
import { degToRad } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { timelinePlayback } from '../../widgets/playback';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { cameraAxes, placeCamera, type OrbitPose } from '../shared/orbit-camera';
import { applyPose } from '../shared/three-adapter';
import { buildControls, type ControlsState } from './controls';
import { MAX_STEPS, PRESETS, framingDistance, signedEnd, turnKey, type Keys } from './logic';
import { GHOST_BOUND, buildInterpolationScene, pictureDrawer } from './model';
import { buildReadouts } from './readouts';
import { s3Link } from '../shared/s3-link';
import '../../widgets/widgets.css';
import './interpolation.css';

export const kind = 'webgl';

/** The scene's state: the keyframes and what the controls set. */
interface InterpolationState extends ControlsState {
  readonly keys: Keys;
}

export const VIEW: OrbitPose = {
  yaw: degToRad(35),
  elevation: degToRad(22),
  distance: 10,
  target: V.ZERO3,
  fov: degToRad(30),
};
const KEY_STEP = degToRad(5);
const FINE_STEP = degToRad(1);
const DRAG_RADIANS_PER_PIXEL = degToRad(0.5);
const PLAY_SECONDS = 4;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<InterpolationState>({
    keys: PRESETS[0]!.keys,
    n: 6,
    t: 0.5,
    method: 'slerp',
    arc: 'short',
    turning: 'end',
    playing: false, // prettier-ignore
  });
  const model = buildInterpolationScene();
  const draw = pictureDrawer(model);
  const camera = new PerspectiveCamera(30, 4 / 3, 0.1, 100);
  applyPose(camera, VIEW);
  const axes = cameraAxes(placeCamera(VIEW));
  describeViewport(
    view,
    'An aeroplane moving between two orientations; small ghost copies show the n equal steps r on the great circle',
    {
      drag: 'Drag the picture to turn the end keyframe (or the one chosen under More controls).',
      keys: 'Keys: arrows turn it (Shift: 1°), +/− n, PageUp/PageDown t, Home/End, Space plays.',
    },
  );
  const playback = timelinePlayback(
    view,
    state,
    (t, dt) => Math.min(1, t + dt / PLAY_SECONDS),
    true,
  );
  const pause = playback.pause;
  const more = moreControls(view);
  const controls = buildControls(view, more, {
    preset: (keys) => (pause(), state.set({ keys, arc: 'short' })), // a preset's angle is the short way
    turning: (turning) => state.set({ turning }),
    n: (n) => state.set({ n }),
    t: (t) => (pause(), state.set({ t })),
    togglePlay: playback.toggle,
    method: (method) => state.set({ method }),
    arc: (arc) => state.set({ arc }),
  });
  const readouts = buildReadouts(view, more);
  view.controls.append(more.parentElement!); // the fold goes after the readouts at the picture
  const onS3 = s3Link(view, more); // the hypersphere scene, on slerp from q₀ to q₁ the chosen way round

  // Input on the picture.
  const turnBy = (dx: number, dy: number) =>
    state.set((s) => {
      let q = s.keys[s.turning];
      if (dx !== 0) q = turnKey(q, axes.up, dx);
      if (dy !== 0) q = turnKey(q, axes.right, -dy);
      return { keys: { ...s.keys, [s.turning]: q } };
    });
  onDrag(view, {
    move: (dx, dy) => turnBy(dx * DRAG_RADIANS_PER_PIXEL, dy * DRAG_RADIANS_PER_PIXEL),
  });
  onArrowKeys(view, ({ dx, dy, shiftKey }) => {
    const k = shiftKey ? FINE_STEP : KEY_STEP;
    turnBy(dx * k, -dy * k);
  });
  view.listen<KeyboardEvent>(view.viewport, 'keydown', (e) => {
    const s = state.get();
    let handled = true;
    if (e.key === '+' || e.key === '=') state.set({ n: Math.min(MAX_STEPS, s.n + 1) });
    else if (e.key === '-' || e.key === '_') state.set({ n: Math.max(1, s.n - 1) });
    else if (e.key === 'PageUp' || e.key === 'PageDown') {
      pause();
      state.set({ t: Math.min(1, Math.max(0, s.t + (e.key === 'PageUp' ? 0.05 : -0.05))) });
    } else if (e.key === 'Home' || e.key === 'End') {
      pause();
      state.set({ t: e.key === 'Home' ? 0 : 1 });
    } else if (e.key === ' ') playback.toggle();
    else handled = false;
    if (handled) e.preventDefault();
  });

  const show = (s: InterpolationState) => {
    controls.show(s);
    readouts.show(s);
    onS3.show(s.keys.start, signedEnd(s.keys, s.arc));
  };
  view.watch(state, show);

  return {
    scene: model.scene,
    camera,
    update() {
      applyPose(camera, {
        ...VIEW,
        distance: framingDistance(GHOST_BOUND, VIEW.fov, camera.aspect),
      });
      draw(state.get());
    },
    dispose() {},
  };
}
