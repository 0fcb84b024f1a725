// The self-test ending part "Quaternion operations": concept and numeric items mixed.
import type { SelfTest } from './types';

const tex = String.raw;

/** The self-test of part 'operations' (Quaternion operations). */
export const operationsSelfTest: SelfTest = {
  part: 'operations',
  title: 'Self-test: quaternion operations',
  items: [
    {
      kind: 'choice',
      id: 'quiz-ij',
      covers: ['conventions', 'non-commutativity'],
      proof: { derivation: 'fourth-coordinate', step: 'ji' },
      question: tex`In the lecture's convention, what is $ji$?`,
      choices: [
        {
          text: tex`$k$`,
          mistake: 'ij-sign',
          feedback: tex`That is $ij$. Backwards round $i \to j \to k$ gives a minus: $ji = -k$.`,
        },
        {
          text: tex`$-k$`,
          correct: true,
          feedback: tex`$ji = -ij = -k$: the opposite signs cancel the cross terms.`,
        },
        {
          text: tex`$-1$`,
          feedback: tex`$-1$ is $i^2$ or $j^2$; a product of two different units is the third unit, with a sign.`,
        },
      ],
    },
    {
      kind: 'choice',
      id: 'quiz-which-part',
      covers: ['non-commutativity'],
      proof: { derivation: 'quaternion-properties', step: 'commutator' },
      question: tex`Which part of $pq = (w_pw_q - \vec v_p \cdot \vec v_q,\ w_p\vec v_q + w_q\vec v_p + \vec v_p \times \vec v_q)$ changes when the order turns round?`,
      choices: [
        {
          text: 'The dot product',
          feedback: tex`$\vec v_p \cdot \vec v_q = \vec v_q \cdot \vec v_p$: the dot product does not care about order.`,
        },
        {
          text: 'The cross product',
          correct: true,
          feedback: tex`$\vec v_q \times \vec v_p = -\vec v_p \times \vec v_q$, so $pq - qp = (0, 2\,\vec v_p \times \vec v_q)$.`,
        },
        {
          text: 'Nothing',
          mistake: 'commutes',
          feedback: tex`$ij = k$ but $ji = -k$: quaternion multiplication is not commutative.`,
        },
      ],
    },
    {
      kind: 'choice',
      id: 'quiz-storage',
      covers: ['conventions'],
      proof: { derivation: 'full-action', step: 'unit' },
      question: tex`A library stores $[x, y, z, w] = [0, 0, 0, 1]$. As the lecture writes it, $(w, x, y, z)$, it is:`,
      choices: [
        {
          text: tex`$(1, 0, 0, 0)$, the identity`,
          correct: true,
          feedback: tex`$w = 1$ sits last in storage and first on the page: no rotation at all.`,
        },
        {
          text: tex`$(0, 0, 0, 1) = k$, a half-turn about $z$`,
          mistake: 'w-last',
          feedback: tex`That reads the stored order as the lecture's. Move $w$ from last to first.`,
        },
      ],
    },
    {
      kind: 'choice',
      id: 'quiz-norm',
      covers: [],
      proof: { derivation: 'norm-and-inverse', step: 'components' },
      question: tex`What is the lecture's norm $N(q)$ of $q = (1, 1, 1, 1)$?`,
      choices: [
        {
          text: tex`$2$`,
          feedback: tex`$2$ is the length $|q| = \sqrt{N(q)}$. The norm $N(q) = qq^*$ has no square root.`,
        },
        {
          text: tex`$4$`,
          correct: true,
          feedback: tex`$N(q) = qq^* = w^2 + x^2 + y^2 + z^2 = 4$.`,
        },
        { text: tex`$0$`, feedback: tex`$qq^*$ adds squares; only $q = 0$ has norm $0$.` },
      ],
    },
    {
      kind: 'number',
      id: 'quiz-product',
      exercise: 'quaternion-product',
      seed: 11,
      covers: ['non-commutativity'],
    },
    {
      kind: 'number',
      id: 'quiz-units',
      exercise: 'unit-product',
      seed: 4,
      covers: ['conventions'],
    },
    { kind: 'number', id: 'quiz-inverse', exercise: 'inverse', seed: 2, covers: [] },
  ],
};
