// Labelled controls that scenes share: an angle as slider + typed input, a button, a readout, a live
// note. Every listener goes through view.listen, so the host removes it on dispose.
import { formatNumber, parseDegrees } from './numbers';
import type { SceneView } from '../host/scene-types';

let uid = 0;
/** A page-unique id for label/for and aria-describedby. */
const nextId = (prefix: string): string => `${prefix}-${++uid}`;

/** An angle control: a range slider and a number field that show the same degrees. */
export interface AngleControl {
  readonly element: HTMLElement;
  /** Shows `degrees` in both inputs (the field is left alone while the reader is typing in it). */
  show(degrees: number): void;
}

/** Options of an angle control; `onInput` gets degrees within [min, max]. */
export interface AngleOptions {
  label: string;
  min: number;
  max: number;
  step?: number;
  onInput(degrees: number): void;
}

/** Builds a labelled slider + typed input for an angle in degrees, appended to `parent`. */
export function angleControl(
  view: SceneView,
  parent: HTMLElement,
  options: AngleOptions,
): AngleControl {
  const doc = view.frame.ownerDocument;
  const id = nextId(`${view.id}-angle`);
  const row = doc.createElement('div');
  row.className = 'scene-angle';
  const label = doc.createElement('label');
  label.htmlFor = `${id}-range`;
  label.textContent = options.label;
  const range = doc.createElement('input');
  range.type = 'range';
  range.id = `${id}-range`;
  range.min = String(options.min);
  range.max = String(options.max);
  range.step = String(options.step ?? 1);
  const field = doc.createElement('input');
  field.type = 'text';
  field.inputMode = 'decimal';
  field.id = `${id}-field`;
  field.setAttribute('aria-label', `${options.label} in degrees`);
  const error = doc.createElement('span');
  error.id = `${id}-error`;
  error.className = 'scene-field-error';
  error.setAttribute('role', 'alert');
  field.setAttribute('aria-describedby', error.id);
  row.append(label, range, field, error);
  parent.append(row);

  view.listen(range, 'input', () => options.onInput(Number(range.value)));
  const readField = () => {
    const parsed = parseDegrees(field.value, options.min, options.max);
    field.setAttribute('aria-invalid', String(!parsed.ok));
    error.textContent = parsed.ok ? '' : parsed.message;
    if (parsed.ok) options.onInput(parsed.value);
  };
  view.listen(field, 'change', readField);
  // While the field shows an error, the message follows what is typed (never one about an older
  // value); a field without an error is judged when the reader commits it (Enter or leaving it).
  view.listen(field, 'input', () => {
    if (field.getAttribute('aria-invalid') !== 'true') return;
    const parsed = parseDegrees(field.value, options.min, options.max);
    error.textContent = parsed.ok ? '' : parsed.message;
    if (parsed.ok) field.removeAttribute('aria-invalid');
  });
  view.listen<KeyboardEvent>(field, 'keydown', (e) => {
    if (e.key === 'Enter') readField();
  });

  return {
    element: row,
    show(degrees) {
      range.value = String(degrees);
      range.setAttribute('aria-valuetext', `${formatNumber(degrees, 1)} degrees`);
      if (doc.activeElement !== field) {
        field.value = formatNumber(degrees, 1);
        field.removeAttribute('aria-invalid');
        error.textContent = '';
      }
    },
  };
}

/** A labelled button appended to `parent`. */
export function button(
  view: SceneView,
  parent: HTMLElement,
  text: string,
  onClick: () => void,
): HTMLButtonElement {
  const b = view.frame.ownerDocument.createElement('button');
  b.type = 'button';
  b.className = 'scene-button';
  b.textContent = text;
  view.listen(b, 'click', onClick);
  parent.append(b);
  return b;
}

/** A readout line (not live: numbers change too often to be read aloud). */
export function readout(
  view: SceneView,
  parent: HTMLElement,
  className = 'scene-readout',
): HTMLElement {
  const p = view.frame.ownerDocument.createElement('p');
  p.className = className;
  parent.append(p);
  return p;
}

/** A polite live region: screen readers announce its text when it changes. */
export function liveNote(view: SceneView, parent: HTMLElement): HTMLElement {
  const p = readout(view, parent, 'scene-note');
  p.setAttribute('aria-live', 'polite');
  return p;
}

/** Gives the picture its accessible name and a visible keyboard hint (what the arrows do). */
export function describeViewport(view: SceneView, label: string, hint: string): void {
  const doc = view.frame.ownerDocument;
  const id = nextId(`${view.id}-hint`);
  view.viewport.setAttribute('role', 'application');
  view.viewport.setAttribute('aria-roledescription', 'interactive picture');
  view.viewport.setAttribute('aria-label', label);
  view.viewport.setAttribute('aria-describedby', id);
  const p = doc.createElement('p');
  p.id = id;
  p.className = 'scene-hint';
  p.textContent = hint;
  view.controls.prepend(p);
}
