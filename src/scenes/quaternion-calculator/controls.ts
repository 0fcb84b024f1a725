// The calculator's input card for one quaternion: numbers or axis + angle, presets 1, i, j, k, a
// labelled field with an inline message for each value, and the unit quaternion an axis gives.
import type { SceneView } from '../../host/scene-types';
import {
  AXIS_FIELDS,
  NUMBER_FIELDS,
  PRESETS,
  formatQuatValue,
  inputOf,
  switchMode,
  type Field,
  type InputMode,
  type PresetName,
  type QuatInput,
} from './logic';
import type { Quat } from '../../math/quaternion';
import { elementMaker } from '../../widgets/controls';
import { orderedParts } from '../../widgets/numbers';

/** The axis's three fields, which a zero axis marks together. */
const AXIS_VECTOR: readonly Field[] = ['ax', 'ay', 'az'];

const LABELS: Record<Field, string> = {
  w: 'w (scalar)',
  x: 'x (i)',
  y: 'y (j)',
  z: 'z (k)',
  ax: 'axis x',
  ay: 'axis y',
  az: 'axis z',
  angle: 'turn (°)',
};

/** One input card, as the scene drives it. */
export interface InputCard {
  readonly element: HTMLElement;
  /** Shows an input: mode, texts (fields being typed in are left alone unless `force`). */
  show(input: QuatInput, force?: boolean): void;
  /** Shows each field's message ('' clears it), and `axis`: one message for the axis fields together (a zero axis). */
  showErrors(errors: Partial<Record<Field, string>>, axis?: string): void;
  /** Shows the quaternion the axis + angle fields give (or nothing while they are bad). */
  showAxisResult(q: Quat | null): void;
  /** The field element for `f` (tests and focus). */
  field(f: Field): HTMLInputElement;
}

/** What the card reports: the whole input after each edit (each keystroke in a field). */
export type OnInputChange = (input: QuatInput) => void;

let uid = 0;

