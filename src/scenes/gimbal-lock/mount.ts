// Scene "gimbal-lock" ("Euler Angles"): an aeroplane in a three-ring gimbal, set by yaw, pitch and
// roll, and beside it its quaternion twin, the same orientation held as q. At pitch ±90° the outer
// and middle rings lie in one plane and light up, and yaw and roll turn the aeroplane about the same
// axis; the twin still turns about the axis the rig has lost, and the rig follows it by a jump.
// Orientations come from src/math (logic.ts for the rig, twin.ts for the twin).
import { PerspectiveCamera } from 'three';
import { fromAxisRotationAngle } from '../../math/action';
import { screenToBallInCircle } from '../../math/arcball';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { slider } from '../../widgets/slider';
import {
  button,
  describeViewport,
  liveNote,
  pictureReadouts,
  readout,
  buttonRow,
} from '../../widgets/controls';
import { degToRad, formatDegrees, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { createLabels } from '../shared/shapes';
import { applyPose, setOrientation } from '../shared/three-adapter';
import {
  CAMERA,
  POSE,
  RIG_LABEL_AT,
  TWIN_CENTRE,
  TWIN_LABEL_AT,
  onTwinSide,
  twinBall,
} from './layout';
import { COLORS, buildGimbal } from './model';
import {
  LOST_TURN_SECONDS,
  agrees,
  arcballTwin,
  followStep,
  followText,
  hasJump,
  lostAxis,
  lostTurnAt,
  quatOfAngles,
  shownLostAxis,
  twinForAngles,
  type FollowRecord,
  type TwinState,
} from './twin';
import '../shared/labels.css';
import './gimbal-lock.css';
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
/** How far the lost axis is drawn either side of the twin's centre (world units). */
const AXIS_HALF = 1.8;
/** What the follow line says before the twin has been turned. */
const FOLLOW_HINT =
  'Drag the aeroplane on the right to turn q itself: the rig follows with q’s angles.';

const clampDeg = (deg: number, [lo, hi]: readonly [number, number]) =>
  Math.min(hi, Math.max(lo, deg));
/** Wraps degrees into (−180, 180] for the yaw and roll sliders. */
const wrapDeg = (deg: number) => deg - 360 * Math.ceil((deg - 180) / 360);

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  // The rig's angles (the first store: presenter mode patches its pitch), then the twin's q.
  const state = view.keep<GimbalAngles>(START);
  const twin = view.keep<TwinState>({ q: quatOfAngles(START), follow: null });
  const model = buildGimbal();
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 100);
  applyPose(camera, POSE);
  const labels = createLabels(view.viewport, 'gimbal-labels');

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
  button(view, buttons, 'Turn about the lost axis', () => {
    stop();
    const from = twin.get().q;
    const axis = lostAxis(state.get());
    const duration = view.reducedMotion ? 0 : LOST_TURN_SECONDS;
    let elapsed = 0;
    let continues = false;
    animation.play((dt) => {
      elapsed += dt;
      const { q, done } = lostTurnAt(from, axis, elapsed, duration);
      if (turnTwin(q, 'turn', continues)) continues = true;
      twin.flush();
      state.flush(); // this frame draws the new q and angles
      return !done;
    });
  });
  button(view, buttons, 'Reset', () => {
    stop();
    state.set(START);
  });
  const note = liveNote(view, view.controls);
  const follow = readout(view, view.controls, 'scene-readout gimbal-follow');
  // The angles and q, on the picture: what the reader watches while turning either side.
  const onPicture = pictureReadouts(view);
  const angles = readout(view, onPicture);
  const quaternion = readout(view, onPicture);
  describeViewport(
    view,
    'Aeroplane in a three-ring gimbal (the Euler rig, left) and its quaternion twin (right): one orientation, held as three angles and as q',
    {
      drag: 'Drag the rig: left–right turns yaw, up–down turns pitch. Drag the aeroplane on the right to turn q itself, like an arcball.',
      keys: 'Or focus the picture: ←/→ yaw, ↑/↓ pitch, Shift+←/→ roll, Shift+↑/↓ turns q about the lost axis (Alt for 1° steps).',
    },
  );

  // The twin follows the rig: when the angles change to another orientation, q becomes theirs (the
  // sign nearest q so far). The twin's own turns set both, so they agree and nothing is undone.
  view.watch(state, (a) => {
    const t = twin.get();
    if (!agrees(t.q, a)) twin.set({ q: twinForAngles(a, t.q), follow: null });
  });
  /** Turns the twin to q; the rig takes q's angles. False when q did not move. */
  const turnTwin = (q: Quat, by: FollowRecord['by'], continues: boolean): boolean => {
    const r = followStep(state.get(), twin.get(), q, by, continues);
    if (!r) return false;
    twin.set(r.twin);
    state.set(r.angles);
    return true;
  };

  // Input changes state only; drawing follows from the state (view.watch invalidates).
  const nudge = (key: keyof GimbalAngles, deltaDeg: number) => {
    stop();
    state.set((s) => {
      const deg = radToDeg(s[key]) + deltaDeg;
      return { [key]: degToRad(key === 'pitch' ? clampDeg(deg, RANGES_DEG.pitch) : wrapDeg(deg)) };
    });
  };
  // A drag on the rig's side turns yaw and pitch; on the twin's side it is an arcball drag on q.
  let arc: { u: Vec3; start: Quat; moved: boolean } | undefined;
  const ballPoint = (x: number, y: number, width: number, height: number): Vec3 => {
    const b = twinBall(width, height);
    return screenToBallInCircle(x, y, b.cx, b.cy, b.r);
  };
  onDrag(view, {
    start(p) {
      stop();
      arc = onTwinSide(p.x, p.width, p.height)
        ? { u: ballPoint(p.x, p.y, p.width, p.height), start: twin.get().q, moved: false }
        : undefined;
    },
    move(dx, dy, p) {
      if (!arc) {
        nudge('yaw', dx * DRAG_DEG_PER_PX);
        nudge('pitch', -dy * DRAG_DEG_PER_PX);
        return;
      }
      const v = ballPoint(p.x, p.y, p.width, p.height);
      if (turnTwin(arcballTwin(arc.start, arc.u, v, CAMERA.orientation), 'drag', arc.moved))
        arc.moved = true;
    },
    end() {
      arc = undefined;
    },
  });
  onArrowKeys(view, ({ dx, dy, shiftKey, altKey }) => {
    const step = altKey ? FINE_STEP_DEG : KEY_STEP_DEG;
    if (dx !== 0) nudge(shiftKey ? 'roll' : 'yaw', dx * step);
    if (dy !== 0 && shiftKey) {
      stop();
      const turn = fromAxisRotationAngle(lostAxis(state.get()), degToRad(dy * step));
      turnTwin(Q.multiply(turn, twin.get().q), 'key', false);
    } else if (dy !== 0) nudge('pitch', dy * step);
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
    showQuat();
  };
  // q is the twin's; written with the rig's product, and its sign when it is the other one of ±q.
  const showQuat = () => {
    const q = twin.get().q;
    const same = Q.dot(q, quatOfAngles(state.get())) >= 0;
    quaternion.textContent = `q = ${same ? '' : '−'}q_yaw·q_pitch·q_roll = ${formatQuat(q, 4)}`;
  };
  const showTwin = (t: TwinState) => {
    const jumped = t.follow !== null && hasJump(t.follow);
    follow.textContent = t.follow ? followText(t.follow) : FOLLOW_HINT;
    follow.classList.toggle('has-jump', jumped);
    angles.classList.toggle('has-jump', jumped);
    view.frame.dataset.rigJumped = String(jumped);
    showQuat();
  };
  view.watch(state, showState);
  view.watch(twin, showTwin);

  // The two names on the picture, and the lost axis's when it is drawn.
  labels.label('rig', 'Euler rig (yaw, pitch, roll)', 'lbl-axis');
  labels.label('twin', 'Quaternion q', 'lbl-w');
  const axisLabel = labels.label('axis', 'lost axis', 'lbl-lost');
  const placeLabels = (axisTip: Vec3 | null) => {
    const width = view.viewport.clientWidth;
    const height = view.viewport.clientHeight;
    labels.place('rig', RIG_LABEL_AT, POSE, width, height);
    labels.place('twin', TWIN_LABEL_AT, POSE, width, height);
    if (axisTip) labels.place('axis', axisTip, POSE, width, height, 0, -12);
    axisLabel.hidden = axisTip === null;
  };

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
      const t = twin.get();
      setOrientation(model.twin, t.q);
      const axis = shownLostAxis(a, t.follow);
      const half = axis ? V.scale(axis, AXIS_HALF) : V.ZERO3;
      model.lostAxis.set(V.subtract(TWIN_CENTRE, half), V.add(TWIN_CENTRE, half));
      placeLabels(axis ? V.add(TWIN_CENTRE, V.scale(half, 1.08)) : null);
    },
    dispose() {
      stop(); // the graph, listeners and the store subscription are freed by the host
      labels.element.remove();
    },
  };
}
