// Scene "cardan-orders" ("Cardan Angles", "Cardan Interpolation"): two ghost aeroplanes, A (see-
// through) and B (orange outline), each set by a triple of angles turned in an order the reader
// picks. They overlap exactly when the triples give the same orientation; the readouts show both
// rotation matrices and both quaternions, equal up to sign when they overlap. Logic: -logic.ts.
import { PerspectiveCamera } from 'three';
import { slider, type Slider } from '../../widgets/slider';
import * as controls from '../../widgets/controls';
import { formatMatrix } from '../shared/matrix-text';
import { EULER_ORDERS, type EulerFrame, type EulerOrder } from '../../math/euler';
import { wrapAngle } from '../../math/angles';
import { degToRad, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation, applyPose } from '../shared/three-adapter';
import {
  PRESETS,
  compare,
  comparisonMessage,
  orderNote,
  type CardanState,
  type Ghost,
  type Triple,
} from './logic';
import { OUTLINE_COLOR, buildCardan } from './model';
import { orbitBy, type OrbitPose } from '../shared/orbit-camera';
import '../../widgets/widgets.css';

export const kind = 'webgl';

/** The view: from the nose's side, right and a little above (the reader turns it by dragging). */
export const START_VIEW: OrbitPose = {
  yaw: degToRad(145),
  elevation: degToRad(24),
  distance: 6.4,
  target: { x: 0, y: 0, z: 0 },
  fov: degToRad(30),
};
/** Degrees the view turns per dragged CSS pixel and per arrow key (Shift: fine). */
const DRAG_DEG_PER_PX = 0.4;
const KEY_STEP_DEG = 10;
const FINE_STEP_DEG = 2;

const FRAMES: readonly (readonly [EulerFrame, string])[] = [
  ['extrinsic', 'fixed world axes (extrinsic)'],
  ['intrinsic', 'turned body axes (intrinsic)'],
];
const ORDERS = EULER_ORDERS.map((o) => [o, `${o[0]} then ${o[1]} then ${o[2]}`] as const);
const round1 = (radians: number) => Math.round(radToDeg(radians) * 10) / 10;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<CardanState>(PRESETS[0]!.state);
  const camera = view.keep<{ pose: OrbitPose }>({ pose: START_VIEW });
  const model = buildCardan();
  const cam = new PerspectiveCamera(30, 4 / 3, 0.1, 100);
  const doc = view.frame.ownerDocument;

  controls.describeViewport(
    view,
    'Two ghost aeroplanes, A see-through and B an orange outline, on the x (red), y (green) and z (blue) axes',
    {
      drag: 'Drag the picture to look from another side.',
      keys: 'Or use the arrow keys (Shift: small steps).',
    },
  );

  // At the picture: the presets, whether A and B overlap, and both quaternions. The rest is folded.
  const presets = controls.buttonRow(view);
  for (const p of PRESETS) controls.button(view, presets, p.label, () => state.set(p.state));
  const note = controls.liveNote(view, view.controls);
  const quats = controls.readout(view, view.controls, 'scene-readout scene-lines');
  const more = controls.moreControls(view);

  const frameSelect = controls.selectControl(view, more, 'Axes', FRAMES, (frame) =>
    state.set({ frame }),
  );

  // One group per ghost: its order and its three angles.
  type Key = 'a' | 'b';
  const ghostControls = (key: Key, legend: string) => {
    const fs = controls.group(view, more, legend);
    const order = controls.selectControl(view, fs, 'Order', ORDERS, (o: EulerOrder) =>
      state.set((s) => ({ [key]: { ...s[key], order: o } })),
    );
    const setAngle = (name: keyof Triple, d: number) =>
      state.set((s) => ({
        [key]: { ...s[key], angles: { ...s[key].angles, [name]: degToRad(d) } },
      }));
    const angle = (name: keyof Triple, label: string): Slider =>
      slider(view, fs, {
        beside: 'degrees',
        label: `${label} ${key.toUpperCase()}`,
        min: -180,
        max: 180,
        onInput: (d) => setAngle(name, d),
      });
    return {
      order,
      pitch: angle('pitch', 'Pitch'),
      yaw: angle('yaw', 'Yaw'),
      roll: angle('roll', 'Roll'),
    };
  };
  const controlsA = ghostControls('a', 'A: see-through aeroplane');
  const controlsB = ghostControls('b', 'B: orange outline');
  const swatch = doc.createElement('span');
  swatch.className = 'scene-swatch';
  swatch.style.background = `#${OUTLINE_COLOR.toString(16).padStart(6, '0')}`;
  controlsB.order.element.parentElement?.querySelector('legend')?.prepend(swatch);

  const orderNotes = controls.readout(view, more, 'scene-hint');
  const matrices = controls.readout(view, more, 'scene-readout scene-matrix');

  const nudgeView = (dYawDeg: number, dElevDeg: number) =>
    camera.set((c) => ({ pose: orbitBy(c.pose, degToRad(dYawDeg), degToRad(dElevDeg)) }));
  onDrag(view, { move: (dx, dy) => nudgeView(-dx * DRAG_DEG_PER_PX, dy * DRAG_DEG_PER_PX) });
  onArrowKeys(view, ({ dx, dy, shiftKey }) => {
    const step = shiftKey ? FINE_STEP_DEG : KEY_STEP_DEG;
    nudgeView(-dx * step, -dy * step);
  });
  view.watch(camera);

  const showGhost = (c: ReturnType<typeof ghostControls>, g: Ghost) => {
    c.order.show(g.order);
    c.pitch.show(round1(wrapAngle(g.angles.pitch)));
    c.yaw.show(round1(wrapAngle(g.angles.yaw)));
    c.roll.show(round1(wrapAngle(g.angles.roll)));
  };
  let lastMessage = '';
  const showState = (s: CardanState) => {
    frameSelect.show(s.frame);
    showGhost(controlsA, s.a);
    showGhost(controlsB, s.b);
    const c = compare(s);
    const message = comparisonMessage(s, c);
    if (message !== lastMessage) note.textContent = lastMessage = message;
    note.classList.toggle('scene-note-alert', c.overlap);
    view.frame.dataset.overlap = String(c.overlap);
    view.frame.dataset.relation = c.relation;
    orderNotes.textContent = `${orderNote('A', s.a.angles, s.frame)} ${orderNote('B', s.b.angles, s.frame)}`;
    matrices.textContent = `${formatMatrix('M_A', c.ma)}\n${formatMatrix('M_B', c.mb)}`;
    // How they relate (equal, up to sign, different) is the note's, just above.
    quats.textContent = `q_A = ${formatQuat(c.qa, 3)}\nq_B = ${formatQuat(c.qb, 3)}`;
  };
  view.watch(state, showState);

  return {
    scene: model.scene,
    camera: cam,
    update() {
      const c = compare(state.get());
      setOrientation(model.ghostA, c.qa);
      setOrientation(model.ghostB, c.qb);
      applyPose(cam, camera.get().pose);
    },
    dispose() {
      // Everything else (graph, listeners, store subscriptions) is freed by the host.
    },
  };
}
