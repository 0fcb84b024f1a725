// Scene "q-and-minus-q" ("Uniqueness"): an aeroplane turned by q. A toggle switches q to −q and the
// aeroplane does not move (the same rotation matrix, bit for bit); slerp from q to −q, the long way,
// turns it a full 360°, its nose tracing a whole circle. The note corrects the slide's "only" (ERRATA #4).
import { PerspectiveCamera } from 'three';
import { slider } from '../../widgets/slider';
import {
  button,
  buttonRow,
  caption,
  describeViewport,
  moreControls,
  readout,
  toggleButton,
} from '../../widgets/controls';
import { formatMatrix } from '../shared/matrix-text';
import { litScene } from '../shared/lights';
import * as V from '../../math/vec3';
import { degToRad, formatDegrees, formatNumber, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation, applyPose } from '../shared/three-adapter';
import { NOSE_TIP, buildAeroplane, buildAeroplaneOutline } from '../shared/aeroplane';
import type { OrbitPose } from '../shared/orbit-camera';
import { buildPolyline } from '../shared/shapes';
import { PLAY_SECONDS, matricesOfBoth, negate, playAt, qFor, shownQuat, turnSoFar } from './logic';
import { tracePath } from '../shared/sphere-trace';
import { s3Link } from '../shared/s3-link';
import './q-and-minus-q.css';

export const kind = 'webgl';

interface QState {
  halfAngle: number;
  sign: 1 | -1;
  t: number;
}

const START: QState = { halfAngle: degToRad(40), sign: 1, t: 0 };
const POSE: OrbitPose = {
  yaw: degToRad(35),
  elevation: degToRad(22),
  distance: 6.2,
  target: V.ZERO3,
  fov: degToRad(34),
};
const T_STEP = 0.05;
const T_PER_PX = 1 / 400;
const TRACE_SAMPLES = 96;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<QState>(START);
  const scene = litScene({ x: -3, y: 6, z: 4 }, 1.5);
  const plane = buildAeroplane();
  const ghost = buildAeroplaneOutline(0x8a94a6);
  const trace = buildPolyline(0xc2185b, TRACE_SAMPLES + 1);
  scene.add(plane, ghost, trace.line);
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, POSE);

  describeViewport(view, 'An aeroplane turned by q or −q', {
    drag: 'Switch q to −q: the aeroplane stays put. Drag left–right to slerp from q to −q: it turns a full 360°.',
    keys: 'Or focus the picture and press ←/→.',
  });
  // At the picture: the switch, the slerp and the numbers they change; the rest waits in the fold.
  const onPicture = caption(view, '', 'left');
  const buttons = buttonRow(view);
  const toggle = toggleButton(view, buttons, 'Use −q instead of q', (on) =>
    state.set({ sign: on ? -1 : 1 }),
  );
  const animation = animationSlot(view);
  const stop = animation.stop;
  button(view, buttons, 'Play slerp q → −q', () => {
    stop();
    const duration = view.reducedMotion ? 0 : PLAY_SECONDS;
    let elapsed = 0;
    state.set({ t: 0 });
    animation.play((dt) => {
      elapsed += dt;
      const t = playAt(elapsed, duration);
      state.set({ t });
      state.flush();
      return t < 1;
    });
  });
  const tSlider = slider(view, view.controls, {
    label: 'slerp t',
    min: 0,
    max: 1,
    step: 0.01,
    onInput: (t) => {
      stop();
      state.set({ t });
    },
  });
  const turnLine = readout(view, view.controls);
  const qLine = readout(view, view.controls);
  const identicalLine = readout(view, view.controls);
  const more = moreControls(view);
  const theta = slider(view, more, {
    beside: 'degrees',
    label: 'θ of q',
    min: 0,
    max: 180,
    step: 1,
    onInput: (d) => state.set({ halfAngle: degToRad(d) }),
  });
  const shownLine = readout(view, more);
  const matrixLine = readout(view, more, 'scene-readout qpm-matrix');
  matrixLine.style.whiteSpace = 'pre';
  const note = readout(view, more, 'scene-note qpm-note');
  note.textContent =
    'The slide calls q “the only” unit quaternion for its rotation. Not so (Erratum 4): −q gives the same ' +
    'rotation, since (−q) p (−q)⁻¹ = q p q⁻¹. Each rotation has exactly two unit quaternions, q and −q.';
  const onS3 = s3Link(view, more); // the hypersphere scene, on the slerp from the shown ±q to its negative

  const nudgeT = (dt: number) => {
    stop();
    state.set((s) => ({ t: Math.min(1, Math.max(0, s.t + dt)) }));
  };
  onDrag(view, { move: (dx) => nudgeT(dx * T_PER_PX) });
  onArrowKeys(view, ({ dx, dy }) => nudgeT((dx + dy) * T_STEP));

  const show = (s: QState) => {
    const q = qFor(s.halfAngle);
    const shown = shownQuat(q, s.sign, s.t);
    const { plus, identical } = matricesOfBoth(shown);
    theta.show(Math.round(radToDeg(s.halfAngle)));
    toggle.show(s.sign === -1);
    tSlider.show(s.t, formatNumber(s.t, 2));
    qLine.textContent = `q = ${formatQuat(q)}   −q = ${formatQuat(negate(q))}`;
    shownLine.textContent = `shown: s = ${s.sign === 1 ? '' : '−'}slerp(q, −q, ${formatNumber(s.t, 2)}) = ${formatQuat(shown)}`;
    matrixLine.textContent = formatMatrix('M(±s)', plus);
    identicalLine.textContent = identical
      ? 'M(s) and M(−s): identical, entry for entry'
      : 'M(s) and M(−s) differ (should not happen)';
    const turned = formatDegrees(turnSoFar(q, s.t));
    turnLine.textContent = `turned from q so far: ${turned} (= 360° × t along the long arc)`;
    onPicture.textContent = `turned from q: ${turned}`; // the same for q and −q, as the picture is
    view.frame.dataset.sign = String(s.sign);
    onS3.show(s.sign === 1 ? q : negate(q), s.sign === 1 ? negate(q) : q);
    view.frame.dataset.turnDeg = String(radToDeg(turnSoFar(q, s.t)));
  };
  view.watch(state, show);

  return {
    scene,
    camera,
    update() {
      const s = state.get();
      const q = qFor(s.halfAngle);
      setOrientation(plane, shownQuat(q, s.sign, s.t));
      setOrientation(ghost, q);
      ghost.visible = s.t > 0 && s.t < 1;
      const done = Math.round(s.t * TRACE_SAMPLES);
      const path = tracePath(
        (t) => shownQuat(q, 1, t * s.t),
        NOSE_TIP,
        V.length(NOSE_TIP),
        Math.max(1, done),
      );
      trace.set(done > 0 ? path : []);
    },
    dispose() {
      stop();
    },
  };
}
