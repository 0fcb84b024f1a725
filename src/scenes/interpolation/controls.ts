// Small pieces of the interpolation scene's panel: a labelled range with its value beside it, and
// the note that says what the chosen method does. Listeners go through view.listen.
import { formatNumber } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import { poseAt, type Arc, type Keys, type Method } from './logic';

/** A labelled range input and the <output> that shows its value, appended to the view's controls. */
export function rangeControl(
  view: SceneView,
  label: string,
  min: number,
  max: number,
  step: number,
  onInput: (v: number) => void,
): { input: HTMLInputElement; out: HTMLOutputElement } {
  const doc = view.frame.ownerDocument;
  const row = doc.createElement('div');
  row.className = 'ip-range';
  const l = doc.createElement('label');
  const input = doc.createElement('input');
  input.type = 'range';
  input.min = String(min);
  input.max = String(max);
  input.step = String(step);
  input.id = `${view.id}-${label.replace(/\W+/g, '-').toLowerCase()}`;
  l.htmlFor = input.id;
  l.textContent = label;
  const out = doc.createElement('output');
  out.htmlFor.add(input.id);
  row.append(l, input, out);
  view.controls.append(row);
  view.listen(input, 'input', () => onInput(Number(input.value)));
  return { input, out };
}

/** What the chosen method does, in one sentence (the live note). */
export function methodNote(method: Method, keys: Keys, arc: Arc): string {
  switch (method) {
    case 'slerp':
      return 'Slerp passes through every ghost copy: the n equal steps lie on its great circle.';
    case 'nlerp':
      return 'nlerp stays on the great circle but its dots bunch at the ends: it moves faster in the middle (see the speed plot).';
    case 'matrix':
      return (
        `Halfway, the lerped matrix is not a rotation: det M = ${formatNumber(poseAt('matrix', keys, arc, 0.5).determinant, 3)} ` +
        'and the aeroplane shrinks and shears. It ignores the sign of q₁, so it has no long way.'
      );
    case 'euler':
      return 'The Euler-angle path wanders off the great circle (orange against blue), and it ignores the sign of q₁.';
  }
}
