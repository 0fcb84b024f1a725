// A labelled range slider with a live value, for the part-3 scenes' non-angle inputs (slerp's t, a
// closeness to 180°). Listeners go through view.listen, so the host removes them on dispose.
import type { SceneView } from '../host/scene-types';

let uid = 0;

/** A slider: `show` sets its value and the value text without firing onInput. */
export interface RangeControl {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  show(value: number, text: string): void;
}

/** Options: range, step, the label, and onInput(value). */
export interface RangeOptions {
  label: string;
  min: number;
  max: number;
  step: number;
  onInput(value: number): void;
}

/** Builds a labelled slider appended to `parent`; its value text is shown beside it and read out. */
export function rangeControl(view: SceneView, parent: HTMLElement, o: RangeOptions): RangeControl {
  const doc = view.frame.ownerDocument;
  const id = `${view.id}-range-${++uid}`;
  const row = doc.createElement('div');
  row.className = 'scene-angle';
  const label = doc.createElement('label');
  label.htmlFor = id;
  label.textContent = o.label;
  const input = doc.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = String(o.min);
  input.max = String(o.max);
  input.step = String(o.step);
  const value = doc.createElement('output');
  value.htmlFor.add(id);
  row.append(label, input, value);
  parent.append(row);
  view.listen(input, 'input', () => o.onInput(Number(input.value)));
  return {
    element: row,
    input,
    show(v, text) {
      input.value = String(v);
      input.setAttribute('aria-valuetext', text);
      value.textContent = text;
    },
  };
}

/** A toggle button (aria-pressed) appended to `parent`. */
export function toggleButton(
  view: SceneView,
  parent: HTMLElement,
  text: string,
  onToggle: (on: boolean) => void,
): {
  element: HTMLButtonElement;
  show(on: boolean): void;
} {
  const b = view.frame.ownerDocument.createElement('button');
  b.type = 'button';
  b.className = 'scene-button';
  b.textContent = text;
  b.setAttribute('aria-pressed', 'false');
  view.listen(b, 'click', () => onToggle(b.getAttribute('aria-pressed') !== 'true'));
  parent.append(b);
  return { element: b, show: (on) => b.setAttribute('aria-pressed', String(on)) };
}
