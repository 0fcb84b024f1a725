// Every derivation of the lecture, in lecture order. One import line and one list entry per
// derivation file, so that each helper adds its own lines (part 2: deriv-1; part 3: deriv-2).
import { complexConjugation, complexMultiplication } from './complex-operations';
import { polarMultiplication, whatAboutTheta } from './complex-polar';
import { moreMultiplication, quaternionMultiplication, vectorMultiplication } from './operations-multiplication';
import { normAndInverse } from './operations-norm';
import { extendingTo3d, fourthCoordinate, withQuaternions } from './three-to-four';
import type { Derivation } from './types';

/** All derivations, in the order of the lecture's slides. */
export const derivations: readonly Derivation[] = [
  // Part 2: complex numbers.
  complexMultiplication,
  complexConjugation,
  polarMultiplication,
  whatAboutTheta,
  // Part 2: from three coordinates to four.
  extendingTo3d,
  fourthCoordinate,
  withQuaternions,
  // Part 2: quaternion operations.
  quaternionMultiplication,
  vectorMultiplication,
  moreMultiplication,
  normAndInverse,
  // Part 3 (deriv-2): the action, matrices, interpolation, the arcball.
];

/** The derivation with this id, or undefined. */
export const derivationById = (id: string): Derivation | undefined => derivations.find((d) => d.id === id);
