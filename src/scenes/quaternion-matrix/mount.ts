// Scene "quaternion-matrix" ("Quaternion to Matrix" … "Rot. Matrix to Quaternion"): drag to turn an
// aeroplane; L(q), R(q⁻¹) and their product update live, each entry showing its formula on hover or
// focus. The rotation matrix is turned back into q twice, side by side: by the corrected trace
// formula (ERRATA #6) and by the robust method. A slider moves the rotation toward 180° (w → 0) and a
// plot shows the trace formula's error growing there while the robust method's stays flat.
import { PerspectiveCamera } from 'three';
import { button, buttonRow, describeViewport, moreControls, readout } from '../../widgets/controls';
import { slider } from '../../widgets/slider';
import { litScene } from '../shared/lights';
import { fromAxisRotationAngle } from '../../math/action';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import { degToRad, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { setOrientation, applyPose } from '../shared/three-adapter';
import { buildAeroplane } from '../shared/aeroplane';
import type { OrbitPose } from '../shared/orbit-camera';
import { buildArrow } from '../shared/shapes';
import {
  K_MAX,
  axisOf,
  closenessOf,
  closenessText,
  formatW,
  cornerOf,
  errorSeries,
  errorUpToSign,
  fullAction,
  quatNear180,
  robustRecovery,
  traceRecovery,
  type ErrorSample,
  type Recovery,
} from './logic';
import { buildMatrices, buildPlot, recoveryBox } from './readouts';
import './quaternion-matrix.css';

export const kind = 'webgl';

const START: Quat = fromAxisRotationAngle(V.normalize(V.vec3(1, 2, 2)), degToRad(60));
const POSE: OrbitPose = {
  yaw: degToRad(30),
  elevation: degToRad(20),
  distance: 4.6,
  target: V.ZERO3,
  fov: degToRad(34),
};
const DRAG_RAD_PER_PX = degToRad(0.5);
const KEY_STEP = degToRad(5);
const PLOT_SAMPLES = 90;

/** 180° − the rotation angle of ±q, in degrees, accurate near 180° (2·atan2(|w|, |v|)). */
/** A small or large number in scientific notation with a true minus sign ("5.6e−17"). */
const sci = (x: number) => x.toExponential(1).replace(/-/g, '−');

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<{ q: Quat }>({ q: START });
  const scene = litScene({ x: -3, y: 6, z: 4 }, 1.5);
  const plane = buildAeroplane();
  const axisArrow = buildArrow(0x1f4fd1, 0.02);
  scene.add(plane, axisArrow.group);
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, POSE);

  describeViewport(view, 'An aeroplane turned by q; the blue arrow is q’s axis', {
    drag: 'Drag the picture to turn the aeroplane.',
    keys: 'Or focus it: arrow keys, 5° a press.',
  });
  // At the picture: the slider toward 180° with the rotation angle under it, q and the two
  // recoveries; the matrices and the error plot wait in the fold.
  const toward = slider(view, view.controls, {
    label: 'Toward 180°',
    min: 0,
    max: K_MAX,
    step: 0.1,
    onInput: (k) => state.set((s) => ({ q: quatNear180(axisOf(s.q), k) })),
  });
  const towardLine = readout(view, view.controls);
  const buttons = buttonRow(view);
  button(view, buttons, 'Reset', () => state.set({ q: START }));
  const qLine = readout(view, view.controls);
  const recoveries = view.frame.ownerDocument.createElement('div');
  recoveries.className = 'qm-recoveries';
  view.controls.append(recoveries);
  const trace = recoveryBox(recoveries, 'Trace formula, corrected (÷ 4w)', 'trace');
  const robust = recoveryBox(recoveries, 'Robust: largest of 4w², 4x², 4y², 4z²', 'robust');
  const more = moreControls(view);
  const matrices = buildMatrices(view, more, () => state.get().q);
  const plot = buildPlot(more);

  const turn = (dYaw: number, dPitch: number) =>
    state.set((s) => ({
      q: Q.normalize(
        Q.multiply(
          Q.multiply(
            fromAxisRotationAngle(V.Y_AXIS, dYaw),
            fromAxisRotationAngle(V.X_AXIS, dPitch),
          ),
          s.q,
        ),
      ),
    }));
  onDrag(view, { move: (dx, dy) => turn(dx * DRAG_RAD_PER_PX, dy * DRAG_RAD_PER_PX) });
  onArrowKeys(view, ({ dx, dy }) => turn(dx * KEY_STEP, -dy * KEY_STEP));

  const writeRecovery = (box: { lines: HTMLElement }, r: Recovery, q: Quat) => {
    const doc = view.frame.ownerDocument;
    const lines = r.ok
      ? [`q = ${formatQuat(r.q, 6)}`, `error vs q (up to sign): ${sci(errorUpToSign(r.q, q))}`]
      : [r.message];
    box.lines.replaceChildren(
      ...lines.map((text) => {
        const p = doc.createElement('p');
        p.textContent = text;
        if (!r.ok) p.className = 'qm-refused';
        return p;
      }),
    );
  };

  let plotted: { axis: V.Vec3; samples: ErrorSample[] } | undefined;
  const show = ({ q }: { q: Quat }) => {
    const k = closenessOf(q);
    toward.show(Math.round(k * 10) / 10, `w = ${formatW(q.w)}`);
    towardLine.textContent = closenessText(q);
    qLine.textContent = `q = ${formatQuat(q, 4)}`;
    const ms = fullAction(q);
    matrices.show(ms);
    const m = cornerOf(ms.LR);
    writeRecovery(trace, traceRecovery(m), q);
    writeRecovery(robust, robustRecovery(m), q);
    const axis = axisOf(q);
    if (!plotted || !V.vecEquals(plotted.axis, axis, 1e-9))
      plotted = { axis, samples: errorSeries(axis, PLOT_SAMPLES) };
    plot.show(plotted.samples, k);
    view.frame.dataset.q = JSON.stringify([q.w, q.x, q.y, q.z]);
  };
  view.watch(state, show);

  return {
    scene,
    camera,
    update() {
      const q = state.get().q;
      setOrientation(plane, q);
      const axis = axisOf(q);
      axisArrow.set(V.scale(axis, -1.6), V.scale(axis, 1.6));
    },
    dispose() {},
  };
}
