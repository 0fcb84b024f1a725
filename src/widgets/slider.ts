// The one slider every scene uses: a label, a range input and, beside it, either an <output> with the
// value's text or a field to type the value in degrees. `show` sets what it shows without firing
// onInput; only the reader's input calls onInput. Listeners go through view.listen.
import { formatNumber, parseDegrees } from './numbers';
import type { SceneView } from '../host/scene-types';
import { nextId } from './controls';

/** A slider: `show(value, text, spoken)` shows `value`, `text` beside it and `spoken` to screen readers. */
export interface Slider {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /**
   * Shows `value` on the slider. Beside it: `text` (default: the value to one decimal); read out:
   * `spoken` (default: `text`, and "… degrees" for a degree field). A degree field the reader is
   * typing in is left alone.
   */
  show(value: number, text?: string, spoken?: string): void;
}

/** Options of a slider; `onInput` gets the slider's value (or the typed degrees, within [min, max]). */
export interface SliderOptions {
  readonly label: string;
  readonly min: number;
  readonly max: number;
  /** The slider's step (default 1). */
  readonly step?: number;
  /** What stands beside the slider: an <output> (default), or a field to type degrees in. */
  readonly beside?: 'output' | 'degrees';
  /** The row's class, which sets its columns (default 'scene-angle', see src/host/scenes.css). */
  readonly className?: string;
  onInput(value: number): void;
}

/** Builds a labelled slider appended to `parent`. */
export function slider(view: SceneView, parent: HTMLElement, o: SliderOptions): Slider {
  const doc = view.frame.ownerDocument;
  const id = nextId(`${view.id}-slider`);
  const row = doc.createElement('div');
  row.className = o.className ?? 'scene-angle';
  const label = doc.createElement('label');
  label.htmlFor = id;
  label.textContent = o.label;
  const input = doc.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = String(o.min);
  input.max = String(o.max);
  input.step = String(o.step ?? 1);
  row.append(label, input);
  parent.append(row);
  view.listen(input, 'input', () => o.onInput(Number(input.value)));
  const beside =
    o.beside === 'degrees' ? degreeField(view, row, id, o) : valueOutput(view, row, id);
  return {
    element: row,
    input,
    show(value, text = formatNumber(value, 1), spoken = beside.spoken(text)) {
      input.value = String(value);
      input.setAttribute('aria-valuetext', spoken);
      beside.show(text);
    },
  };
}

/** What stands beside the slider: how it shows a value's text, and how that text is read out. */
interface Beside {
  show(text: string): void;
  spoken(text: string): string;
}

/** An <output> for the slider `id`, showing the text as it is. */
function valueOutput(view: SceneView, row: HTMLElement, id: string): Beside {
  const out = view.frame.ownerDocument.createElement('output');
  out.htmlFor.add(id);
  row.append(out);
  return { show: (text) => void (out.textContent = text), spoken: (text) => text };
}

/**
 * A field to type degrees in, with its error message: a typed value is applied on Enter or when the
 * field is left (change), and only if it reads as degrees within [min, max].
 */
function degreeField(view: SceneView, row: HTMLElement, id: string, o: SliderOptions): Beside {
  const doc = view.frame.ownerDocument;
  const field = doc.createElement('input');
  field.type = 'text';
  field.inputMode = 'decimal';
  field.id = `${id}-field`;
  field.setAttribute('aria-label', `${o.label} in degrees`);
  const error = doc.createElement('span');
  error.id = `${id}-error`;
  error.className = 'scene-field-error';
  error.setAttribute('role', 'alert');
  field.setAttribute('aria-describedby', error.id);
  row.append(field, error);

  const readField = () => {
    const parsed = parseDegrees(field.value, o.min, o.max);
    field.setAttribute('aria-invalid', String(!parsed.ok));
    error.textContent = parsed.ok ? '' : parsed.message;
    if (parsed.ok) o.onInput(parsed.value);
  };
  view.listen(field, 'change', readField);
  // While the field shows an error, the message follows what is typed (never one about an older
  // value); a field without an error is judged when the reader commits it (Enter or leaving it).
  view.listen(field, 'input', () => {
    if (field.getAttribute('aria-invalid') !== 'true') return;
    const parsed = parseDegrees(field.value, o.min, o.max);
    error.textContent = parsed.ok ? '' : parsed.message;
    if (parsed.ok) field.removeAttribute('aria-invalid');
  });
  view.listen<KeyboardEvent>(field, 'keydown', (e) => {
    if (e.key === 'Enter') readField();
  });
  return {
    show(text) {
      if (doc.activeElement === field) return;
      field.value = text;
      field.removeAttribute('aria-invalid');
      error.textContent = '';
    },
    spoken: (text) => `${text} degrees`,
  };
}
