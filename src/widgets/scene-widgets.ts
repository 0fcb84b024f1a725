// Small labelled widgets the part-1 scenes share, on top of src/widgets/controls.ts: a select, a
// fieldset group, a matrix readout, and placing a camera from src/math. Listeners go through view.listen.
import type { Camera } from 'three';
import type { Mat3 } from '../math/mat3';
import { formatNumber } from './numbers';
import type { SceneView } from '../host/scene-types';
import { setOrientation, setPosition } from '../scenes/shared/three-adapter';
import { placeCamera, type OrbitPose } from '../scenes/shared/orbit-camera';

let uid = 0;

/** A labelled <select>: `show` sets the shown value without firing onChange. */
export interface SelectControl<T extends string> {
  readonly element: HTMLElement;
  readonly select: HTMLSelectElement;
  show(value: T): void;
}

/** Builds a labelled select of `options` (value → text) appended to `parent`. */
export function selectControl<T extends string>(
  view: SceneView,
  parent: HTMLElement,
  label: string,
  options: readonly (readonly [T, string])[],
  onChange: (value: T) => void,
): SelectControl<T> {
  const doc = view.frame.ownerDocument;
  const row = doc.createElement('div');
  row.className = 'scene-select';
  const id = `${view.id}-select-${++uid}`;
  const l = doc.createElement('label');
  l.htmlFor = id;
  l.textContent = label;
  const select = doc.createElement('select');
  select.id = id;
  for (const [value, text] of options) {
    const o = doc.createElement('option');
    o.value = value;
    o.textContent = text;
    select.append(o);
  }
  row.append(l, select);
  parent.append(row);
  view.listen(select, 'change', () => onChange(select.value as T));
  return { element: row, select, show: (value) => void (select.value = value) };
}

/** A <fieldset> with a visible legend, appended to `parent`. */
export function group(
  view: SceneView,
  parent: HTMLElement,
  legend: string,
  className = 'scene-group',
): HTMLFieldSetElement {
  const doc = view.frame.ownerDocument;
  const fs = doc.createElement('fieldset');
  fs.className = className;
  const lg = doc.createElement('legend');
  lg.textContent = legend;
  fs.append(lg);
  parent.append(fs);
  return fs;
}

/** A 3×3 row-major matrix as three bracketed rows, aligned (for a white-space: pre readout). */
export function formatMatrix(name: string, m: Mat3, digits = 3): string {
  const cell = (x: number) => formatNumber(x, digits).padStart(digits + 3);
  const rows = [0, 1, 2].map(
    (r) => `[${cell(m[3 * r]!)} ${cell(m[3 * r + 1]!)} ${cell(m[3 * r + 2]!)} ]`,
  );
  const pad = ' '.repeat(name.length + 3);
  return `${name} = ${rows[0]}\n${pad}${rows[1]}\n${pad}${rows[2]}`;
}

/** Places a three.js camera at the pose computed by src/math (orientation and position only). */
export function applyPose(camera: Camera, pose: OrbitPose): void {
  const p = placeCamera(pose);
  setOrientation(camera, p.orientation);
  setPosition(camera, p.position);
}

/** A caption over one side of the picture (decorative: the readouts say the same to screen readers). */
export function caption(view: SceneView, text: string, side: 'left' | 'right'): HTMLElement {
  const p = view.frame.ownerDocument.createElement('p');
  p.className = 'scene-caption';
  p.style[side] = '0.5rem';
  p.textContent = text;
  p.setAttribute('aria-hidden', 'true');
  view.viewport.append(p);
  return p;
}

/**
 * A scrub row: a range over t in [0, 1] in `steps` steps, labelled, with an <output> beside it for
 * the caller to fill (the timelines of "Keyframe Interpolation" and "Great Circle Rotation").
 */
export function scrubRow(
  view: SceneView,
  parent: HTMLElement,
  text: string,
  key: string,
  steps: number,
  onInput: (t: number) => void,
): { readonly input: HTMLInputElement; readonly out: HTMLOutputElement } {
  const doc = view.frame.ownerDocument;
  const row = doc.createElement('div');
  row.className = 'scene-timeline';
  const label = doc.createElement('label');
  label.textContent = text;
  const input = doc.createElement('input');
  input.type = 'range';
  input.min = '0';
  input.max = String(steps);
  input.step = '1';
  input.id = `${view.id}-${key}`;
  label.htmlFor = input.id;
  const out = doc.createElement('output');
  out.htmlFor.add(input.id);
  row.append(label, input, out);
  parent.append(row);
  view.listen(input, 'input', () => onInput(Number(input.value) / steps));
  return { input, out };
}
