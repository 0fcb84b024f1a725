// Scene "conventions" (a Rosetta stone, after "Rot. Matrix to Quaternion"): paste a rotation from
// three.js, Unity, ROS, Eigen, SciPy, MATLAB, glTF or Blender; the scene says whose syntax it
// recognised and shows the rotation on the aeroplane, beside the lecture's axes and the tool's.
// Four bare numbers are read both ways until the reader says which their tool prints. Drag the
// picture to look round it. Beside the picture: the paste box and what it recognised; under "More
// controls": the tool's axes, the lines it copies, two tools side by side, all 12 Euler orders, the
// three checks, and the page-wide order.
import { PerspectiveCamera } from 'three';
import { handedness } from '../../math/conventions';
import type { EulerFrame, EulerSequence } from '../../math/euler';
import * as Q from '../../math/quaternion';
import type { MountedScene, SceneView } from '../../host/scene-types';
import {
  caption,
  describeViewport,
  disclosure,
  elementMaker,
  moreControls,
  readout,
} from '../../widgets/controls';
import { degToRad, formatQuat, radToDeg } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { quatOrderSwitch } from '../../widgets/quat-order-switch';
import { orbitBy, type OrbitPose } from '../shared/orbit-camera';
import { applyPose } from '../shared/three-adapter';
import { EXAMPLES } from './examples';
import { frameFormulas, type AngleUnit } from './logic';
import { buildConventionsModel, CONVENTIONS_POSE } from './model';
import { buildPanels } from './panels';
import { parsePaste, type PasteResult, type Rotation } from './paste';
import { describeRotation } from './paste-result';
import { pastePanel, type Pick } from './paste-panel';
import { tool, type ToolId } from './tools';
import '../../widgets/widgets.css';
import '../shared/labels.css';
import './conventions.css';

export const kind = 'webgl';
/** The picture with the paste box in a column beside it (see SceneModule.layout). */
export const layout = 'beside';

interface ConventionsState {
  text: string;
  /** What the reader had before an example replaced it, with their pick (null: the box holds their own). */
  own: { text: string; pick: Pick | null; normalised: boolean } | null;
  /** The rotation on show (lecture convention): the last paste that was read, and agreed to. */
  shown: Rotation;
  /** The tool whose syntax gave `shown` (null: a bare form, read in the lecture's axes). */
  shownTool: ToolId | null;
  pick: Pick | null;
  normalised: boolean;
  convertAxes: boolean;
  toolA: ToolId;
  toolB: ToolId;
  sequence: EulerSequence;
  frame: EulerFrame;
  unit: AngleUnit;
  pose: OrbitPose;
}

/** The rotation a parse gives, once the reader has agreed where they must; null to keep the last. */
function agreedRotation(r: PasteResult, pick: Pick | null, normalised: boolean): Rotation | null {
  if (!r.ok) return null;
  if (r.kind === 'ambiguous') {
    if (pick === 'tool') return r.toolReading?.reading ?? null;
    return pick === null ? null : r.readings[pick];
  }
  return r.notUnit && !normalised ? null : r;
}

/** The tool whose axes a parse (with the reader's pick) was read in; null for the lecture's. */
function toolOf(r: PasteResult, pick: Pick | null): ToolId | null {
  if (!r.ok) return null;
  if (r.kind === 'ambiguous') return pick === 'tool' ? (r.toolReading?.toolId ?? null) : null;
  return r.format.toolId;
}

