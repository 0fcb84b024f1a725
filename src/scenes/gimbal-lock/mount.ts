// Scene "gimbal-lock" ("Euler Angles"): an aeroplane in a three-ring gimbal, set by yaw, pitch and
// roll. At pitch ±90° the outer and middle rings lie in one plane and light up, and yaw and roll turn
// the aeroplane about the same axis. Orientations come from src/math (gimbal-lock-logic.ts).
import { PerspectiveCamera } from 'three';
import { slider } from '../../widgets/slider';
import { button, describeViewport, liveNote, readout, buttonRow } from '../../widgets/controls';
import { degToRad, formatDegrees, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation } from '../shared/three-adapter';
import { COLORS, buildGimbal } from './model';
import {
  LOCK_ANIMATION_SECONDS,
  RANGES_DEG,
  lockAnimationAt,
  lockMessage,
  lockState,
  ringOrientations,
  type GimbalAngles,
} from './logic';

export const kind = 'webgl';

/** Where the scene starts: turned a little, so all three rings are seen apart. */
export const START: GimbalAngles = { yaw: degToRad(30), pitch: degToRad(20), roll: degToRad(15) };

/** Degrees per keyboard step (Shift: fine steps) and per dragged CSS pixel. */
const KEY_STEP_DEG = 5;
const FINE_STEP_DEG = 1;
const DRAG_DEG_PER_PX = 0.5;

const clampDeg = (deg: number, [lo, hi]: readonly [number, number]) =>
  Math.min(hi, Math.max(lo, deg));
/** Wraps degrees into (−180, 180] for the yaw and roll sliders. */
const wrapDeg = (deg: number) => deg - 360 * Math.ceil((deg - 180) / 360);

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<GimbalAngles>(START);
  const model = buildGimbal();
  const camera = new PerspectiveCamera(28, 4 / 3, 0.1, 100);
  camera.position.set(5.4, 7.2, -7.6); // front-right, above: the nose, the top and both wings show
  camera.lookAt(0, -0.1, 0); // camera placement only; nothing shown is computed by three.js

  // Controls: three angles, each a slider and a typed field, in degrees.
  const setDeg = (key: keyof GimbalAngles, deg: number) => state.set({ [key]: degToRad(deg) });
  const angleSlider = (key: keyof GimbalAngles, label: string) =>
    slider(view, view.controls, {
      beside: 'degrees',
      label,
      min: RANGES_DEG[key][0],
      max: RANGES_DEG[key][1],
      onInput: (d) => setDeg(key, d),
    });
  const controls = {
    yaw: angleSlider('yaw', 'Yaw'),
    pitch: angleSlider('pitch', 'Pitch'),
    roll: angleSlider('roll', 'Roll'),
  };
  const buttons = buttonRow(view);
  const animation = animationSlot(view);
  const stop = animation.stop;
  button(view, buttons, 'Play into gimbal lock', () => {
    stop();
    const from = state.get();
    const duration = view.reducedMotion ? 0 : LOCK_ANIMATION_SECONDS;
    let elapsed = 0;
    animation.play((dt) => {
      elapsed += dt;
      const { angles, done } = lockAnimationAt(from, elapsed, duration);
      state.set(angles);
      state.flush(); // this frame draws the new angles
      return !done;
    });
  });
  button(view, buttons, 'Reset', () => {
    stop();
    state.set(START);
  });
  const note = liveNote(view, view.controls);
  const angles = readout(view, view.controls);
  const quaternion = readout(view, view.controls);
  describeViewport(view, 'Aeroplane in a three-ring gimbal', {
    drag: 'Drag the picture: left–right turns yaw, up–down turns pitch.',
    keys: 'Or focus it and use the arrow keys: ←/→ yaw, ↑/↓ pitch, Shift+←/→ roll (Alt for 1° steps).',
  });

  // Input changes state only; drawing follows from the state (view.watch invalidates).
  const nudge = (key: keyof GimbalAngles, deltaDeg: number) => {
    stop();
    state.set((s) => {
      const deg = radToDeg(s[key]) + deltaDeg;
      return { [key]: degToRad(key === 'pitch' ? clampDeg(deg, RANGES_DEG.pitch) : wrapDeg(deg)) };
    });
  };
  onDrag(view, {
    move(dx, dy) {
      nudge('yaw', dx * DRAG_DEG_PER_PX);
      nudge('pitch', -dy * DRAG_DEG_PER_PX);
    },
  });
  onArrowKeys(view, ({ dx, dy, shiftKey, altKey }) => {
    const step = altKey ? FINE_STEP_DEG : KEY_STEP_DEG;
    if (dx !== 0) nudge(shiftKey ? 'roll' : 'yaw', dx * step);
    if (dy !== 0) nudge('pitch', dy * step);
  });

  // The state shown in the DOM: sliders, fields, message, numbers.
  let lastMessage = '';
  const showState = (a: GimbalAngles) => {
    controls.yaw.show(Math.round(radToDeg(a.yaw) * 10) / 10);
    controls.pitch.show(Math.round(radToDeg(a.pitch) * 10) / 10);
    controls.roll.show(Math.round(radToDeg(a.roll) * 10) / 10);
    const message = lockMessage(a);
    if (message !== lastMessage) note.textContent = lastMessage = message;
    const locked = lockState(a).locked;
    view.frame.dataset.gimbalLock = String(locked);
    note.classList.toggle('scene-note-alert', locked);
    angles.textContent = `yaw ${formatDegrees(a.yaw)}  pitch ${formatDegrees(a.pitch)}  roll ${formatDegrees(a.roll)}`;
    const q = ringOrientations(a).rollRing;
    quaternion.textContent = `q = q_yaw·q_pitch·q_roll = ${formatQuat(q, 4)}`;
  };
  view.watch(state, showState);

  return {
    scene: model.scene,
    camera,
    update() {
      const a = state.get();
      const rings = ringOrientations(a);
      setOrientation(model.yawGroup, rings.yawRing);
      setOrientation(model.pitchGroup, rings.pitchRing);
      setOrientation(model.rollGroup, rings.rollRing);
      const { locked, coplanarRings } = lockState(a);
      const lit = (ring: 'yaw' | 'pitch') => coplanarRings.includes(ring);
      model.yawRing.color.setHex(lit('yaw') ? COLORS.locked : COLORS.yaw);
      model.pitchRing.color.setHex(lit('pitch') ? COLORS.locked : COLORS.pitch);
      model.yawRing.emissive.setHex(lit('yaw') ? COLORS.lockedEmissive : 0x000000);
      model.pitchRing.emissive.setHex(lit('pitch') ? COLORS.lockedEmissive : 0x000000);
      for (const m of [model.yawAxle, model.rollAxle])
        m.emissive.setHex(locked ? COLORS.lockedEmissive : 0x000000);
    },
    dispose() {
      stop(); // the graph, listeners and the store subscription are freed by the host
    },
  };
}
