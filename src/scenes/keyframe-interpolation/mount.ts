// Scene "keyframe-interpolation" ("Keyframe Interpolation"): side by side, the Euler angles lerped
// between two keyframes (left) and the quaternion slerp between the same orientations (right), on
// one timeline. The nose and right-wingtip paths are traced on a sphere round each aeroplane; a
// small plot shows the angular speed of both. Logic in -logic.ts, traces in sphere-trace.ts.
import { PerspectiveCamera } from 'three';
import * as controls from '../../widgets/controls';
import { EULER_ORDERS, type EulerOrder } from '../../math/euler';
import * as V from '../../math/vec3';
import { degToRad, formatNumber, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setPosition, applyPose } from '../shared/three-adapter';
import { NOSE_TIP, RIGHT_WINGTIP } from '../shared/aeroplane';
import {
  DURATION_SECONDS,
  PRESETS,
  TO_DEG_PER_S,
  TRACE_SAMPLES,
  advance,
  paths,
  pathNote,
  readoutLines,
  speedData,
  type Keyframes,
  type Paths,
} from './logic';
import { keyframeControls, showKeyframe, timeScrub } from './controls';
import { TRACE_RADIUS, buildKeyframeScene, placeHalf } from './model';
import { createSpeedPlot } from './plot';
import { cameraAxes, placeCamera, type OrbitPose } from '../shared/orbit-camera';
import { tracePath, type PosePath } from '../shared/sphere-trace';
import { timelinePlayback } from '../../widgets/playback';
import '../../widgets/widgets.css';

export const kind = 'webgl';

interface KeyframeState {
  readonly keys: Keyframes;
  /** Time along both paths, 0 to 1. */
  readonly t: number;
  readonly playing: boolean;
  /** Play speed, × real time (the whole path takes DURATION_SECONDS at 1×). */
  readonly speed: number;
  /** What the plot shows. */
  readonly plot: PlotMode;
}
type PlotMode = 'speed' | 'from-start';
const PLOT_MODES = [
  ['speed', 'angular speed'],
  ['from-start', 'turn from the start pose'],
] as const;

