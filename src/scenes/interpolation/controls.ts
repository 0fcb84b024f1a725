// The interpolation scene's words: the note that says what the chosen method does.
import { formatNumber } from '../../widgets/numbers';
import { poseAt, type Arc, type Keys, type Method } from './logic';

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
