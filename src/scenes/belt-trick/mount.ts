// Scene "belt-trick" ("Uniqueness"): a ribbon joins a fixed frame to the object, each cross-section
// turned as the shared path went (logic.ts). After 720° (q = +1) "Untangle" flattens the ribbon with
// the object held; after 360° (q = −1) it flattens it only by turning the object on the way.
import { PerspectiveCamera } from 'three';
import type { MountedScene, SceneView } from '../../host/scene-types';
import * as V from '../../math/vec3';
import {
  button,
  buttonRow,
  caption,
  describeViewport,
  liveNote,
  moreControls,
  readout,
} from '../../widgets/controls';
import { degToRad, formatNumber, formatQuat, radToDeg } from '../../widgets/numbers';
import { animationSlot } from '../../widgets/playback';
import { slider } from '../../widgets/slider';
import type { OrbitPose } from '../shared/orbit-camera';
import { PATH_HINT, pathControls } from '../shared/path-controls';
import { PATH_START, endSign, turnedDegrees } from '../shared/path-state';
import { applyPose } from '../shared/three-adapter';
import {
  largestTwistDegrees,
  objectQuat,
  objectTurnDegrees,
  ribbonEdges,
  ribbonFrames,
  untangling,
  type BeltState,
} from './logic';
import { buildBelt } from './model';

export const kind = 'webgl';

/** Where the scene starts: the shared path's start, nothing untangled. */
const START: BeltState = { ...PATH_START, untangle: 0 };

/** Seen from the front, a little above and to the right: the ribbon's twists face the camera. */
const POSE: OrbitPose = {
  yaw: degToRad(20),
  elevation: degToRad(24),
  distance: 6.9,
  target: V.vec3(0.2, 0, 0), // the object's block sticks out to the right of the ribbon's end
  fov: degToRad(32),
};

/** Seconds the untangling takes when played. */
const UNTANGLE_SECONDS = 5;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<BeltState>(START);
  const model = buildBelt();
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, POSE);

  describeViewport(view, 'A ribbon from a fixed frame to a turning object', PATH_HINT);
  // At the picture: the turn (its slider, 360° and 720°) and the untangling, the angle so far and
  // q's sign over the picture; which path, about which axis and q itself wait in the fold, last.
  const onPicture = caption(view, '', 'left');
  const more = moreControls(view);
  const path = pathControls(view, state, view.controls, more);

  const animation = animationSlot(view);
  const amount = slider(view, view.controls, {
    label: 'Untangle',
    min: 0,
    max: 100,
    onInput: (p) => {
      animation.stop();
      state.set({ untangle: p / 100 });
    },
  });
  const untangleButtons = buttonRow(view);
  const play = button(view, untangleButtons, 'Play the untangling', () => {
    if (untangling(state.get()).kind === 'none') return;
    if (view.reducedMotion) return void state.set({ untangle: 1 });
    state.set({ untangle: 0 });
    animation.play((dt) => {
      const u = Math.min(1, state.get().untangle + dt / UNTANGLE_SECONDS);
      state.set({ untangle: u });
      state.flush();
      return u < 1;
    });
  });
  const note = liveNote(view, view.controls);
  const turnLine = readout(view, view.controls);
  view.controls.append(more.parentElement!); // the fold goes last
  const qLine = readout(view, more);

  // Any change of the path starts the ribbon tangled again: the untangling belongs to one path.
  let lastPath = '';
  const showState = (s: BeltState) => {
    const key = `${s.mode} ${s.axis} ${s.degrees} ${s.way} ${s.t} ${s.drag.length}`;
    if (key !== lastPath) {
      lastPath = key;
      if (s.untangle !== 0) {
        animation.stop();
        state.set({ untangle: 0 });
      }
    }
    path.show(s);
    const can = untangling(s);
    amount.show(Math.round(s.untangle * 100), `${Math.round(s.untangle * 100)}%`);
    amount.input.disabled = can.kind === 'none';
    play.disabled = can.kind === 'none';
    if (note.textContent !== can.why) note.textContent = can.why;
    const sign = endSign(s);
    const object = objectQuat(s);
    const round = Math.hypot(object.x, object.y, object.z) < 1e-6;
    const objectSign = round ? (object.w > 0 ? '+1' : '−1') : undefined;
    qLine.textContent = `the object’s q = ${formatQuat(object, 4)}${objectSign ? `  = ${objectSign}` : '  (neither +1 nor −1)'}`;
    const twist = largestTwistDegrees(ribbonFrames(s));
    const moved = objectTurnDegrees(s);
    turnLine.textContent =
      `turned so far ${formatNumber(turnedDegrees(s), 1)}°; ` +
      (twist < 1e-3 ? 'the ribbon is flat' : 'the ribbon is twisted') +
      (moved > 1e-6
        ? `; the object is ${formatNumber(moved, 1)}° off its place`
        : '; the object is held in place');
    onPicture.textContent = `turned ${formatNumber(turnedDegrees(s), 1)}° · q ${objectSign ? `= ${objectSign}` : '≠ ±1'}`;
    view.frame.dataset.sign = sign ?? 'neither';
    view.frame.dataset.untangle = can.kind;
    view.frame.dataset.flat = String(twist < 1e-3);
    view.frame.dataset.objectHeld = String(moved < 1e-6);
  };
  view.watch(state, showState);

  return {
    scene: model.scene,
    camera,
    update() {
      const s = state.get();
      const frames = ribbonFrames(s);
      const { left, right } = ribbonEdges(frames);
      model.update(left, right, frames.at(-1)!); // the object is where the ribbon's far end is
    },
    dispose() {
      animation.stop();
    },
  };
}
