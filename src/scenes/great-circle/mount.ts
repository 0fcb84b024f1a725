// Scene "great-circle" ("Great Circle Rotation"): the reader drags u and v on a unit sphere; the
// scene shows n = u × v, w = v × n, the great circle and u turning onto v (a small aeroplane's nose
// is u). The slide's question, "what if we want to roll at the same time?", is a roll slider: u still
// lands on v, so two vectors cannot fix the roll. Logic in great-circle-logic.ts.
import { PerspectiveCamera } from 'three';
import { slider } from '../../widgets/slider';
import * as controls from '../../widgets/controls';
import { toAxisAngle } from '../../math/action';
import { rotationBetween } from '../../math/great-circle';
import * as Q from '../../math/quaternion';
import * as V from '../../math/vec3';
import {
  degToRad,
  formatDegrees,
  formatNumber,
  formatQuat,
  formatVec3,
  radToDeg,
} from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation, setPosition, applyPose } from '../shared/three-adapter';
import { NOSE_TIP } from '../shared/aeroplane';
import {
  START,
  START_VIEW,
  arcPoints,
  circleMessage,
  circlePoints,
  dragOnSphere,
  figure,
  pickHandle,
  singleTurnPath,
  type CircleState,
} from './logic';
import { buildCircleScene, setLine, type ArrowName } from './model';
import {
  cameraAxes,
  orbitBy,
  pixelsPerUnit,
  placeCamera,
  projectToPicture,
  type OrbitPose,
} from '../shared/orbit-camera';
import '../../widgets/widgets.css';

export const kind = 'webgl';