/** Builds the card for q1 or q2 (`index` 1 or 2). */
export function inputCard(
  view: SceneView,
  index: 1 | 2,
  initial: QuatInput,
  onChange: OnInputChange,
): InputCard {
  const doc = view.frame.ownerDocument;
  const id = `calc-${++uid}-q${index}`;
  const name = index === 1 ? 'q₁' : 'q₂';
  const el = elementMaker(doc);
  let current: QuatInput = initial;
  const card = el('fieldset', 'calc-card');
  card.dataset.quat = `q${index}`;
  card.append(el('legend', 'calc-card-title', name));

  // Mode: numbers or axis + angle.
  const modes = el('div', 'calc-modes');
  modes.setAttribute('role', 'radiogroup');
  modes.setAttribute('aria-label', `How to enter ${name}`);
  const radios = new Map<InputMode, HTMLInputElement>();
  // What a switch of mode did to the quaternion (made it unit, or kept the other mode's values).
  const modeNote = el('p', 'calc-mode-note');
  modeNote.setAttribute('aria-live', 'polite');
  for (const [mode, text] of [
    ['numbers', 'Numbers'],
    ['axis-angle', 'Axis + angle'],
  ] as const) {
    const label = el('label', 'calc-mode');
    const radio = el('input');
    radio.type = 'radio';
    radio.name = `${id}-mode`;
    radio.value = mode;
    label.append(radio, ` ${text}`);
    modes.append(label);
    radios.set(mode, radio);
    view.listen(radio, 'change', () => {
      if (!radio.checked) return;
      const switched = switchMode(current, mode, name);
      emit(switched.input, true, switched.note);
    });
  }

  // Presets 1, i, j, k: set the numbers.
  const presets = el('div', 'calc-presets');
  presets.append(el('span', 'calc-presets-label', 'Presets:'));
  for (const p of Object.keys(PRESETS) as PresetName[]) {
    const b = el('button', 'calc-preset', p);
    b.type = 'button';
    b.setAttribute('aria-label', `Set ${name} to ${p}`);
    view.listen(b, 'click', () => {
      const next = inputOf(PRESETS[p]);
      emit({ mode: 'numbers', text: { ...current.text, ...pick(next.text, NUMBER_FIELDS) } }, true);
    });
    presets.append(b);
  }

  // The fields, each with its message.
  const inputs = new Map<Field, HTMLInputElement>();
  const errors = new Map<Field, HTMLElement>();
  const group = (fields: readonly Field[], className: string) => {
    const box = el('div', `calc-fields ${className}`);
    for (const f of fields) {
      const row = el('div', 'calc-field');
      const label = el('label', '', LABELS[f]);
      const input = el('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.id = `${id}-${f}`;
      input.dataset.field = f;
      label.htmlFor = input.id;
      input.setAttribute('aria-label', `${name} ${LABELS[f]}`);
      const error = el('span', 'calc-error');
      error.id = `${input.id}-error`;
      error.setAttribute('role', 'alert');
      input.setAttribute('aria-describedby', error.id);
      row.append(label, input, error);
      box.append(row);
      inputs.set(f, input);
      errors.set(f, error);
      // Read as typed, like the derivation panels' boxes: the message shows as soon as the text
      // cannot be used, where the status line says to look.
      view.listen(input, 'input', () =>
        emit({ ...current, text: { ...current.text, [f]: input.value } }),
      );
    }
    return box;
  };
  const numberBox = group(NUMBER_FIELDS, 'calc-numbers');
  const axisBox = group(AXIS_FIELDS, 'calc-axis');
  const axisResult = el('p', 'calc-axis-result');
  const axisError = el('p', 'calc-error calc-axis-error');
  axisError.id = `${id}-axis-error`;
  axisError.setAttribute('role', 'alert');
  axisBox.append(axisError, axisResult);
  for (const f of AXIS_VECTOR)
    inputs.get(f)?.setAttribute('aria-describedby', `${id}-${f}-error ${axisError.id}`);
  card.append(modes, modeNote, presets, numberBox, axisBox);

  /** Takes an edit: shows it (every field when `force`), and the mode note (only a switch has one). */
  function emit(next: QuatInput, force = false, note = ''): void {
    current = next;
    modeNote.textContent = note;
    if (force) show(next, true);
    else showMode(next.mode);
    onChange(next);
  }
  function showMode(mode: InputMode): void {
    for (const [m, radio] of radios) radio.checked = m === mode;
    numberBox.hidden = mode !== 'numbers';
    axisBox.hidden = mode !== 'axis-angle';
  }
  function show(input: QuatInput, force = false): void {
    current = input;
    showMode(input.mode);
    for (const [f, field] of inputs) {
      if (force || doc.activeElement !== field) field.value = input.text[f];
    }
  }
  show(initial, true);

  return {
    element: card,
    show,
    showErrors(list, axis = '') {
      axisError.textContent = axis;
      for (const [f, error] of errors) {
        const message = list[f] ?? '';
        error.textContent = message;
        const field = inputs.get(f);
        if (!field) continue;
        if (message || (axis && AXIS_VECTOR.includes(f)))
          field.setAttribute('aria-invalid', 'true');
        else field.removeAttribute('aria-invalid');
      }
    },
    showAxisResult(q) {
      axisResult.textContent = q
        ? `${name} = ${orderedParts('cos(angle/2)', 'axis · sin(angle/2)')} = ${formatQuatValue(q)}`
        : '';
    },
    field: (f) => inputs.get(f)!,
  };
}

/** The entries of `record` for `keys` only. */
function pick<T extends string>(
  record: Readonly<Record<string, string>>,
  keys: readonly T[],
): Record<T, string> {
  return Object.fromEntries(keys.map((k) => [k, record[k] ?? ''])) as Record<T, string>;
}