const DRAG_DEG_PER_PX = 0.4;
const KEY_STEP_DEG = 5;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const first = EXAMPLES[0]!.text;
  const firstParse = parsePaste(first);
  const state = view.keep<ConventionsState>({
    text: first,
    own: null,
    shown: agreedRotation(firstParse, null, false) ?? describeRotation(Q.IDENTITY),
    shownTool: toolOf(firstParse, null),
    pick: null,
    normalised: false,
    convertAxes: true,
    toolA: 'threejs',
    toolB: 'unity',
    sequence: 'XYZ',
    frame: 'intrinsic',
    unit: 'degrees',
    pose: CONVENTIONS_POSE,
  });
  let parsed: { text: string; result: PasteResult } = { text: first, result: firstParse };
  const parse = (text: string): PasteResult => {
    if (parsed.text !== text) parsed = { text, result: parsePaste(text) };
    return parsed.result;
  };
  const update = (patch: Partial<ConventionsState>) => {
    const next = { ...state.get(), ...patch };
    const result = parse(next.text);
    const shown = agreedRotation(result, next.pick, next.normalised);
    state.set({ ...patch, ...(shown ? { shown, shownTool: toolOf(result, next.pick) } : {}) });
  };

  const model = buildConventionsModel(view.viewport);
  const camera = new PerspectiveCamera(radToDeg(CONVENTIONS_POSE.fov), 4 / 3, 0.1, 50);
  describeViewport(view, 'An aeroplane turned by the pasted rotation, between two sets of axes', {
    drag: 'Drag to look round it. Left, the lecture’s axes; right, the axes of the tool the rotation came from.',
    keys: 'Or focus the picture and use the arrow keys.',
  });
  const onPicture = caption(view, '', 'left');
  const nudge = (dYaw: number, dElevation: number) =>
    state.set((s) => ({ pose: orbitBy(s.pose, degToRad(dYaw), degToRad(dElevation)) }));
  onDrag(view, { move: (dx, dy) => nudge(-dx * DRAG_DEG_PER_PX, dy * DRAG_DEG_PER_PX) });
  onArrowKeys(view, ({ dx, dy }) => nudge(-dx * KEY_STEP_DEG, -dy * KEY_STEP_DEG));

  const el = elementMaker(view.frame.ownerDocument);
  const paste = pastePanel(view, view.controls, {
    setText: (text, from) => {
      const s = state.get();
      // An example keeps what the reader had (text, pick, normalising), once, for "Back to what you pasted".
      const own = from === 'reader' ? null : (s.own ?? ownOf(s));
      update({ text, pick: null, normalised: false, own });
    },
    restoreOwn: () => {
      const own = state.get().own;
      if (own) update({ text: own.text, pick: own.pick, normalised: own.normalised, own: null });
    },
    pick: (pick) => update({ pick }),
    normalise: () => update({ normalised: true }),
  });
  const shownLine = readout(view, view.controls, 'scene-readout conventions-shown');
  const more = moreControls(view);
  const frameLine = readout(view, more, 'scene-readout conventions-frame');
  const panels = buildPanels(view, more, { set: (patch) => update(patch) });
  const orderBody = disclosure(view, more, 'Show every quaternion on the page w first or w last');
  orderBody.append(
    el(
      'p',
      '',
      'The lecture writes the scalar first, q = (w, x, y, z); three.js, Unity, ROS and glTF store it last. This switch turns every readout on the page, and each number keeps its name.',
    ),
  );
  const order = quatOrderSwitch(orderBody);
  view.onDispose(() => order.dispose());

  /** What the reader had, unless the box held an example (nothing of theirs to go back to). */
  function ownOf(s: ConventionsState): ConventionsState['own'] {
    const example = s.text.trim() === '' || EXAMPLES.some((e) => e.text === s.text);
    return example ? null : { text: s.text, pick: s.pick, normalised: s.normalised };
  }

  view.watch(state, (s) => {
    const result = parse(s.text);
    paste.show({
      text: s.text,
      result,
      pick: s.pick,
      normalised: s.normalised,
      ownText: s.own?.text ?? null,
    });
    // Said again only when the picture still holds an earlier rotation (a failed or undecided paste).
    const agreed = agreedRotation(result, s.pick, s.normalised);
    const stale = agreed === null || !Q.equals(agreed.q, s.shown.q);
    shownLine.hidden = !stale;
    shownLine.textContent = `The picture still shows the last rotation read: ${s.shown.description}; q = ${formatQuat(s.shown.q, 4)}.`;
    onPicture.textContent = s.shown.description;
    const t = tool(s.shownTool ?? 'lecture');
    const f = frameFormulas(t.id);
    frameLine.textContent =
      s.shownTool === null
        ? 'Read in the lecture’s axes: x right, y up, z toward you, right-handed.'
        : `${t.name}: ${t.axes}, ${handedness(t.quat.frame)}-handed. Into the lecture’s axes: ` +
          `position ${f.position}, quaternion ${f.quaternion}.`;
    panels.show({ ...s, q: s.shown.q, stale });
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
      const t = tool(s.shownTool ?? 'lecture');
      applyPose(camera, s.pose);
      model.place(
        {
          q: s.shown.q,
          axis: s.shown.axis,
          angleDegrees: s.shown.angleDegrees,
          toolName: t.name,
          toolFrame: s.shownTool === null || s.shownTool === 'lecture' ? null : t.quat.frame,
          toolHanded: handedness(t.quat.frame),
        },
        s.pose,
        view.viewport.clientWidth,
        view.viewport.clientHeight,
      );
    },
    dispose() {
      model.dispose();
    },
  };
}
