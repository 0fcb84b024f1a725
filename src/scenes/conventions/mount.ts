// Scene "conventions" (a Rosetta stone, after "Notation" and "Rot. Matrix to Quaternion"): paste a
// rotation from three.js, Unity, ROS, Eigen, SciPy, MATLAB, glTF or Blender; the scene says whose
// syntax it recognised and shows the rotation, on the aeroplane, beside the lecture's axes and the
// tool's. Four bare numbers are read both ways until the reader says which their tool prints.
// Folded below: copy it into every tool, two tools side by side, all 12 Euler orders, three checks.
import { PerspectiveCamera } from 'three';
import { handedness } from '../../math/conventions';
import type { EulerFrame, EulerSequence } from '../../math/euler';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { createStore } from '../../state/store';
import { describeViewport, disclosure, elementMaker, readout } from '../../widgets/controls';
import { formatQuat, radToDeg } from '../../widgets/numbers';
import { quatOrderSwitch } from '../../widgets/quat-order-switch';
import { applyPose } from '../shared/three-adapter';
import { EXAMPLES } from './examples';
import { frameFormulas, type AngleUnit } from './logic';
import { buildConventionsModel, CONVENTIONS_POSE } from './model';
import { buildPanels } from './panels';
import { parsePaste, type PasteResult, type Rotation } from './paste';
import { describeRotation } from './paste-result';
import { pastePanel } from './paste-panel';
import { tool, type ToolId } from './tools';
import '../shared/labels.css';
import './conventions.css';

export const kind = 'webgl';
export const layout = 'below';

interface ConventionsState {
  text: string;
  /** The rotation on show (lecture convention): the last paste that was read, and agreed to. */
  shown: Rotation;
  pick: 0 | 1 | null;
  normalised: boolean;
  convertAxes: boolean;
  toolA: ToolId;
  toolB: ToolId;
  sequence: EulerSequence;
  frame: EulerFrame;
  unit: AngleUnit;
}

/** The rotation a parse gives, once the reader has agreed where they must; null to keep the last. */
function agreedRotation(r: PasteResult, pick: 0 | 1 | null, normalised: boolean): Rotation | null {
  if (!r.ok) return null;
  if (r.kind === 'ambiguous') return pick === null ? null : r.readings[pick];
  return r.notUnit && !normalised ? null : r;
}

/** The tool whose axes the picture stands beside the lecture's: the paste's, else the left column's. */
function pictureTool(r: PasteResult, toolA: ToolId): ToolId {
  return r.ok && r.kind === 'recognised' && r.format.toolId !== null ? r.format.toolId : toolA;
}

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const first = EXAMPLES[0]!.text;
  const firstParse = parsePaste(first);
  const state = createStore<ConventionsState>({
    text: first,
    shown: agreedRotation(firstParse, null, false) ?? describeRotation({ w: 1, x: 0, y: 0, z: 0 }),
    pick: null,
    normalised: false,
    convertAxes: true,
    toolA: 'threejs',
    toolB: 'unity',
    sequence: 'XYZ',
    frame: 'intrinsic',
    unit: 'degrees',
  });
  let parsed: { text: string; result: PasteResult } = { text: first, result: firstParse };
  const parse = (text: string): PasteResult => {
    if (parsed.text !== text) parsed = { text, result: parsePaste(text) };
    return parsed.result;
  };
  const update = (patch: Partial<ConventionsState>) => {
    const next = { ...state.get(), ...patch };
    const shown = agreedRotation(parse(next.text), next.pick, next.normalised);
    state.set({ ...patch, ...(shown ? { shown } : {}) });
  };

  const model = buildConventionsModel(view.viewport);
  const camera = new PerspectiveCamera(radToDeg(CONVENTIONS_POSE.fov), 4 / 3, 0.1, 50);
  applyPose(camera, CONVENTIONS_POSE);
  describeViewport(view, 'An aeroplane turned by the pasted rotation, between two sets of axes', {
    drag: 'Paste or pick a rotation below: the aeroplane turns by it (grey outline: at rest).',
    keys: 'Left, the lecture’s axes; right, the axes of the tool it came from.',
  });

  const el = elementMaker(view.frame.ownerDocument);
  const paste = pastePanel(view, view.controls, {
    setText: (text) => update({ text, pick: null, normalised: false }),
    pick: (pick) => update({ pick }),
    normalise: () => update({ normalised: true }),
  });
  const shownLine = readout(view, view.controls, 'scene-readout conventions-shown');
  const frameLine = readout(view, view.controls, 'scene-readout conventions-frame');
  const panels = buildPanels(view, view.controls, { set: (patch) => update(patch) });
  const orderBody = disclosure(
    view,
    view.controls,
    'Show every quaternion on the page w first or w last',
  );
  orderBody.append(
    el(
      'p',
      '',
      'The lecture writes the scalar first, q = (w, x, y, z); three.js, Unity, ROS and glTF store it last. This switch turns every readout on the page, and each number keeps its name.',
    ),
  );
  const order = quatOrderSwitch(orderBody);
  view.onDispose(() => order.dispose());

  view.watch(state, (s) => {
    const result = parse(s.text);
    paste.show({ text: s.text, result, pick: s.pick, normalised: s.normalised });
    // Said again only when the picture still holds an earlier rotation (a failed or undecided paste).
    const agreed = agreedRotation(result, s.pick, s.normalised);
    shownLine.hidden = agreed !== null && Q.equals(agreed.q, s.shown.q);
    shownLine.textContent = `The picture still shows the last rotation read: ${s.shown.description}; q = ${formatQuat(s.shown.q, 4)}.`;
    const t = tool(pictureTool(result, s.toolA));
    const f = frameFormulas(t.id);
    frameLine.textContent =
      `${t.name}: ${t.axes}, ${handedness(t.quat.frame)}-handed. Into the lecture’s axes: ` +
      `position ${f.position}, quaternion ${f.quaternion}.`;
    panels.show({ ...s, q: s.shown.q });
    view.frame.dataset.shownQ = JSON.stringify([
      s.shown.q.w,
      s.shown.q.x,
      s.shown.q.y,
      s.shown.q.z,
    ]);
  });

  return {
    scene: model.scene,
    camera,
    update() {
      const s = state.get();
      const t = tool(pictureTool(parse(s.text), s.toolA));
      const q: Quat = s.shown.q;
      model.place(
        {
          q,
          axis: s.shown.axis,
          angleDegrees: s.shown.angleDegrees,
          toolName: t.name,
          toolFrame: t.quat.frame,
          toolHanded: handedness(t.quat.frame),
        },
        view.viewport.clientWidth,
        view.viewport.clientHeight,
      );
    },
    dispose() {
      model.dispose();
    },
  };
}
