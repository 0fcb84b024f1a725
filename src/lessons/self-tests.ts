// The self-test that ends each part of the lecture: concept questions and numeric items mixed.
// Together the three cover every Topic (tests/lessons/registry.test.ts checks it).
import { operationsSelfTest } from './self-test-operations';
import { rotationsSelfTest } from './self-test-rotations';
import { shortcomingsSelfTest } from './self-test-shortcomings';
import type { SelfTest } from './types';

/** The three self-tests, one a part, in the lecture's order. */
export const selfTests: readonly SelfTest[] = [
  shortcomingsSelfTest,
  operationsSelfTest,
  rotationsSelfTest,
];
