// Labelled controls that scenes share (the slider has its own file, slider.ts): buttons, a select, a
// fieldset group, readouts, a live note, captions over the picture, and the picture's name and hint;
// and the makers of the HTML and SVG elements they and the scenes' pictures are built from.
// Every listener goes through view.listen, so the host removes it on dispose.
import type { SceneView } from '../host/scene-types';
import './widgets.css';

let uid = 0;
/** A page-unique id for label/for and aria-describedby. */
export const nextId = (prefix: string): string => `${prefix}-${++uid}`;

/** Makes elements in `doc`: `el(tag, className, text)` is a new element with that class and text. */
export const elementMaker =
  (doc: Document) =>
  <K extends keyof HTMLElementTagNameMap>(
    tag: K,
    className = '',
    text = '',
  ): HTMLElementTagNameMap[K] => {
    const e = doc.createElement(tag);
    if (className) e.className = className;
    if (text) e.textContent = text;
    return e;
  };

/** The SVG namespace, for createElementNS. */
export const SVG_NS = 'http://www.w3.org/2000/svg';

/** Makes SVG elements in `doc`: `svg(tag, className, parent)` is a new element with that class, appended to parent. */
export const svgMaker =
  (doc: Document) =>
  <K extends keyof SVGElementTagNameMap>(
    tag: K,
    className: string,
    parent: Element,
  ): SVGElementTagNameMap[K] => {
    const e = doc.createElementNS(SVG_NS, tag);
    e.setAttribute('class', className);
    parent.append(e);
    return e;
  };

/** A row of buttons (class scene-buttons) appended to `parent`, for `button` to fill. */
export function buttonRow(view: SceneView, parent: HTMLElement = view.controls): HTMLElement {
  const row = view.frame.ownerDocument.createElement('div');
  row.className = 'scene-buttons';
  parent.append(row);
  return row;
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
  const id = nextId(`${view.id}-select`);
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

/**
 * The short readouts a reader watches while dragging (the angles, q), drawn over the picture's foot
 * where the eye already is; fill it with readout(view, box). It takes no room in the controls.
 */
export function pictureReadouts(view: SceneView): HTMLElement {
  const box = view.frame.ownerDocument.createElement('div');
  box.className = 'scene-picture-readouts';
  view.viewport.append(box);
  return box;
}

/** A polite live region: screen readers announce its text when it changes. */
export function liveNote(view: SceneView, parent: HTMLElement): HTMLElement {
  const p = readout(view, parent, 'scene-note');
  p.setAttribute('aria-live', 'polite');
  return p;
}

/** How a picture is worked: by dragging (mouse, touch or pen), and by keys once it has focus. */
export interface SceneHintText {
  readonly drag: string;
  readonly keys: string;
}

/**
 * The hint under a picture: what a drag does, then what the keys do. The keys' part hides on
 * devices with no fine pointer (phones, tablets without a keyboard: widgets.css), where it reads as
 * an instruction the reader cannot follow.
 */
export function sceneHint(doc: Document, hint: SceneHintText): HTMLParagraphElement {
  const el = elementMaker(doc);
  const p = el('p', 'scene-hint');
  p.append(el('span', 'hint-drag', hint.drag), ' ', el('span', 'hint-keys', hint.keys));
  return p;
}

/** Gives the picture its accessible name and the hint of what dragging and the keys do. */
export function describeViewport(view: SceneView, label: string, hint: SceneHintText): void {
  const id = nextId(`${view.id}-hint`);
  view.viewport.setAttribute('role', 'application');
  view.viewport.setAttribute('aria-roledescription', 'interactive picture');
  view.viewport.setAttribute('aria-label', label);
  view.viewport.setAttribute('aria-describedby', id);
  const p = sceneHint(view.frame.ownerDocument, hint);
  p.id = id;
  view.controls.prepend(p);
}

/**
 * A caption over one side of the picture (decorative: the readouts say the same to screen readers).
 * On a phone the `short` text stands in, on one line, so that it stays clear of the picture.
 */
export function caption(
  view: SceneView,
  text: string,
  side: 'left' | 'right',
  short = text,
): HTMLElement {
  const doc = view.frame.ownerDocument;
  const p = doc.createElement('p');
  p.className = 'scene-caption';
  p.style[side] = '0.5rem';
  const full = doc.createElement('span');
  full.className = 'caption-full';
  full.textContent = text;
  const brief = doc.createElement('span');
  brief.className = 'caption-short';
  brief.textContent = short;
  p.append(full, brief);
  p.setAttribute('aria-hidden', 'true');
  view.viewport.append(p);
  return p;
}

/** Which folds the reader left open or closed, by frame and summary: kept while a scene is freed. */
const foldsLeft = new WeakMap<HTMLElement, Map<string, boolean>>();

/**
 * A folded part of a scene's controls (<details class="scene-more">): its summary always shows,
 * its body only when the reader opens it. It opens (or stays closed) as the reader left it when the
 * scene mounts again after being freed far from the viewport. Returns the body to fill.
 */
export function disclosure(
  view: SceneView,
  parent: HTMLElement,
  summary: string,
  open = false,
): HTMLElement {
  const doc = view.frame.ownerDocument;
  const left = foldsLeft.get(view.frame) ?? new Map<string, boolean>();
  foldsLeft.set(view.frame, left);
  const details = doc.createElement('details');
  details.className = 'scene-more';
  details.open = left.get(summary) ?? open;
  view.listen(details, 'toggle', () => left.set(summary, details.open));
  const s = doc.createElement('summary');
  s.textContent = summary;
  const body = doc.createElement('div');
  body.className = 'scene-more-body';
  details.append(s, body);
  parent.append(details);
  return body;
}

/**
 * The "More controls" fold: a scene's first one or two controls sit at the picture, and the rest
 * (fields, presets, choices of plot) wait here, folded, so the picture stays the biggest thing.
 */
export const moreControls = (view: SceneView, parent: HTMLElement = view.controls): HTMLElement =>
  disclosure(view, parent, 'More controls');
