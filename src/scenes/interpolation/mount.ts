// Scene "interpolation" ("Spherical Interpolation", "Exponential Solution", "Interpolation Hack"):
// between two orientations the reader turns, the n steps r = (cos θ/n, v sin θ/n) as ghost copies on
// the great circle, and the aeroplane moving by slerp, nlerp, a lerp of matrices or a lerp of Euler
// angles; the sign of q₁ picks the short or the long way round. Logic in interpolation-logic.ts.
import { PerspectiveCamera } from 'three';
import {
  button,
  describeViewport,
  liveNote,
  readout,
  group,
  selectControl,
} from '../../widgets/controls';
import { rotateVector } from '../../math/action';
import * as V from '../../math/vec3';
import { degToRad, formatNumber } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setLinearMap, setOrientation, setPosition, applyPose } from '../shared/three-adapter';
import { createStore } from '../../state/store';
import { AEROPLANE_RADIUS, NOSE_TIP } from '../shared/aeroplane';
import { methodNote } from './controls';
import { slider } from '../../widgets/slider';
import { createInterpolationPlot } from './plot';
import { interpolationReadouts } from './readouts';
import {
  EULER_ORDER,
  MAX_STEPS,
  PRESETS,
  framingDistance,
  ghostPoses,
  poseAt,
  speeds,
  steps,
  traceAt,
  tracePointAt,
  turnKey,
  type Arc,
  type Keys,
  type Method,
} from './logic';
import {
  GHOST_RADIUS,
  GHOST_SCALE,
  TRACE_RADIUS,
  TRACE_SAMPLES,
  buildInterpolationScene,
} from './model';
import { cameraAxes, placeCamera, type OrbitPose } from '../shared/orbit-camera';
import { setLinePoints } from '../shared/lines';
import { timelinePlayback } from '../../widgets/playback';
import '../../widgets/widgets.css';
import './interpolation.css';

export const kind = 'webgl';

interface InterpolationState {
  readonly keys: Keys;
  readonly n: number;
  readonly t: number;
  readonly method: Method;
  readonly arc: Arc;
  readonly turning: 'start' | 'end';
  readonly playing: boolean;
}

