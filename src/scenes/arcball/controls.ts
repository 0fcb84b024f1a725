// The arcball scene's controls (DOM): the picture's hint and Reset at the picture; which objects, the
// axis constraint and inertia in the fold. Built once; they change the state only through the
// handlers. The readouts: readouts.ts.
import type { SceneView } from '../../host/scene-types';
import { button, describeViewport, buttonRow } from '../../widgets/controls';
import type { ConstraintSetting, ShowMode } from './logic';
import { keyHint } from './readouts';

/** What the controls report back to the scene. */
export interface ControlHandlers {
  setMode(mode: ShowMode): void;
  setConstraint(setting: ConstraintSetting): void;
  setInertia(on: boolean): void;
  reset(): void;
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

/** Builds the controls ("Arcball Controller"): the hint and Reset into view.controls, the settings into `more`. */
export function buildControls(
  view: SceneView,
  more: HTMLElement,
  handlers: ControlHandlers,
  inertiaAllowed: boolean,
): void {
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

  more.append(modes, constraintRow, inertiaLabel);
  const buttons = buttonRow(view);
  button(view, buttons, 'Reset', () => {
    inertia.checked = false;
    handlers.reset();
  });
}
