// Every derivation of the lecture, in lecture order: the registry of derivation ids (each is also
// its embed id and deep-link prefix). The sections of src/lecture place them on the page.
import { complexConjugation, complexMultiplication } from './complex-operations';
import { polarMultiplication, whatAboutTheta } from './complex-polar';
import {
  moreMultiplication,
  quaternionMultiplication,
  vectorMultiplication,
} from './operations-multiplication';
import { quaternionProperties } from './operations-properties';
import { normAndInverse } from './operations-norm';
import { extendingTo3d, fourthCoordinate, withQuaternions } from './three-to-four';
import { lemma1, lemma2, lemma3 } from './action-lemmas';
import { lemma4, lemma5 } from './action-lemmas-4-5';
import { findingABasis, theorem } from './action-theorem';
import { actionOnV } from './action-on-v';
import { actionOnW } from './action-on-w';
import { interpretation } from './action-interpretation';
import { minusQ } from './action-uniqueness';
import { leftMultiplication, rightMultiplication } from './matrix-multiplication';
import { fullAction } from './matrix-full-action';
import { matrixToQuaternion } from './matrix-to-quaternion';
import { exponentialSolution, interpolationHack } from './interpolation';
import { arcball2dTo3d, arcballComputingQuaternion, arcballVersion } from './arcball';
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
  quaternionProperties,
  vectorMultiplication,
  moreMultiplication,
  normAndInverse,
  // Part 3 (deriv-2): the action, matrices, interpolation, the arcball.
  lemma1,
  lemma2,
  lemma3,
  lemma4,
  lemma5,
  theorem,
  findingABasis,
  actionOnV,
  actionOnW,
  interpretation,
  minusQ,
  leftMultiplication,
  rightMultiplication,
  fullAction,
  matrixToQuaternion,
  exponentialSolution,
  interpolationHack,
  arcball2dTo3d,
  arcballComputingQuaternion,
  arcballVersion,
];