const METHODS = [
  ['slerp', 'slerp (the same path as the n steps)'],
  ['nlerp', 'nlerp (normalized lerp of q)'],
  ['matrix', 'lerp of the matrix entries'],
  ['euler', `lerp of Euler angles (${EULER_ORDER[0]}, ${EULER_ORDER[1]}, ${EULER_ORDER[2]})`],
] as const;
const ARCS = [
  ['short', 'short: q₁ with q₀·q₁ ≥ 0'],
  ['long', 'long: −q₁, q₀·q₁ < 0'],
] as const;
const TURNING = [
  ['end', 'end orientation q₁'],
  ['start', 'start orientation q₀'],
] as const;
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
const NOSE = V.normalize(NOSE_TIP);
/** A ball that holds every ghost copy, whatever n and the way round: the camera frames it. */
const GHOST_BOUND = GHOST_RADIUS + GHOST_SCALE * AEROPLANE_RADIUS;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = createStore<InterpolationState>({
    keys: PRESETS[0]!.keys,
    n: 6,
    t: 0.5,
    method: 'slerp',
    arc: 'short',
    turning: 'end',
    playing: false, // prettier-ignore
  });
  const model = buildInterpolationScene();
  const camera = new PerspectiveCamera(30, 4 / 3, 0.1, 100);
  applyPose(camera, VIEW);
  const axes = cameraAxes(placeCamera(VIEW));
  const doc = view.frame.ownerDocument;
  describeViewport(
    view,
    'An aeroplane moving between two orientations; small ghost copies show the n equal steps r on the great circle',
    'Drag the picture, or focus it and use the arrows (Shift: 1°), to turn the chosen keyframe. ' +
      '+/− change n, PageUp/PageDown move t, Home/End jump to the ends, Space plays.',
  );
  const legend = readout(view, view.controls, 'ip-legend');
  legend.textContent =
    'Small aeroplanes: grey the start q₀, blue the steps r q₀, r² q₀, …, green the end rⁿ q₀ = q₁. ' +
    'Blue line: the nose on slerp’s great circle; orange line and dots: the chosen method at t = 0, 1/n, …, 1. ' +
    'For any method but slerp, a see-through aeroplane flies slerp at the same t, so the two race.';

  // Presets and which keyframe the drag turns.
  const presets = doc.createElement('div');
  presets.className = 'scene-buttons';
  view.controls.append(presets);
  const playback = timelinePlayback(
    view,
    state,
    (t, dt) => Math.min(1, t + dt / PLAY_SECONDS),
    true,
  );
  const pause = playback.pause;
  for (const p of PRESETS)
    button(view, presets, p.label, () => (pause(), state.set({ keys: p.keys, arc: 'short' }))); // a preset's angle is the short way
  const turning = selectControl(view, view.controls, 'Drag turns', TURNING, (turning) =>
    state.set({ turning }),
  );

  // n and t: sliders with their value beside them.
  const nRange = slider(view, view.controls, {
    label: 'Steps n',
    min: 1,
    max: MAX_STEPS,
    className: 'ip-range',
    onInput: (n) => state.set({ n }),
  });
  const tRange = slider(view, view.controls, {
    label: 'Time t',
    min: 0,
    max: 1000,
    className: 'ip-range',
    onInput: (v) => (pause(), state.set({ t: v / 1000 })),
  });
  const playButton = button(view, view.controls, 'Play', playback.toggle);
  const method = selectControl(view, view.controls, 'Method', METHODS, (m: Method) =>
    state.set({ method: m }),
  );
  const arc = selectControl(view, view.controls, 'Way round', ARCS, (a: Arc) =>
    state.set({ arc: a }),
  );

  const keysOut = readout(view, view.controls);
  const stepOut = readout(view, view.controls);
  const poseOut = readout(view, view.controls);
  const spacingOut = readout(view, view.controls);
  const plotGroup = group(view, view.controls, 'Speed along the way');
  const plot = createInterpolationPlot(view, plotGroup);
  const note = liveNote(view, view.controls);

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

  // Derived drawing data, recomputed only when what it depends on changes.
  let drawn: { keys: Keys; arc: Arc; n: number; method: Method } | undefined;
  let ghosts: ReturnType<typeof ghostPoses> = [];
  let dots: V.Vec3[] = [];
  let plotted: { keys: Keys; arc: Arc } | undefined;
  let lastNote = '';

  const show = (s: InterpolationState) => {
    nRange.show(s.n, `n = ${s.n}`);
    tRange.show(Math.round(s.t * 1000), `t = ${formatNumber(s.t, 2)}`);
    playButton.textContent = s.playing ? 'Pause' : 'Play';
    playButton.setAttribute('aria-pressed', String(s.playing));
    method.show(s.method);
    arc.show(s.arc);
    turning.show(s.turning);
    const label = METHODS.find(([m]) => m === s.method)![1].split(' (')[0]!;
    const words = interpolationReadouts(s.keys, s.arc, s.n, s.t, s.method, label);
    keysOut.textContent = words.keys;
    stepOut.textContent = words.step;
    poseOut.textContent = words.pose;
    spacingOut.textContent = words.spacing;
    if (plotted?.keys !== s.keys || plotted.arc !== s.arc) {
      plot.draw(speeds(s.keys, s.arc));
      plotted = { keys: s.keys, arc: s.arc };
    }
    plot.cursor(s.t);
    const message = methodNote(s.method, s.keys, s.arc);
    if (message !== lastNote) note.textContent = lastNote = message;
    view.frame.dataset.ghosts = String(s.n);
    view.frame.dataset.method = s.method;
    view.frame.dataset.arc = s.arc;
    view.frame.dataset.stepRotation = String(steps(s.keys, s.arc, s.n).stepRotation);
    view.frame.dataset.determinant = String(poseAt(s.method, s.keys, s.arc, s.t).determinant);
  };
  view.watch(state, show);
  show(state.get());

  return {
    scene: model.scene,
    camera,
    update() {
      const s = state.get();
      applyPose(camera, {
        ...VIEW,
        distance: framingDistance(GHOST_BOUND, VIEW.fov, camera.aspect),
      });
      setLinearMap(model.plane, poseAt(s.method, s.keys, s.arc, s.t).m);
      model.slerpPlane.visible = s.method !== 'slerp';
      if (model.slerpPlane.visible)
        setOrientation(model.slerpPlane, poseAt('slerp', s.keys, s.arc, s.t).q!);
      if (
        drawn?.keys !== s.keys ||
        drawn.arc !== s.arc ||
        drawn.n !== s.n ||
        drawn.method !== s.method
      ) {
        setLinePoints(
          model.slerpTrace,
          traceAt('slerp', s.keys, s.arc, NOSE, TRACE_RADIUS, TRACE_SAMPLES),
        );
        setLinePoints(
          model.methodTrace,
          traceAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, TRACE_SAMPLES),
        );
        model.methodTrace.visible = s.method !== 'slerp';
        ghosts = ghostPoses(s.keys, s.arc, s.n);
        dots = traceAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, s.n);
        drawn = { keys: s.keys, arc: s.arc, n: s.n, method: s.method };
      }
      const place = (g: (typeof model.ghosts)[number], q: (typeof ghosts)[number]) => {
        g.visible = true;
        setOrientation(g, q);
        setPosition(g, V.scale(rotateVector(q, NOSE), GHOST_RADIUS));
      };
      model.ghosts.forEach((g, k) => {
        if (k < s.n - 1) place(g, ghosts[k]!);
        else g.visible = false;
      });
      place(model.endGhost, ghosts[s.n - 1]!);
      place(model.startGhost, s.keys.start);
      model.dots.forEach((d, k) => {
        d.visible = k < dots.length;
        if (d.visible) setPosition(d, dots[k]!);
      });
      setPosition(model.current, tracePointAt(s.method, s.keys, s.arc, NOSE, TRACE_RADIUS, s.t));
    },
    dispose() {},
  };
}
