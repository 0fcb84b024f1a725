// Every derivation of the lecture, in lecture order. One import line and one list entry per
// derivation file, so that each helper adds its own lines (part 2: deriv-1; part 3: deriv-2).
import { complexConjugation, complexMultiplication } from './complex-operations';
import { polarMultiplication, whatAboutTheta } from './complex-polar';
import {
  moreMultiplication,
  quaternionMultiplication,
  vectorMultiplication,
} from './operations-multiplication';
import { normAndInverse } from './operations-norm';
import { extendingTo3d, fourthCoordinate, withQuaternions } from './three-to-four';
import { lemma1, lemma2, lemma3 } from './action-lemmas';
import { lemma4, lemma5 } from './action-lemmas-4-5';
import { findingABasis, theorem } from './action-theorem';
import { actionOnV } from './action-on-v';
import { actionOnW } from './action-on-w';
import { interpretation } from './action-interpretation';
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

/** The derivation with this id, or undefined. */
export const derivationById = (id: string): Derivation | undefined =>
  derivations.find((d) => d.id === id);