/** The fixed view: from the front right, a little above, so the noses and the tops show. */
export const VIEW: OrbitPose = {
  yaw: degToRad(150),
  elevation: degToRad(20),
  distance: 11.2,
  target: V.ZERO3,
  fov: degToRad(28),
};
/** Half the distance between the two aeroplanes' centres. */
const SPACING = 1.8;
const KEY_STEP = 0.05;
const FINE_STEP = 0.01;
const SPEEDS = [
  ['0.25', '0.25×'],
  ['0.5', '0.5×'],
  ['1', '1×'],
  ['2', '2×'],
] as const;
const ORDERS = EULER_ORDERS.map(
  (o) => [o, `${o[0]} then ${o[1]} then ${o[2]} (global axes)`] as const,
);

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<KeyframeState>({
    keys: PRESETS[0]!.keys,
    t: 0.5,
    playing: false,
    speed: 1,
    plot: 'speed',
  });
  const model = buildKeyframeScene(TRACE_SAMPLES + 1);
  const camera = new PerspectiveCamera(28, 4 / 3, 0.1, 100);
  applyPose(camera, VIEW);
  const right = cameraAxes(placeCamera(VIEW)).right;
  setPosition(model.euler.root, V.scale(right, -SPACING)); // Euler on the left of the picture
  setPosition(model.slerp.root, V.scale(right, SPACING));

  controls.caption(view, 'Euler angles, lerped', 'left', 'Euler lerp');
  controls.caption(view, 'Quaternion slerp', 'right', 'Slerp');
  controls.describeViewport(
    view,
    'Two aeroplanes on one timeline: left, Euler angles lerped; right, quaternion slerp; nose and wingtip paths traced on a sphere round each',
    {
      drag: 'Drag the picture sideways to scrub. Red: the nose’s path; green: the right wingtip’s.',
      keys: 'Keys: ←/→ (Shift: small steps), Home/End, Space plays.',
    },
  );

  // At the picture: the shared timeline (play/pause, scrub, speed) and both aeroplanes' numbers at t.
  const playback = timelinePlayback(view, state, (t, dt) => advance(t, dt, state.get().speed));
  const pause = playback.pause;
  const timeline = controls.group(view, view.controls, 'Timeline (both aeroplanes)');
  const buttons = controls.buttonRow(view, timeline);
  const playButton = controls.button(view, buttons, 'Play', playback.toggle);
  playButton.setAttribute('aria-pressed', 'false');
  const scrub = timeScrub(view, timeline, (t) => {
    pause();
    state.set({ t });
  });
  const speedSelect = controls.selectControl(view, timeline, 'Speed', SPEEDS, (v) =>
    state.set({ speed: Number(v) }),
  );
  const eulerLine = controls.readout(view, view.controls);
  const slerpLine = controls.readout(view, view.controls);

  // Folded: the presets, the plot, and the keyframes themselves.
  const more = controls.moreControls(view);
  const presets = controls.buttonRow(view, more);
  for (const p of PRESETS) {
    controls.button(view, presets, p.label, () => {
      pause();
      state.set({ keys: p.keys, t: 0.5 });
    });
  }
  const plotSelect = controls.selectControl(view, more, 'Plot', PLOT_MODES, (plot: PlotMode) =>
    state.set({ plot }),
  );
  const plot = createSpeedPlot(view, more);
  const totals = controls.readout(view, more, 'scene-hint');
  const note = controls.liveNote(view, more);

  // Keyframes: order, then start and end angles (sliders to drag, fields to type).
  const orderSelect = controls.selectControl(view, more, 'Order', ORDERS, (order: EulerOrder) => {
    pause();
    state.set((s) => ({ keys: { ...s.keys, order } }));
  });
  const keyControls = (which: 'start' | 'end', legend: string) =>
    keyframeControls(view, more, which, legend, (axis, d) => {
      pause();
      state.set((s) => ({
        keys: { ...s.keys, [which]: { ...s.keys[which], [axis]: degToRad(d) } },
      }));
    });
  const startControls = keyControls('start', 'Start keyframe (pitch x, yaw y, roll z)');
  const endControls = keyControls('end', 'End keyframe');

  // Input on the picture: drag scrubs, arrows step, Space plays, Home/End jump.
  const scrubBy = (dt: number) => {
    pause();
    state.set((s) => ({ t: Math.min(1, Math.max(0, s.t + dt)) }));
  };
  onDrag(view, { move: (dx, _dy, p) => scrubBy(dx / Math.max(1, p.width)) });
  onArrowKeys(view, ({ dx, shiftKey }) => {
    if (dx !== 0) scrubBy(dx * (shiftKey ? FINE_STEP : KEY_STEP));
  });
  view.listen<KeyboardEvent>(view.viewport, 'keydown', (e) => {
    if (e.key === ' ') {
      e.preventDefault();
      playback.toggle();
    } else if (e.key === 'Home' || e.key === 'End') {
      e.preventDefault();
      pause();
      state.set({ t: e.key === 'Home' ? 0 : 1 });
    }
  });

  // Derived data, recomputed only when the keyframes change.
  let cachedKeys: Keyframes | undefined;
  let cache:
    | {
        p: Paths;
        speeds: ReturnType<typeof speedData>;
        traces: Record<'euler' | 'slerp', Record<'nose' | 'wing', ReturnType<typeof tracePath>>>;
      }
    | undefined;
  const derived = (keys: Keyframes) => {
    if (keys !== cachedKeys || !cache) {
      const p = paths(keys);
      const trace = (path: PosePath) => ({
        nose: tracePath(path, NOSE_TIP, TRACE_RADIUS, TRACE_SAMPLES),
        wing: tracePath(path, RIGHT_WINGTIP, TRACE_RADIUS, TRACE_SAMPLES),
      });
      cache = {
        p,
        speeds: speedData(keys),
        traces: { euler: trace(p.euler), slerp: trace(p.slerp) },
      };
      cachedKeys = keys;
      tracesDirty = true;
    }
    return cache;
  };
  let tracesDirty = true;
  let plotted: { keys: Keyframes; mode: PlotMode } | undefined;
  let lastNote = '';

  const showState = (s: KeyframeState) => {
    const { p, speeds } = derived(s.keys);
    playButton.textContent = s.playing ? 'Pause' : 'Play';
    playButton.setAttribute('aria-pressed', String(s.playing));
    const seconds = (s.t * DURATION_SECONDS) / s.speed;
    scrub.show(
      Math.round(s.t * 1000),
      `t = ${formatNumber(s.t, 2)}`,
      `${formatNumber(s.t * 100, 0)}% of the way, ${formatNumber(seconds, 1)} s at ${s.speed}×`,
    );
    speedSelect.show(String(s.speed) as (typeof SPEEDS)[number][0]);
    orderSelect.show(s.keys.order);
    showKeyframe(startControls, s.keys.start);
    showKeyframe(endControls, s.keys.end);
    plotSelect.show(s.plot);
    if (plotted?.keys !== s.keys || plotted.mode !== s.plot) {
      if (s.plot === 'speed')
        plot.draw(speeds.euler, speeds.slerp, TO_DEG_PER_S, '°/s at 1×', 'angular speed');
      else
        plot.draw(
          speeds.eulerFromStart,
          speeds.slerpFromStart,
          radToDeg(1),
          '°',
          'turn from the start pose',
        );
    }
    if (plotted?.keys !== s.keys) {
      const message = pathNote(s.keys, speeds);
      if (message !== lastNote) note.textContent = lastNote = message;
    }
    plotted = { keys: s.keys, mode: s.plot };
    plot.cursor(s.t);
    const lines = readoutLines(s.keys, s.t, p, speeds);
    eulerLine.textContent = lines.euler;
    slerpLine.textContent = lines.slerp;
    totals.textContent = `Speeds are at 1×; the whole timeline takes ${formatNumber(DURATION_SECONDS / s.speed, 1)} s at ${s.speed}×.`;
    view.frame.dataset.t = formatNumber(s.t, 3);
    view.frame.dataset.playing = String(s.playing);
  };
  view.watch(state, showState);

  return {
    scene: model.scene,
    camera,
    update() {
      const s = state.get();
      const { p, traces } = derived(s.keys);
      applyPose(camera, VIEW);
      placeHalf(model.euler, p.euler, traces.euler, s.t, tracesDirty);
      placeHalf(model.slerp, p.slerp, traces.slerp, s.t, tracesDirty);
      tracesDirty = false;
    },
    dispose() {},
  };
}
