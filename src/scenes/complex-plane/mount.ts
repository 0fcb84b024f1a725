// Scene "complex-plane" ("Spatial Interpretation" to "Geometric Interpretation"): drag p1 and p2 on
// the plane with the unit circle. The sum is the parallelogram (adding translates); the product has
// r3 = r1 r2 and θ3 = θ1 + θ2, drawn as arcs; p1* mirrors p1 and p1 p1* = r1². "× i" turns a point
// by 90°. Shift snaps to the grid; each point takes focus and moves with the arrow keys.
import * as C from '../../math/complex';
import {
  button,
  liveNote,
  moreControls,
  readout,
  buttonRow,
  sceneHint,
} from '../../widgets/controls';
import type { Complex } from '../../math/complex';
import { onDrag } from '../../widgets/picture-input';
import type { MountedScene, SceneView } from '../../host/scene-types';
import { buildPlane, type PlanePicture } from './model';
import {
  cartesianText,
  conjugateLine,
  dragTo,
  keyStep,
  limitHint,
  limitNote,
  planeFrame,
  polarText,
  productCheck,
  productLines,
  slideArctanNote,
  timesI,
  type PlaneFrame,
} from './logic';
import './complex-plane.css';

export const kind = 'dom';
/** The plane with its readouts in a column beside it (see SceneModule.layout). */
export const layout = 'beside';

/** The two points the scene starts with: p1 = 1.2 + 0.5i, p2 = 0.6 + 1.1i. */
export const START = { p1: C.complex(1.2, 0.5), p2: C.complex(0.6, 1.1) } as const;

/** What the reader set: the points and which constructions show. */
interface PlaneState {
  readonly p1: Complex;
  readonly p2: Complex;
  readonly sum: boolean;
  readonly product: boolean;
  readonly conjugate: boolean;
}

type PointName = 'p1' | 'p2';
const NAMES: Record<PointName, string> = { p1: 'p₁', p2: 'p₂' };
/** How close (CSS px) a press must be to a point to pick it up. */
const PICK_RADIUS = 28;

