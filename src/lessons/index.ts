// The lessons' registry: the checkpoints (one or more a scene), the exercise kinds and the self-tests.
import { operationsCheckpoints, shortcomingsCheckpoints } from './checkpoints-first';
import { rotationsCheckpoints } from './checkpoints-rotations';
import type { Checkpoint } from './types';

export { exerciseAt, exerciseKind, exerciseKinds, FIRST_SEED } from './exercises';
export { selfTests } from './self-tests';

/** Every checkpoint, in page order. */
export const checkpoints: readonly Checkpoint[] = [
  ...shortcomingsCheckpoints,
  ...operationsCheckpoints,
  ...rotationsCheckpoints,
];

/** DOM id and deep link of a checkpoint: `predict-<id>`. */
export const checkpointDomId = (id: string): string => `predict-${id}`;

/** DOM id, deep link and embed id of a part's self-test: `quiz-<part>`. */
export const selfTestDomId = (part: string): string => `quiz-${part}`;

/** DOM id of an exercise: `exercise-<kind id>`. */
export const exerciseDomId = (id: string): string => `exercise-${id}`;
