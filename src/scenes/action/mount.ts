// Scene "action" ("Action of a Quaternion" … "Interpretation"): drag the axis v, set the lecture's θ;
// the scene builds q = (cos θ, v sin θ) and draws p, its image q p q⁻¹, the arc between them labelled
// 2θ (measured), and the proof's picture: p split along v and across it (w), the basis (v, ŵ, n̂), and
// w turned by 2θ in the (ŵ, n̂) plane. Stepping through the proof panels highlights the matching part.
import { PerspectiveCamera } from 'three';
import { slider } from '../../widgets/slider';
import { describeViewport, readout } from '../../widgets/controls';
import { applyPose } from '../shared/three-adapter';
import * as V from '../../math/vec3';
import {
  degToRad,
  formatDegrees,
  formatQuat,
  formatVec3,
  orderedParts,
  radToDeg,
} from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import {
  actionPicture,
  axisFromAngles,
  moveAxis,
  partForStep,
  PART_NAMES,
  turnArc,
  type ActionPart,
  type AxisAngles,
} from './logic';
import { buildActionModel, HIGHLIGHT, type ActionModel } from './model';
import type { OrbitPose } from '../shared/orbit-camera';
import { createLabels } from '../shared/shapes';
import '../shared/labels.css';
import './action.css';

export const kind = 'webgl';

interface ActionState {
  axis: AxisAngles;
  halfAngle: number;
  highlight: ActionPart | undefined;
  /** The panel and step that set the highlight, for the caption. */
  source: string;
}

