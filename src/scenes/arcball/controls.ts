// The arcball scene's controls and readouts (DOM): which objects, the axis constraint, inertia, Reset,
// the live numbers, and the live region. Built once; the scene fills them from its state.
import type { SceneView } from '../../host/scene-types';
import { button, describeViewport, liveNote, readout } from '../../widgets/controls';
import { CONTROLLERS, type ConstraintSetting, type ControllerId, type ShowMode } from './logic';
import { CONTROLLER_NAMES, keyHint } from './readouts';

/** What the controls report back to the scene. */
export interface ControlHandlers {
  setMode(mode: ShowMode): void;
  setConstraint(setting: ConstraintSetting): void;
  setInertia(on: boolean): void;
  reset(): void;
}

/** The elements the scene writes its readouts into. */
export interface ArcballControls {
  readonly mapping: HTMLElement;
  /** The table's caption: live drag, last drag, or none yet. */
  readonly caption: HTMLElement;
  readonly rows: Readonly<
    Record<ControllerId, { row: HTMLTableRowElement; ball: HTMLElement; turn: HTMLElement }>
  >;
  readonly speedUp: HTMLElement;
  readonly composition: HTMLElement;
  readonly orientation: HTMLElement;
  readonly note: HTMLElement;
  readonly live: HTMLElement;
}

const MODES: readonly [ShowMode, string][] = [
  ['both', 'Both'],
  ['shoemake', 'Shoemake’s only'],
  ['follow', 'Follows the cursor only'],
];

const CONSTRAINTS: readonly [ConstraintSetting, string][] = [
  ['none', 'None (hold Shift while pressing: nearest axis)'],
  ['x', 'The object’s x axis (red)'],
  ['y', 'The object’s y axis (green)'],
  ['z', 'The object’s z axis (blue)'],
  ['view', 'The view axis (towards you)'],
  ['nearest', 'Nearest axis to the press, as Shoemake'],
];

let uid = 0;

/** Builds the controls into view.controls. */
export function buildControls(
  view: SceneView,
  handlers: ControlHandlers,
  inertiaAllowed: boolean,
): ArcballControls {
  const doc = view.frame.ownerDocument;
  const id = `arcball-${++uid}`;
  describeViewport(view, 'Arcball: drag the ball to turn the objects', keyHint());

  const modes = doc.createElement('fieldset');
  modes.className = 'arcball-modes';
  const legend = doc.createElement('legend');
  legend.textContent = 'Objects';
  modes.append(legend);
  for (const [mode, text] of MODES) {
    const label = doc.createElement('label');
    const radio = doc.createElement('input');
    radio.type = 'radio';
    radio.name = `${id}-mode`;
    radio.value = mode;
    radio.checked = mode === 'both';
    view.listen(radio, 'change', () => radio.checked && handlers.setMode(mode));
    label.append(radio, ` ${text}`);
    modes.append(label);
  }

  const constraintRow = doc.createElement('div');
  constraintRow.className = 'arcball-row';
  const constraintLabel = doc.createElement('label');
  constraintLabel.htmlFor = `${id}-constraint`;
  constraintLabel.textContent = 'Constrain to';
  const select = doc.createElement('select');
  select.id = `${id}-constraint`;
  for (const [value, text] of CONSTRAINTS)
    select.append(new Option(text, value, value === 'none', value === 'none'));
  view.listen(select, 'change', () => handlers.setConstraint(select.value as ConstraintSetting));
  constraintRow.append(constraintLabel, select);

  const inertiaLabel = doc.createElement('label');
  inertiaLabel.className = 'arcball-check';
  const inertia = doc.createElement('input');
  inertia.type = 'checkbox';
  inertia.disabled = !inertiaAllowed;
  view.listen(inertia, 'change', () => handlers.setInertia(inertia.checked));
  inertiaLabel.append(
    inertia,
    inertiaAllowed
      ? ' Keep spinning after release (inertia)'
      : ' Inertia is off: your system asks for reduced motion',
  );

  view.controls.append(modes, constraintRow, inertiaLabel);
  const buttons = doc.createElement('div');
  buttons.className = 'scene-buttons';
  view.controls.append(buttons);
  button(view, buttons, 'Reset', () => {
    inertia.checked = false;
    handlers.reset();
  });

  const mapping = readout(view, view.controls, 'scene-readout arcball-mapping');
  const table = doc.createElement('table');
  table.className = 'arcball-table';
  table.innerHTML =
    '<thead><tr><th scope="col">Controller</th><th scope="col">θ on the ball</th><th scope="col">Object turned</th></tr></thead>';
  const caption = table.createCaption();
  caption.className = 'arcball-caption';
  const body = doc.createElement('tbody');
  table.append(body);
  const rows = {} as Record<
    ControllerId,
    { row: HTMLTableRowElement; ball: HTMLElement; turn: HTMLElement }
  >;
  for (const c of CONTROLLERS) {
    const row = doc.createElement('tr');
    row.dataset.controller = c;
    const name = doc.createElement('th');
    name.scope = 'row';
    name.textContent = `${CONTROLLER_NAMES[c].name} (${CONTROLLER_NAMES[c].turns})`;
    const ball = doc.createElement('td');
    const turn = doc.createElement('td');
    row.append(name, ball, turn);
    body.append(row);
    rows[c] = { row, ball, turn };
  }
  view.controls.append(table);
  const speedUp = readout(view, view.controls, 'scene-readout arcball-speedup');
  const composition = readout(view, view.controls, 'scene-readout arcball-composition');
  const orientation = readout(view, view.controls, 'scene-readout arcball-orientation');
  const note = readout(view, view.controls, 'scene-note arcball-note');

  const tries = doc.createElement('ul');
  tries.className = 'arcball-tries';
  tries.innerHTML =
    '<li><strong>A full turn:</strong> drag from the left edge of a ball straight through its centre to the right edge.</li>' +
    '<li><strong>A loop:</strong> drag round a closed loop and let go where you pressed.</li>' +
    '<li><strong>Composition:</strong> several drags in a row; each is q_total = q_drag q_start.</li>';
  const triesTitle = doc.createElement('p');
  triesTitle.className = 'arcball-tries-title';
  triesTitle.textContent = 'Why is the double angle useful? Try:';
  view.controls.append(triesTitle, tries);

  const live = liveNote(view, view.controls);
  live.classList.add('arcball-live');
  return { mapping, caption, rows, speedUp, composition, orientation, note, live };
}