const SAMPLES = 96;
const KEY_STEP_DEG = 5;
const VIEW_DEG_PER_PX = 0.4;
const PLAY_SECONDS = 1.6;
/** How close (CSS pixels) a press must be to a handle to grab it. */
const REACH = 28;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<CircleState>(START);
  const camera = view.keep<{ pose: OrbitPose }>({ pose: START_VIEW });
  const model = buildCircleScene(SAMPLES + 1);
  const cam = new PerspectiveCamera(32, 4 / 3, 0.1, 100);
  const doc = view.frame.ownerDocument;
  let size = { width: 1, height: 1 };

  // Letters beside the arrow tips (placed by projection in update; hidden from screen readers).
  const labels = {} as Record<ArrowName, HTMLElement>;
  for (const name of ['u', 'v', 'n', 'w'] as const) {
    const l = doc.createElement('span');
    l.className = `scene-vector-label scene-vector-${name}`;
    l.textContent = name;
    l.setAttribute('aria-hidden', 'true');
    view.viewport.append(l);
    labels[name] = l;
  }
  controls.describeViewport(
    view,
    'Unit sphere with the vectors u (blue) and v (orange), n = u × v (purple), w = v × n (green), and the great circle',
    {
      drag: 'Drag the blue or orange dot to move u or v; elsewhere, to turn the view.',
      keys: 'Keys: arrows move v, Shift+arrows u, Alt+arrows the view.',
    },
  );

  const animation = animationSlot(view);
  const stop = animation.stop;
  const buttons = controls.buttonRow(view);
  controls.button(view, buttons, 'Turn u onto v', () => {
    stop();
    if (view.reducedMotion) return state.set({ t: 1 });
    state.set({ t: 0 });
    animation.play((dt) => {
      const t = Math.min(1, state.get().t + Math.min(dt, 0.1) / PLAY_SECONDS);
      state.set({ t });
      state.flush();
      return t < 1;
    });
  });
  controls.button(view, buttons, 'Make v = −u', () => {
    stop();
    state.set((s) => ({ v: V.scale(s.u, -1) }));
  });

  const turn = slider(view, view.controls, {
    label: 'Turned',
    min: 0,
    max: 100,
    className: 'scene-timeline',
    onInput: (percent) => {
      stop();
      state.set({ t: percent / 100 });
    },
  });

  // The slide's question, "what if we want to roll at the same time?", is asked by the note below.
  const roll = slider(view, view.controls, {
    beside: 'degrees',
    label: 'Roll about v',
    min: -180,
    max: 180,
    onInput: (d) => state.set({ roll: degToRad(d) }),
  });
  const note = controls.liveNote(view, view.controls);
  const now = controls.readout(view, view.controls, 'scene-readout scene-lines');
  // Folded: u, v, n and w in numbers (the picture labels them), φ, the whole turn, and Reset.
  const more = controls.moreControls(view);
  const vectors = controls.readout(view, more, 'scene-readout scene-lines');
  const quats = controls.readout(view, more, 'scene-readout scene-lines');
  controls.button(view, controls.buttonRow(view, more), 'Reset', () => {
    stop();
    state.set(START);
    camera.set({ pose: START_VIEW });
  });

  // Input: drag a handle (or the view), arrow keys for v, u and the view.
  const axes = () => cameraAxes(placeCamera(camera.get().pose));
  const scale = () => pixelsPerUnit(camera.get().pose, size.width, size.height);
  const move = (which: 'u' | 'v', dx: number, dy: number) => {
    stop();
    state.set((s) => ({ [which]: dragOnSphere(s[which], dx, dy, axes(), scale()) }));
  };
  const turnView = (dYawDeg: number, dElevDeg: number) =>
    camera.set((c) => ({ pose: orbitBy(c.pose, degToRad(dYawDeg), degToRad(dElevDeg)) }));
  let grabbed: 'u' | 'v' | undefined;
  onDrag(view, {
    start(p) {
      const pose = camera.get().pose;
      const s = state.get();
      const at = (x: V.Vec3) => projectToPicture(pose, x, p.width, p.height);
      grabbed = pickHandle(p, { u: at(s.u), v: at(s.v) }, REACH);
    },
    move(dx, dy) {
      if (grabbed) move(grabbed, dx, dy);
      else turnView(-dx * VIEW_DEG_PER_PX, dy * VIEW_DEG_PER_PX);
    },
    end() {
      grabbed = undefined;
    },
  });
  onArrowKeys(view, ({ dx, dy, shiftKey, altKey }) => {
    if (altKey) return turnView(-dx * 10, -dy * 10);
    const px = degToRad(KEY_STEP_DEG) * scale();
    move(shiftKey ? 'u' : 'v', dx * px, -dy * px);
  });
  view.watch(camera);

  let lastMessage = '';
  const showState = (s: CircleState) => {
    const f = figure(s);
    const percent = `${formatNumber(s.t * 100, 0)}%`;
    turn.show(Math.round(s.t * 100), percent, `${percent} of the way from u to v`);
    roll.show(Math.round(radToDeg(s.roll) * 10) / 10);
    const message = circleMessage(s, f);
    if (message !== lastMessage) note.textContent = lastMessage = message;
    vectors.textContent =
      `u = ${formatVec3(s.u)}\nv = ${formatVec3(s.v)}\n` +
      `n = u×v/|u×v| = ${formatVec3(f.basis.n)}${f.basis.degenerate ? ' (u ∥ v: one choice)' : ''}\n` +
      `w = v×n = ${formatVec3(f.basis.w)}\nangle φ = ${formatDegrees(f.phi)}`;
    quats.textContent =
      `q_arc = ${formatQuat(f.qArc)}: u → v about n\n` +
      `q = q_roll(v)·q_arc\n  = ${formatQuat(f.q)}\n` +
      `one turn of ${formatDegrees(f.single.rotationAngle)} about ${formatVec3(f.single.axis)}\n` +
      `|q u q⁻¹ − v| = ${formatNumber(f.landingError, 6)}: at 100%, u lands on v`;
    now.textContent =
      `now, at ${formatNumber(s.t * 100, 0)}%: q_t = ${formatQuat(f.qAt)}, turned ` +
      `${formatDegrees(toAxisAngle(f.qAt).rotationAngle)} of ${formatDegrees(f.single.rotationAngle)}`;
    view.frame.dataset.roll = formatNumber(radToDeg(s.roll), 1);
  };
  view.watch(state, showState);

  const pointArrow = (name: ArrowName, dir: V.Vec3) =>
    setOrientation(model.arrows[name], rotationBetween(V.Y_AXIS, dir));
  const nose = V.normalize(NOSE_TIP);

  return {
    scene: model.scene,
    camera: cam,
    resize(width, height) {
      size = { width, height };
    },
    update() {
      const s = state.get();
      const f = figure(s);
      const pose = camera.get().pose;
      // The host's resize() may not come after mount when the size did not change: read it here too.
      size = {
        width: view.viewport.clientWidth || size.width,
        height: view.viewport.clientHeight || size.height,
      };
      applyPose(cam, pose);
      pointArrow('u', s.u);
      pointArrow('v', s.v);
      pointArrow('n', f.basis.n);
      pointArrow('w', f.basis.w);
      setPosition(model.handles.u, s.u);
      setPosition(model.handles.v, s.v);
      setPosition(model.point, f.uAt);
      setLine(model.circle, circlePoints(f.basis, s.v, SAMPLES));
      setLine(model.arc, arcPoints(s.u, s.v, SAMPLES));
      const rolled = Math.abs(Math.sin(s.roll / 2)) > 1e-9;
      model.single.visible = rolled;
      if (rolled) setLine(model.single, singleTurnPath(f.q, s.u, SAMPLES));
      // The aeroplane's nose is u at rest: its own −Z turned onto u, then the turn at time t.
      setOrientation(model.plane, Q.multiply(f.qAt, rotationBetween(nose, s.u)));
      for (const [name, dir] of [
        ['u', s.u],
        ['v', s.v],
        ['n', f.basis.n],
        ['w', f.basis.w],
      ] as const) {
        const p = projectToPicture(pose, V.scale(dir, 1.12), size.width, size.height);
        labels[name].style.transform =
          `translate(${p.x.toFixed(1)}px, ${p.y.toFixed(1)}px) translate(-50%, -50%)`;
        labels[name].hidden = p.depth <= 0;
      }
    },
    dispose() {
      stop();
    },
  };
}