/** Mounts the scene into the view (lifecycle: see src/host/scene-types.ts). */
export function mount(view: SceneView): MountedScene {
  const doc = view.frame.ownerDocument;
  const state = view.keep<PlaneState>({ ...START, sum: true, product: true, conjugate: false });
  let frame: PlaneFrame = planeFrame(400, 300);
  const picture: PlanePicture = buildPlane(doc);
  view.viewport.append(picture.svg);
  view.viewport.classList.add('cp-viewport');

  // At the plane: the hint, × i and Reset, the readouts; in the fold: which constructions show.
  view.controls.append(
    sceneHint(doc, {
      drag: `Drag p₁ or p₂ (hold Shift to snap to the grid). ${limitHint()}`,
      keys: 'Or press Tab to focus a point and move it with the arrow keys: Shift jumps to the next grid line, Alt moves in small steps.',
    }),
  );
  const toggles = doc.createElement('fieldset');
  toggles.className = 'cp-toggles';
  const legend = doc.createElement('legend');
  legend.textContent = 'Show';
  toggles.append(legend);
  const toggle = (key: 'sum' | 'product' | 'conjugate', text: string) => {
    const label = doc.createElement('label');
    const box = doc.createElement('input');
    box.type = 'checkbox';
    box.dataset.toggle = key;
    label.append(box, ` ${text}`);
    toggles.append(label);
    view.listen(box, 'change', () => state.set({ [key]: box.checked }));
    return box;
  };
  const boxes = {
    sum: toggle('sum', 'sum p₁ + p₂'),
    product: toggle('product', 'product p₁p₂'),
    conjugate: toggle('conjugate', 'conjugate p₁*'),
  };
  const buttons = buttonRow(view);
  // Short labels, so that the three buttons share one row beside the plane; the title says what × i does.
  for (const name of ['p1', 'p2'] as const) {
    const b = button(view, buttons, `${NAMES[name]} × i`, () =>
      state.set((s) => ({ [name]: timesI(s[name]) })),
    );
    b.dataset.action = `${name}-times-i`;
    b.title = `Multiply ${NAMES[name]} by i: it turns 90° about 0`;
  }
  button(view, buttons, 'Reset', () => state.set({ ...START })).dataset.action = 'reset';
  const lines = {
    p1: readout(view, view.controls, 'scene-readout cp-line cp-p1'),
    p2: readout(view, view.controls, 'scene-readout cp-line cp-p2'),
    sum: readout(view, view.controls, 'scene-readout cp-line cp-sum'),
    product: readout(view, view.controls, 'scene-readout cp-line cp-product'),
    lengths: readout(view, view.controls, 'scene-readout cp-line cp-check'),
    angles: readout(view, view.controls, 'scene-readout cp-line cp-check'),
    conjugate: readout(view, view.controls, 'scene-readout cp-line cp-conj'),
  };
  const slideNote = readout(view, view.controls, 'scene-note cp-slide-note');
  const limitLine = readout(view, view.controls, 'scene-note cp-limit-note');
  moreControls(view).append(toggles);
  const announce = liveNote(view, view.controls);
  announce.classList.add('cp-announce');

  // Dragging: pick the nearer point under the press; keys: each point is focusable.
  const setPoint = (name: PointName, p: Complex) => state.set({ [name]: p });
  let dragging: PointName | undefined;
  onDrag(view, {
    start(p) {
      const s = state.get();
      const distance = (name: PointName) => {
        const q = frame.toPx(s[name]);
        return Math.hypot(q.x - p.x, q.y - p.y);
      };
      const nearer: PointName = distance('p1') <= distance('p2') ? 'p1' : 'p2';
      dragging = distance(nearer) <= PICK_RADIUS ? nearer : undefined;
      if (dragging) picture.handles[dragging].focus({ preventScroll: true });
    },
    move(_dx, _dy, p) {
      if (dragging) setPoint(dragging, dragTo(frame.toPlane(p), p.shiftKey));
    },
    end() {
      dragging = undefined;
    },
  });
  for (const name of ['p1', 'p2'] as const) {
    view.listen<KeyboardEvent>(picture.handles[name], 'keydown', (e) => {
      const arrows: Record<string, [number, number]> = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowUp: [0, 1],
        ArrowDown: [0, -1],
      };
      const arrow = arrows[e.key];
      if (!arrow || e.ctrlKey || e.metaKey) return;
      e.preventDefault();
      const next = keyStep(state.get()[name], arrow[0], arrow[1], e.shiftKey, e.altKey);
      setPoint(name, next);
      announce.textContent = `${NAMES[name]} = ${cartesianText(next, 2)}`;
    });
  }

  // The DOM readouts follow the state; the picture is drawn in update().
  const showState = (s: PlaneState) => {
    boxes.sum.checked = s.sum;
    boxes.product.checked = s.product;
    boxes.conjugate.checked = s.conjugate;
    const check = productCheck(s.p1, s.p2);
    lines.p1.textContent = `p₁ = ${cartesianText(s.p1)}   (${polarText(s.p1)})`;
    lines.p2.textContent = `p₂ = ${cartesianText(s.p2)}   (${polarText(s.p2)})`;
    const sum = C.add(s.p1, s.p2);
    lines.sum.textContent = `p₁ + p₂ = ${cartesianText(sum)}   (${polarText(sum)})`;
    lines.product.textContent = `p₁p₂ = ${cartesianText(check.product)}   (${polarText(check.product)})`;
    const [lengths, angles] = productLines(check);
    lines.lengths.textContent = lengths;
    lines.angles.textContent = angles;
    lines.conjugate.textContent = conjugateLine(s.p1, 'p₁');
    lines.sum.hidden = !s.sum;
    lines.product.hidden = lines.lengths.hidden = lines.angles.hidden = !s.product;
    lines.conjugate.hidden = !s.conjugate;
    const note = [slideArctanNote(s.p1, 'p₁'), slideArctanNote(s.p2, 'p₂')]
      .filter(Boolean)
      .join(' ');
    slideNote.textContent = note;
    slideNote.hidden = note === '';
    limitLine.textContent = limitNote(s.p1, s.p2);
    limitLine.hidden = limitLine.textContent === '';
    for (const name of ['p1', 'p2'] as const) {
      picture.handles[name].setAttribute(
        'aria-label',
        `${NAMES[name]} = ${cartesianText(s[name], 2)}, ${polarText(s[name])}`,
      );
    }
    view.frame.dataset.p1 = `${s.p1.re},${s.p1.im}`;
    view.frame.dataset.p2 = `${s.p2.re},${s.p2.im}`;
  };
  view.watch(state, showState);

  return {
    resize(width, height) {
      frame = planeFrame(width, height);
    },
    update() {
      picture.draw(frame, state.get());
    },
    dispose() {
      // the SVG goes with the frame; listeners and the subscription are removed by the host
    },
  };
}
