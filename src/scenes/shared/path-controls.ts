// The controls of the shared quaternion path (path-state.ts), the same in each double-cover scene:
// how the path is set (a turn, a slerp, an arcball drag on the picture), its settings, Play, and
// the keys and drag on the picture. Input changes the store only; each scene draws from it.
import type { SceneView } from '../../host/scene-types';
import type { Store } from '../../state/store';
import { button, buttonRow, group, selectControl } from '../../widgets/controls';
import { formatNumber } from '../../widgets/numbers';
import { onArrowKeys, onDrag } from '../../widgets/picture-input';
import { animationSlot } from '../../widgets/playback';
import { slider } from '../../widgets/slider';
import '../../widgets/widgets.css';
import {
  MAX_DEGREES,
  PATH_START,
  beginPathDrag,
  dragOrientation,
  dragStartSamples,
  extendDrag,
  type AxisName,
  type PathDrag,
  type PathMode,
  type PathState,
} from './path-state';

/** Seconds Play takes for a whole turn of 720° (and for a whole slerp). */
const PLAY_SECONDS = 8;
/** Degrees per arrow key on the turn (Shift: fine). */
const KEY_DEGREES = 15;
const FINE_DEGREES = 1;

/** What the path controls give back: `show` puts a state into them (mount calls it on each change). */
export interface PathControls {
  show(state: PathState): void;
}

/**
 * Builds the path controls in `parent` and wires the picture's drag and keys to `store`. The choices
 * a reader makes once (which path, about which axis) go into `more` when it is given (a scene's
 * "More controls" fold): the turn's slider and its 360° and 720° stay at the picture.
 */
export function pathControls(
  view: SceneView,
  store: Store<PathState>,
  parent: HTMLElement = view.controls,
  more: HTMLElement = parent,
): PathControls {
  const animation = animationSlot(view);
  const stop = () => {
    animation.stop();
    if (store.get().playing) store.set({ playing: false });
  };
  const mode = selectControl<PathMode>(
    view,
    more,
    'Path',
    [
      ['turn', 'A turn about one axis'],
      ['slerp', 'A slerp from q₀ to q₁'],
      ['drag', 'Arcball drags on the picture'],
    ],
    (m) => {
      stop();
      store.set((s) => (m === 'drag' ? { mode: m, drag: dragStartSamples(s) } : { mode: m }));
    },
  );

  const turn = group(view, parent, 'Turn');
  const axis = selectControl<AxisName>(
    view,
    more === parent ? turn : more,
    'About',
    [
      ['x', 'the x-axis'],
      ['y', 'the y-axis'],
      ['z', 'the z-axis'],
      ['diagonal', 'the diagonal (1, 1, 1)'],
    ],
    (a) => {
      stop();
      store.set({ axis: a });
    },
  );
  const turned = slider(view, turn, {
    label: 'Turned',
    min: 0,
    max: MAX_DEGREES,
    beside: 'degrees',
    onInput: (d) => {
      stop();
      store.set({ degrees: d });
    },
  });
  const turnButtons = buttonRow(view, turn);
  const play = (tick: (dt: number) => boolean) => {
    stop();
    store.set({ playing: true });
    animation.play((dt) => {
      const going = tick(dt);
      if (!going) store.set({ playing: false });
      store.flush();
      return going;
    });
  };
  button(view, turnButtons, 'Play to 720°', () => {
    if (view.reducedMotion) return void store.set({ degrees: MAX_DEGREES });
    store.set({ degrees: 0 });
    play((dt) => {
      const degrees = Math.min(
        MAX_DEGREES,
        store.get().degrees + (MAX_DEGREES * dt) / PLAY_SECONDS,
      );
      store.set({ degrees });
      return degrees < MAX_DEGREES;
    });
  });
  for (const d of [360, 720]) {
    button(view, turnButtons, `${d}°`, () => {
      stop();
      store.set({ degrees: d });
    });
  }

  const slerpGroup = group(view, parent, 'Slerp from q₀ to q₁');
  const way = selectControl<'short' | 'long'>(
    view,
    slerpGroup,
    'Way',
    [
      ['short', 'the short way (q₀·q₁ ≥ 0)'],
      ['long', 'the long way (through −q₁’s side)'],
    ],
    (w) => {
      stop();
      store.set({ way: w });
    },
  );
  const along = slider(view, slerpGroup, {
    label: 't',
    min: 0,
    max: 100,
    onInput: (p) => {
      stop();
      store.set({ t: p / 100 });
    },
  });
  button(view, buttonRow(view, slerpGroup), 'Play t: 0 → 1', () => {
    if (view.reducedMotion) return void store.set({ t: 1 });
    store.set({ t: 0 });
    play((dt) => {
      const t = Math.min(1, store.get().t + dt / (PLAY_SECONDS / 2));
      store.set({ t });
      return t < 1;
    });
  });

  const dragGroup = group(view, parent, 'Arcball drags');
  const dragNote = view.frame.ownerDocument.createElement('p');
  dragNote.className = 'scene-hint';
  dragNote.textContent =
    'Each drag on the picture is Shoemake’s arcball, q = q_v q_u⁻¹, and continues the path.';
  dragGroup.append(dragNote);
  button(view, buttonRow(view, dragGroup), 'Start again from 1', () => {
    stop();
    store.set({ drag: PATH_START.drag });
  });

  // The picture: a drag is an arcball drag that extends the path; the arrows turn or slide.
  let drag: PathDrag | undefined;
  onDrag(view, {
    start(p) {
      stop();
      const s = store.get();
      const samples = dragStartSamples(s);
      store.set({ mode: 'drag', drag: samples });
      drag = beginPathDrag(store.get(), p.x, p.y, p.width, p.height);
    },
    move(_dx, _dy, p) {
      if (!drag) return;
      const q = dragOrientation(drag, p.x, p.y, p.width, p.height);
      store.set((s) => ({ drag: extendDrag(s.drag, q) }));
    },
    end() {
      drag = undefined;
    },
  });
  onArrowKeys(view, ({ dx, dy, shiftKey }) => {
    stop();
    const s = store.get();
    const step = (dx || -dy) * (shiftKey ? FINE_DEGREES : KEY_DEGREES);
    if (s.mode === 'slerp') store.set({ t: Math.min(1, Math.max(0, s.t + step / 300)) });
    else store.set({ mode: 'turn', degrees: Math.min(MAX_DEGREES, Math.max(0, s.degrees + step)) });
  });

  return {
    show(s) {
      mode.show(s.mode);
      axis.show(s.axis);
      turned.show(Math.round(s.degrees * 10) / 10);
      way.show(s.way);
      along.show(Math.round(s.t * 100), formatNumber(s.t, 2));
      turn.hidden = s.mode !== 'turn';
      slerpGroup.hidden = s.mode !== 'slerp';
      dragGroup.hidden = s.mode !== 'drag';
    },
  };
}

/** The picture's hint for the shared path: what a drag and the keys do. */
export const PATH_HINT = {
  drag: 'Drag the picture: an arcball drag that continues the path.',
  keys: 'Keys: ←/→ turn 15° (Shift: 1°), or move t along a slerp.',
} as const;
