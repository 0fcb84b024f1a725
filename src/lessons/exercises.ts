// The registry of exercise kinds: each lives in the section it practises, in the lecture's order.
import { seededRandom } from '../derivations/random';
import { operationsExercises } from './exercises-operations';
import { rotationsExercises } from './exercises-rotations';
import { shortcomingsExercises } from './exercises-shortcomings';
import type { ExerciseInstance, ExerciseKind } from './types';

/** Every exercise kind, in page order. */
export const exerciseKinds: readonly ExerciseKind[] = [
  ...shortcomingsExercises,
  ...operationsExercises,
  ...rotationsExercises,
];

const byId = new Map(exerciseKinds.map((k) => [k.id, k]));

/** The exercise kind with this id; throws for an unknown id (the page never shows a blank exercise). */
export function exerciseKind(id: string): ExerciseKind {
  const kind = byId.get(id);
  if (!kind) throw new Error(`Unknown exercise kind "${id}"`);
  return kind;
}

/** The exercise of `kind` drawn from `seed`: the same seed always gives the same numbers. */
export const exerciseAt = (kind: ExerciseKind, seed: number): ExerciseInstance =>
  kind.generate(seededRandom(seed));

/** The seed the page is built with, so every exercise has numbers before any script runs. */
export const FIRST_SEED = 1;