/** The point that turns (fixed): off the axis for the start pose, so every part shows. */
export const P = V.vec3(1.05, 0.25, 0.55);
const START: ActionState = {
  axis: { lon: degToRad(-60), lat: degToRad(55) },
  halfAngle: degToRad(45),
  highlight: undefined,
  source: '',
};
const POSE: OrbitPose = {
  yaw: degToRad(28),
  elevation: degToRad(18),
  distance: 4.7,
  target: V.vec3(0, 0.1, 0),
  fov: degToRad(34),
};
const DRAG_RAD_PER_PX = degToRad(0.5);
const KEY_STEP = degToRad(5);
const FINE_STEP = degToRad(1);

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const state = view.keep<ActionState>(START);
  const model: ActionModel = buildActionModel();
  const camera = new PerspectiveCamera(radToDeg(POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, POSE);
  const labels = createLabels(view.viewport, 'action-labels');

  describeViewport(view, 'The axis v, the point p and its image p′ = q p q⁻¹', {
    drag: 'Drag the picture to move the axis v. The θ slider sets q = (cos θ, v sin θ).',
    keys: 'Or focus it and use the arrow keys: ←/→ turn v about the vertical, ↑/↓ tilt it (Alt: 1° steps).',
  });
  const theta = slider(view, view.controls, {
    beside: 'degrees',
    label: 'θ (half the turn)',
    min: 0,
    max: 180,
    step: 0.5,
    onInput: (d) => state.set({ halfAngle: degToRad(d) }),
  });
  const turnLine = readout(view, view.controls, 'scene-readout action-turn');
  theta.element.after(turnLine); // right next to the slider: θ and the measured 2θ side by side
  const qLine = readout(view, view.controls);
  const pointsLine = readout(view, view.controls);
  const splitLine = readout(view, view.controls);
  const caption = readout(view, view.controls, 'scene-note action-caption');
  caption.setAttribute('aria-live', 'polite');

  onDrag(view, {
    move: (dx, dy) =>
      state.set((s) => ({ axis: moveAxis(s.axis, dx * DRAG_RAD_PER_PX, -dy * DRAG_RAD_PER_PX) })),
  });
  onArrowKeys(view, ({ dx, dy, altKey }) => {
    const step = altKey ? FINE_STEP : KEY_STEP;
    state.set((s) => ({ axis: moveAxis(s.axis, dx * step, dy * step) }));
  });

  // Link to the proof: the stepper dispatches 'stepchange' { derivation, step, stepId } and leaves
  // the last one on <html data-last-step> (src/ui/stepper.ts): a step taken while this scene was
  // released (the panels sit screens below it) shows when it mounts again.
  const follow = (step: { derivation: string; stepId?: string; step: number }) => {
    const part = partForStep(step.derivation, step.stepId);
    if (part) state.set({ highlight: part, source: `${step.derivation}, step ${step.step + 1}` });
  };
  const last = view.frame.ownerDocument.documentElement.dataset.lastStep;
  if (last) follow(JSON.parse(last) as Parameters<typeof follow>[0]);
  view.listen<CustomEvent<Parameters<typeof follow>[0]>>(
    view.frame.ownerDocument,
    'stepchange',
    (e) => follow(e.detail),
  );

  const show = (s: ActionState) => {
    const pic = actionPicture(axisFromAngles(s.axis), s.halfAngle, P);
    theta.show(Math.round(radToDeg(s.halfAngle) * 10) / 10);
    turnLine.textContent = `θ = ${formatDegrees(s.halfAngle)}  →  p turns by 2θ = ${formatDegrees(pic.measuredTurn)} (measured from w to w′)`;
    qLine.textContent = `v = ${formatVec3(pic.axis)}   q = ${orderedParts('cos θ', 'v sin θ')} = ${formatQuat(pic.q, 3)}`;
    pointsLine.textContent = `p = ${formatVec3(P)}   p′ = q p q⁻¹ = ${formatVec3(pic.image)}`;
    splitLine.textContent = `along v: (p·v)v = ${formatVec3(pic.along)} (stays)   across: w = ${formatVec3(pic.perpendicular)}, |w′| − |w| = ${Math.abs(pic.lengthChange) < 5e-13 ? '0' : pic.lengthChange.toExponential(1)}`;
    caption.textContent = s.highlight
      ? `Highlighted (${s.source}): ${PART_NAMES[s.highlight]}.`
      : 'Step through the Lemma, Theorem and basis panels below: the part of the picture each step is about lights up.';
    view.frame.dataset.turnDeg = String(radToDeg(pic.measuredTurn));
    view.frame.dataset.halfAngleDeg = String(radToDeg(s.halfAngle));
    view.frame.dataset.highlight = s.highlight ?? '';
  };
  view.watch(state, show);

  const paint = (part: ActionPart | undefined) => {
    for (const [p, mats] of model.parts) {
      for (const { material, color } of mats) material.color.setHex(p === part ? HIGHLIGHT : color);
    }
  };

  return {
    scene: model.scene,
    camera,
    update() {
      const s = state.get();
      const pic = actionPicture(axisFromAngles(s.axis), s.halfAngle, P);
      const r = V.length(pic.perpendicular);
      model.place(pic, turnArc(pic, pic.measuredTurn, r), turnArc(pic, 2 * Math.PI, r));
      paint(s.highlight);
      const width = view.viewport.clientWidth;
      const height = view.viewport.clientHeight;
      const hl = (...parts: ActionPart[]) =>
        s.highlight !== undefined && parts.includes(s.highlight) ? 'is-highlighted' : '';
      const put = (key: string, text: string, at: V.Vec3, cls: string, dx = 0, dy = 0) => {
        labels.label(key, text, cls);
        labels.place(key, at, POSE, width, height, dx, dy);
      };
      put('v', 'v', V.scale(pic.axis, 1.75), `lbl-axis ${hl('axis')}`);
      // p and p′ are the picture of both 'points' and 'sandwich' (model.ts colours the same dots).
      put('p', 'p', P, `lbl-p ${hl('points', 'sandwich')}`, 12, -12);
      put('p2', 'p′', pic.image, `lbl-image ${hl('points', 'sandwich')}`, 12, -12);
      put(
        'w',
        'w',
        V.add(pic.along, V.scale(pic.perpendicular, 0.55)),
        `lbl-w ${hl('perpendicular')}`,
        0,
        -12,
      );
      put(
        'wn',
        'ŵ, n̂',
        V.add(pic.along, V.scale(V.add(pic.basis.w, pic.basis.n), 0.3)),
        `lbl-basis ${hl('basis')}`,
        -14,
        0,
      );
      put('along', '(p·v)v', V.scale(pic.along, 0.5), `lbl-along ${hl('along')}`, -30, 0);
      const mid = turnArc(pic, pic.measuredTurn / 2, r * 1.22, 1)[1]!;
      put('turn', `2θ = ${formatDegrees(pic.measuredTurn)}`, mid, `lbl-turn ${hl('turn')}`);
    },
    dispose() {
      labels.element.remove();
    },
  };
}
